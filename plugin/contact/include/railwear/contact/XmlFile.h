#pragma once
/// @file
/// Reading RailWear's XML input files (case files, vehicle files, projects) with errors that
/// name the file, the line and the element or attribute; unknown elements and attributes are
/// refused rather than ignored. tinyxml2 underneath, not exposed.

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "railwear/contact/Quantity.h"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace railwear::io {

class XmlElement {
public:
    XmlElement(const tinyxml2::XMLElement* element, const std::string* file)
        : element_(element), file_(file) {}

    std::string name() const;
    int line() const;

    /// Refuses attributes not in `allowed`.
    void allowAttributes(const std::set<std::string>& allowed) const;
    /// Refuses child elements not in `allowed`.
    void allowChildren(const std::set<std::string>& allowed) const;

    std::optional<std::string> text(const std::string& attribute) const;
    std::string text(const std::string& attribute, const std::string& fallback) const;
    std::string requiredText(const std::string& attribute) const;
    std::optional<double> number(const std::string& attribute) const;
    double number(const std::string& attribute, double fallback) const;
    double requiredNumber(const std::string& attribute) const;
    /// A number that must lie in [low, high].
    double number(const std::string& attribute, double fallback, double low, double high) const;
    /// A whole number in [low, high].
    int integer(const std::string& attribute, int fallback, int low, int high) const;
    /// true/on or false/off.
    bool flag(const std::string& attribute, bool fallback) const;
    /// A quantity with its unit ("12 mm"; a bare number is SI), in SI (Quantity.h).
    double quantity(const std::string& attribute, Dimension dimension) const;
    /// A quantity that must lie in [low, high] (SI).
    double quantity(const std::string& attribute, Dimension dimension, double fallback, double low,
                    double high) const;
    /// A slope, "1:40" or 0.025.
    double slope(const std::string& attribute, double fallback) const;

    std::optional<XmlElement> child(const std::string& name) const;
    std::vector<XmlElement> children(const std::string& name) const;

    /// An error located at this element (and attribute, if given).
    [[noreturn]] void fail(const std::string& message, const std::string& attribute = {}) const;

private:
    const tinyxml2::XMLElement* element_;
    const std::string* file_;
};

class XmlFile {
public:
    /// @throws Error if the file cannot be read or parsed, or its root is not `rootName`.
    XmlFile(const std::string& path, const std::string& rootName);
    ~XmlFile();
    XmlElement root() const;
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::unique_ptr<tinyxml2::XMLDocument> document_;
};

}  // namespace railwear::io
