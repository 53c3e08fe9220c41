#pragma once
/// @file
/// A rail-wear project (reference manual 16.2.1): the traffic of a track section as families of
/// alternatives — vehicle files with family weights α_i (their share of the fleet) — each with a
/// hierarchy of parameters: named groups (Mass, Speed, Friction factor, Wheel profile, …) whose
/// alternatives set one or more identifiers together and carry a weight. The tree of
/// alternatives is the product of a family's groups; a numerical experiment's weight β_ij is
/// the product of its alternatives' weights. The track, contact model and rail profiles are
/// shared by all vehicles; the wear parameters are the manual's: iterations N_it, tonnage per
/// iteration M_it, accumulation interval, wear section [S_b, S_e], interrupt on degeneration,
/// wear model.
///
/// Identifiers an alternative may set: the vehicle file's own (mass, inertia, wheel profile …,
/// declared there), and the run's: `speed`, `friction-left`, `friction-right` (rail heads),
/// `friction-left-side`, `friction-right-side` (gauge faces). Values are written as in
/// identifier files, with units ("84.5 t", "40 km/h").

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "railwear/contact/WheelRailContact.h"
#include "railwear/evolution/TrackDescription.h"
#include "railwear/vehicles/VehicleDescription.h"
#include "railwear/wear/WearModel.h"

namespace railwear {

/// One identifier set to a value (text with its unit).
struct ParameterValue {
    std::string identifier, value;
    int line = 0;  ///< in the project file
};

/// One alternative of a group: identifiers set together, and its weight.
struct GroupAlternative {
    double weight = 1.0;
    std::vector<ParameterValue> values;
    std::string label;  ///< for the tree: "mc=84.5 t, Jc=…"
};

struct ParameterGroup {
    std::string name;
    std::vector<GroupAlternative> alternatives;  ///< weights add up to 1
};

struct VehicleFamily {
    std::string name, vehicleFile;
    double weight = 1.0;  ///< α_i
    std::vector<ParameterGroup> groups;
};

struct RailWearSettings {
    int iterations = 100;         ///< N_it
    double tonnage = 1e9;         ///< M_it [kg] (1 Mt)
    double interval = 1e-3;       ///< h [m]
    double sectionBegin = 50.0;   ///< S_b [m]
    double sectionEnd = 850.0;    ///< S_e [m]
    bool interruptOnDegeneration = false;
    std::string model = "archard";
    WearParameters parameters;
};

/// What an iteration saves besides the rail profiles and W1–W4 (all every `saveEvery`
/// iterations and at the last; the time histories every `variablesEvery`).
struct RailWearOutputs {
    int saveEvery = 1;
    bool wearDepth = false;          ///< wear-depth/iteration-NNNNNN.csv
    int variablesEvery = 0;          ///< the list of variables (TimeHistory.h); 0: never
    double variablesInterval = 0.01; ///< their sampling [s]
    std::array<bool, 2> rcfRails{};  ///< RCF data sets of the left / right rail
    int rcfSections = 100;           ///< at so many sections of the wear section
};

struct RailWearProject {
    std::string name, file;
    std::vector<VehicleFamily> families;  ///< α_i add up to 1
    TrackDescription track;
    ContactModel contact;
    RailWearSettings wear;
    std::optional<RailWearSettings> quick;  ///< the README's default run
    /// What else the quick setting changes: the track model and the contact's damping ratio
    /// (the manual's inertial rails and 0.01 s cost our explicit integrator 6 and over 7 times).
    std::optional<TrackModel> quickTrackModel;
    std::optional<double> quickDampingRatio;  ///< [s]
    RailWearOutputs outputs;
    int threads = 0;
};

/// One numerical experiment: a family with one alternative of each of its groups.
struct RailWearExperiment {
    std::size_t family = 0;
    double weight = 1.0;  ///< β_ij, the product of its alternatives' weights
    std::vector<ParameterValue> values;
    std::vector<std::string> labels;  ///< the alternative of each group
};

/// What values set: the run's speed and rail friction (the project's track friction where not
/// set), and the vehicle's identifiers.
struct ExperimentSettings {
    std::optional<double> speed;  ///< [m/s]
    std::array<RailFriction, 2> friction;
    Identifiers vehicle;
};
/// @throws Error naming the project file and line of a value that is not a speed or friction
ExperimentSettings experimentSettings(const RailWearProject& project, const std::vector<ParameterValue>& values);

/// Every alternative is checked: run identifiers parse, vehicle identifiers are declared by the
/// family's vehicle file and their values fit it.
/// @throws Error naming the file, line and field of bad data
RailWearProject readRailWearProject(const std::string& path);

/// The project as the quick setting runs it (its <quick> wear settings), or as it is.
RailWearProject quickProject(const RailWearProject& project);

/// The tree of alternatives of a family, in a fixed order (the first group varies slowest).
std::vector<RailWearExperiment> railWearExperiments(const RailWearProject& project, std::size_t family);

/// The tree of every family as text (railwear rail-wear --dry-run): groups, experiments with
/// their weights α_i·β_ij, counts and weight sums.
std::string describeAlternatives(const RailWearProject& project);

}  // namespace railwear
