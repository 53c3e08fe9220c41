#include "railwear/contact/Quantity.h"

#include <cmath>
#include <map>
#include <sstream>

#include "railwear/contact/Error.h"
#include "railwear/contact/TextFile.h"

namespace railwear {
namespace {

struct Unit {
    Dimension dimension;
    double factor;  // to SI
};

const std::map<std::string, Unit>& units() {
    using D = Dimension;
    static const std::map<std::string, Unit> table{
        {"-", {D::Dimensionless, 1.0}},
        {"m", {D::Length, 1.0}}, {"mm", {D::Length, 1e-3}}, {"cm", {D::Length, 1e-2}}, {"km", {D::Length, 1e3}},
        {"kg", {D::Mass, 1.0}}, {"t", {D::Mass, 1e3}}, {"Mt", {D::Mass, 1e9}},
        {"kg*m^2", {D::Inertia, 1.0}}, {"t*m^2", {D::Inertia, 1e3}},
        {"N", {D::Force, 1.0}}, {"kN", {D::Force, 1e3}}, {"MN", {D::Force, 1e6}},
        {"N/m", {D::Stiffness, 1.0}}, {"kN/m", {D::Stiffness, 1e3}}, {"MN/m", {D::Stiffness, 1e6}},
        {"N/mm", {D::Stiffness, 1e3}}, {"kN/mm", {D::Stiffness, 1e6}},
        {"N*s/m", {D::Damping, 1.0}}, {"kN*s/m", {D::Damping, 1e3}},
        {"N*m/rad", {D::RotationalStiffness, 1.0}}, {"kN*m/rad", {D::RotationalStiffness, 1e3}},
        {"MN*m/rad", {D::RotationalStiffness, 1e6}},
        {"N*m*s/rad", {D::RotationalDamping, 1.0}}, {"kN*m*s/rad", {D::RotationalDamping, 1e3}},
        {"m/s", {D::Speed, 1.0}}, {"km/h", {D::Speed, 1.0 / 3.6}},
        {"rad", {D::Angle, 1.0}}, {"mrad", {D::Angle, 1e-3}}, {"deg", {D::Angle, M_PI / 180.0}},
        {"s", {D::Time, 1.0}}, {"ms", {D::Time, 1e-3}},
        {"Pa", {D::Pressure, 1.0}}, {"kPa", {D::Pressure, 1e3}}, {"MPa", {D::Pressure, 1e6}}, {"GPa", {D::Pressure, 1e9}},
        {"m^3", {D::Volume, 1.0}}, {"mm^3", {D::Volume, 1e-9}},
        {"m^3/J", {D::WearCoefficient, 1.0}},
    };
    return table;
}

std::string unitsOf(Dimension d) {
    std::string out;
    for (const auto& [name, u] : units())
        if (u.dimension == d) out += (out.empty() ? "" : ", ") + name;
    return out;
}

}  // namespace

const char* siUnit(Dimension d) {
    switch (d) {
        case Dimension::Dimensionless: return "-";
        case Dimension::Length: return "m";
        case Dimension::Mass: return "kg";
        case Dimension::Inertia: return "kg*m^2";
        case Dimension::Force: return "N";
        case Dimension::Stiffness: return "N/m";
        case Dimension::Damping: return "N*s/m";
        case Dimension::RotationalStiffness: return "N*m/rad";
        case Dimension::RotationalDamping: return "N*m*s/rad";
        case Dimension::Speed: return "m/s";
        case Dimension::Angle: return "rad";
        case Dimension::Time: return "s";
        case Dimension::Pressure: return "Pa";
        case Dimension::Volume: return "m^3";
        case Dimension::WearCoefficient: return "m^3/J";
    }
    return "?";
}

std::vector<double> parseQuantities(const std::string& text, Dimension d, const std::string& what) {
    std::istringstream in(text);
    std::vector<std::string> tokens;
    for (std::string t; in >> t;) tokens.push_back(t);
    if (tokens.empty()) throw Error("expected a value in " + std::string(siUnit(d)), "", 0, what);
    double factor = 1.0;
    const auto u = units().find(tokens.back());
    if (u != units().end()) {
        if (u->second.dimension != d)
            throw Error("unit '" + tokens.back() + "' is not one of " + unitsOf(d), "", 0, what);
        factor = u->second.factor;
        tokens.pop_back();
    } else if (tokens.back().find_first_not_of("0123456789.+-eE") != std::string::npos) {
        throw Error("unknown unit '" + tokens.back() + "' (expected one of " + unitsOf(d) + ")", "", 0, what);
    }
    if (tokens.empty()) throw Error("expected a number before the unit", "", 0, what);
    std::vector<double> out;
    for (const std::string& t : tokens) out.push_back(io::parseNumber(t, what) * factor);
    return out;
}

double parseQuantity(const std::string& text, Dimension d, const std::string& what) {
    const std::vector<double> v = parseQuantities(text, d, what);
    if (v.size() != 1) throw Error("expected one value, found " + std::to_string(v.size()), "", 0, what);
    return v.front();
}

}  // namespace railwear
