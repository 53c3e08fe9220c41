#pragma once
/// @file
/// Physical quantities in input files: a number with its unit, "1220 kN/m", "0.475 m",
/// "84.5 t", converted to SI. Each input field expects one dimension; a unit of another
/// dimension, or an unknown unit, is an error naming the field. A bare number is taken in the
/// SI unit of the dimension.

#include <string>
#include <vector>

namespace railwear {

enum class Dimension {
    Dimensionless,
    Length,
    Mass,
    Inertia,              ///< kg·m²
    Force,
    Stiffness,            ///< N/m
    Damping,              ///< N·s/m
    RotationalStiffness,  ///< N·m/rad
    RotationalDamping,    ///< N·m·s/rad
    Speed,
    Angle,
    Time,
    Pressure,             ///< Pa
    Volume,               ///< m³ (wear volumes)
    WearCoefficient,      ///< m³/J
};

/// The SI unit of a dimension as written in files ("N/m", "kg*m^2", …).
const char* siUnit(Dimension d);

/// "value [unit]" in SI. @throws Error naming `what` for a bad number or unit.
double parseQuantity(const std::string& text, Dimension dimension, const std::string& what);
/// Several values sharing one unit at the end: "31391 3884 1220 kN/m".
std::vector<double> parseQuantities(const std::string& text, Dimension dimension,
                                    const std::string& what);

}  // namespace railwear
