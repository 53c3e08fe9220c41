#include "railwear/contact/XmlFile.h"

#include <tinyxml2.h>

#include <cmath>

#include "railwear/contact/Error.h"
#include "railwear/contact/TextFile.h"

namespace railwear::io {

std::string XmlElement::name() const { return element_->Name(); }
int XmlElement::line() const { return element_->GetLineNum(); }

void XmlElement::fail(const std::string& message, const std::string& attribute) const {
    throw Error(message, *file_, line(), "<" + name() + ">" + (attribute.empty() ? "" : " " + attribute));
}

void XmlElement::allowAttributes(const std::set<std::string>& allowed) const {
    for (const auto* a = element_->FirstAttribute(); a; a = a->Next())
        if (!allowed.count(a->Name())) {
            std::string list;
            for (const auto& n : allowed) list += (list.empty() ? "" : ", ") + n;
            fail("unknown attribute (expected one of: " + list + ")", a->Name());
        }
}

void XmlElement::allowChildren(const std::set<std::string>& allowed) const {
    for (const auto* c = element_->FirstChildElement(); c; c = c->NextSiblingElement())
        if (!allowed.count(c->Name())) XmlElement(c, file_).fail("unknown element here");
}

std::optional<std::string> XmlElement::text(const std::string& attribute) const {
    const char* v = element_->Attribute(attribute.c_str());
    if (!v) return std::nullopt;
    return std::string(v);
}

std::string XmlElement::text(const std::string& attribute, const std::string& fallback) const {
    return text(attribute).value_or(fallback);
}

std::string XmlElement::requiredText(const std::string& attribute) const {
    const auto v = text(attribute);
    if (!v) fail("missing required attribute", attribute);
    return *v;
}

std::optional<double> XmlElement::number(const std::string& attribute) const {
    const auto v = text(attribute);
    if (!v) return std::nullopt;
    try {
        return parseNumber(*v, attribute);
    } catch (const Error&) {
        fail("expected a number, found '" + *v + "'", attribute);
    }
}

double XmlElement::number(const std::string& attribute, double fallback) const {
    return number(attribute).value_or(fallback);
}

double XmlElement::requiredNumber(const std::string& attribute) const {
    const auto v = number(attribute);
    if (!v) fail("missing required attribute", attribute);
    return *v;
}

double XmlElement::number(const std::string& attribute, double fallback, double low,
                          double high) const {
    const double v = number(attribute, fallback);
    if (v < low || v > high)
        fail("value " + std::to_string(v) + " outside [" + std::to_string(low) + ", " +
                 std::to_string(high) + "]",
             attribute);
    return v;
}

int XmlElement::integer(const std::string& attribute, int fallback, int low, int high) const {
    const double v = number(attribute, fallback, low, high);
    if (v != std::floor(v)) fail("expected a whole number", attribute);
    return static_cast<int>(v);
}

bool XmlElement::flag(const std::string& attribute, bool fallback) const {
    const auto t = text(attribute);
    if (!t) return fallback;
    if (*t == "true" || *t == "on") return true;
    if (*t == "false" || *t == "off") return false;
    fail("expected true or false", attribute);
}

double XmlElement::quantity(const std::string& attribute, Dimension dimension) const {
    try {
        return parseQuantity(requiredText(attribute), dimension, attribute);
    } catch (const Error& e) {
        fail(e.message(), attribute);
    }
}

double XmlElement::quantity(const std::string& attribute, Dimension dimension, double fallback, double low,
                            double high) const {
    if (!text(attribute)) return fallback;
    const double v = quantity(attribute, dimension);
    if (!(v >= low && v <= high))
        fail("value out of range [" + std::to_string(low) + ", " + std::to_string(high) + "] " + siUnit(dimension), attribute);
    return v;
}

double XmlElement::slope(const std::string& attribute, double fallback) const {
    const auto t = text(attribute);
    if (!t) return fallback;
    try {
        return parseSlope(*t, attribute);
    } catch (const Error& e) {
        fail(e.message(), attribute);
    }
}

std::optional<XmlElement> XmlElement::child(const std::string& name) const {
    const auto* c = element_->FirstChildElement(name.c_str());
    if (!c) return std::nullopt;
    if (c->NextSiblingElement(name.c_str()))
        XmlElement(c->NextSiblingElement(name.c_str()), file_).fail("given twice");
    return XmlElement(c, file_);
}

std::vector<XmlElement> XmlElement::children(const std::string& name) const {
    std::vector<XmlElement> out;
    for (const auto* c = element_->FirstChildElement(name.c_str()); c; c = c->NextSiblingElement(name.c_str()))
        out.emplace_back(c, file_);
    return out;
}

XmlFile::XmlFile(const std::string& path, const std::string& rootName)
    : path_(path), document_(std::make_unique<tinyxml2::XMLDocument>()) {
    if (document_->LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
        const int line = document_->ErrorLineNum();
        throw Error(document_->ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND
                        ? "cannot open file"
                        : std::string("not well-formed XML: ") + document_->ErrorStr(),
                    path, line);
    }
    const auto* r = document_->RootElement();
    if (!r || rootName != r->Name())
        throw Error("expected the root element <" + rootName + ">", path, r ? r->GetLineNum() : 0);
}

XmlFile::~XmlFile() = default;

XmlElement XmlFile::root() const { return {document_->RootElement(), &path_}; }

}  // namespace railwear::io
