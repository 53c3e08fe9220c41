#pragma once
/// @file
/// A wheel-wear project (the reference manual's Wear tab, section 16.1.1): the vehicle, the
/// configurations that represent the network — each a track with its rails, irregularities and
/// friction, a length S_i with the start of its wear section S_bi, and a set of speeds — with
/// their weights α_i and β_ij, the wear parameters, the contact model, finish conditions and
/// result options. Read from XML (format in the README); unknown elements and attributes and
/// values out of range are errors with file and line.

#include <optional>
#include <string>
#include <vector>

#include "railwear/contact/WheelRailContact.h"
#include "railwear/evolution/TrackDescription.h"
#include "railwear/vehicles/VehicleDescription.h"
#include "railwear/wear/WearModel.h"

namespace railwear {

struct ConfigurationSpeed {
    double speed = 0.0;   ///< v_ij [m/s]
    double weight = 1.0;  ///< β_ij
};

struct WearConfiguration {
    std::string name;
    double weight = 1.0;         ///< α_i
    double length = 0.0;         ///< S_i [m], where the run ends
    double wearStart = 0.0;      ///< S_bi [m]
    double trackLength = 0.0;    ///< of the track layout [m]: S_i unless a quick run ends early
    TrackDescription track;
    std::vector<ConfigurationSpeed> speeds;
    std::optional<std::string> identifierFile;  ///< "Identifiers: From file"
};

/// One finish condition: stop when a control parameter of any wheel crosses the limit.
struct FinishCondition {
    std::string parameter;  ///< Sd, Sh, qR, Tw, St, dSd, dSt
    bool below = true;      ///< Sd <, qR <, St <; otherwise Sh >, Tw >, dSd >, dSt >
    double limit = 0.0;     ///< [m]
};

struct WearSettings {
    int iterations = 1;         ///< N_it
    int steps = 1;              ///< N_ws
    double mileage = 10e3;      ///< km_step [m]
    double interval = 1e-3;     ///< h [m]
    bool symmetricWheelsets = false;
    bool symmetricWheels = false;
    bool interruptOnDegeneration = false;
    /// The contact tables (and the runs on them) are rebuilt once the profiles have moved by more
    /// than this since they were last built — the sum of the steps' largest depths [m]; 0 (the
    /// manual's scheme): at every step.
    double tableTolerance = 0.0;
    std::string model = "archard";
    WearParameters parameters;
};

/// Wheels whose rolling-contact-fatigue data set is saved ("Rolling contact fatigue" group).
struct RcfWheels {
    int wheelset = 1;                   ///< 1..N
    std::array<bool, 2> sides{true, true};  ///< left, right
};

struct WheelWearProject {
    std::string name, file;
    std::string vehicleFile;
    std::optional<std::string> vehicleIdentifiers;
    std::vector<WearConfiguration> configurations;
    WearSettings wear;
    /// The quick setting (the README's default run): wear settings and wear-section length.
    std::optional<WearSettings> quick;
    std::optional<double> quickWearLength;
    std::optional<int> quickSaveEvery;  ///< its steps between saved results
    ContactModel contact;
    std::vector<FinishCondition> finish;
    std::optional<std::string> resultsDirectory;  ///< "Directory for saving results"; --out overrides
    int saveEvery = 1;
    bool saveWearDepth = false;
    std::vector<RcfWheels> rcf;
    int recordsPerRevolution = 4;  ///< N_r
    int threads = 0;            ///< 0: all cores
};

/// @throws Error naming the file, line and field of bad data
WheelWearProject readWheelWearProject(const std::string& path);

/// The project as the quick setting runs it (wear settings and wear sections replaced).
WheelWearProject quickProject(const WheelWearProject& project);

}  // namespace railwear
