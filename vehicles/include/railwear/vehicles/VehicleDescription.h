#pragma once
/// @file
/// A rail vehicle as its data file describes it (VehicleFile.h): subsystem templates — car
/// body, wheelsets, and either two-axle bogies (primary and secondary suspension) or three-piece
/// freight bogies (side frames, bolster, spring sets with friction wedges, centre bowl, side
/// bearers) — filled with parameters. SI units; heights above the rail tops; lateral spacings
/// are distances between the left and right elements. Values the data could not source are
/// marked as assumed in the data files, not here.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>

#include "railwear/contact/WheelsetGeometry.h"

namespace railwear {

struct RigidBodyData {
    double mass = 0.0;                        ///< [kg]
    std::array<double, 3> inertia{};          ///< Ixx, Iyy, Izz about the centre of mass [kg·m²]
    double height = 0.0;                      ///< centre of mass above the rail tops [m]
};

/// Spring-dampers in three directions (x along the vehicle, y lateral, z vertical).
struct SpringDamperData {
    std::array<double, 3> stiffness{};  ///< [N/m]
    std::array<double, 3> damping{};    ///< [N·s/m]
    /// Resistance to tilting about x, y, z from the element's spread [N·m/rad] (not where the
    /// lower body spins: primary springs, bearing adapters)
    std::array<double, 3> rotationalStiffness{};
    double lateralSpacing = 0.0;        ///< between the left and right element [m]
    double height = 0.0;                ///< above the rail tops [m]
};

struct StopData {
    double clearance = 0.0;  ///< [m]
    double stiffness = 0.0;  ///< [N/m]
};

struct WheelsetData {
    RigidBodyData body;            ///< height: the nominal radius
    double radius = 0.46;          ///< nominal rolling radius [m]
    double backToBack = 1.360;     ///< [m]
    std::string profile = "S1002"; ///< standard name or file, left and right unless profileRight
    std::optional<std::string> profileRight;
    /// k ≥ 1: the spin answers torques with k·I_y (SpinInertiaScaling.h); 1 is the true wheelset.
    double spinInertiaFactor = 1.0;

    /// The dimensions the contact geometry takes (its default tread datum from the flange back).
    WheelsetDimensions dimensions() const {
        WheelsetDimensions d;
        d.backToBack = backToBack;
        d.nominalRadius = radius;
        return d;
    }
};

struct TwoAxleBogieData {
    RigidBodyData frame;
    double wheelbase = 0.0;
    SpringDamperData primary;    ///< per axlebox, at the axle height
    SpringDamperData secondary;  ///< per side, between bogie frame and car body
    double antiRollBar = 0.0;    ///< [N·m/rad], 0: none
    std::optional<StopData> lateralStop;  ///< secondary lateral bump stop
};

struct ThreePieceBogieData {
    RigidBodyData sideFrame, bolster;
    double wheelbase = 0.0;
    SpringDamperData bearingAdapter;  ///< per axle end, side frame on the wheelset, axle height
    SpringDamperData springSet;       ///< per side, bolster on the side frame
    double wedgeFriction = 0.1;       ///< relative friction coefficient φ of the wedges
    double wedgeStickStiffness = 2e7; ///< of the wedges' friction contact [N/m]
    SpringDamperData centreBowl;      ///< car body on the bolster (lateral spacing unused)
    double centreBowlFriction = 0.2;  ///< friction coefficient of the bowl in yaw
    double centreBowlRadius = 0.15;   ///< [m]
    double centreBowlStickStiffness = 5e6;  ///< in yaw [N·m/rad]
    SpringDamperData sideBearer;      ///< stiffness z and spacing; x, y unused
    double sideBearerClearance = 0.005;  ///< [m]
    double sideBearerFriction = 0.3;
    double sideBearerStickStiffness = 5e6;  ///< [N/m]
};

/// The track a vehicle file names as its own (gauge system and rails), a default for runs.
struct VehicleTrack {
    double gauge = 1.435, measuringDepth = 0.014, inclination = 1.0 / 40;
    std::string rail = "60E1";
    double friction = 0.3;
};

/// A named parameter: its value text (with unit) as the file or an override gives it.
struct Identifier {
    std::string value;
    std::string meaning;
    std::string file;  ///< where the value was given
    int line = 0;
};
using Identifiers = std::map<std::string, Identifier>;

struct VehicleDescription {
    std::string name, file;
    Identifiers identifiers;
    VehicleTrack track;
    WheelsetData wheelset;
    RigidBodyData carBody;
    double bogieCentres = 0.0;  ///< distance between the bogie centres [m]
    std::variant<TwoAxleBogieData, ThreePieceBogieData> bogie;
    double speed = 0.0;         ///< identifier v0, if the file sets it [m/s]
};

/// Car body, two bogies and four wheelsets [kg].
double vehicleMass(const VehicleDescription& v);
/// From the car body centre to the outermost wheelset: (bogie centres + wheelbase)/2 [m].
double halfWheelsetSpread(const VehicleDescription& v);

}  // namespace railwear
