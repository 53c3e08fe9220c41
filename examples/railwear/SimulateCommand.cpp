// railwear simulate: a vehicle from its data file run along tangent track (with irregularities)
// or a curve at constant speed; time histories as CSV, the real-time factor as the last line.
// railwear modes: the same run's linearised modes some way in (eigenvalues, frequencies, damping,
// the bodies carrying each mode and the explicit integrator's stable step).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "CommandLine.h"
#include "Commands.h"
#include "railwear/contact/AtomicFile.h"
#include "railwear/contact/Error.h"
#include "railwear/vehicles/VehicleFile.h"
#include "railwear/vehicles/VehicleRun.h"

namespace railwear::cli {
namespace {

constexpr const char* kSimulateHelp =
    "usage: railwear simulate VEHICLE.xml --speed KMH --length M [--curve RADIUS] [--cant MM]\n"
    "                         [--irregularities none|good|bad] [--seed N] [--identifiers FILE]\n"
    "                         [--inertial-rails] [--accuracy 1e-4] [--out DIR]\n"
    "Runs the vehicle at constant speed along the track (a curve, + to the left, starts after\n"
    "50 m of tangent) and writes DIR/time-histories.csv (default DIR: simulate-out): per\n"
    "wheelset y, yaw and per wheel Q, Y, Y/Q and creep forces. Prints the real-time factor\n"
    "(simulated seconds per wall second, one thread) as the last line.\n";

constexpr const char* kModesHelp =
    "usage: railwear modes VEHICLE.xml --speed KMH [--length M] [--settle S] [--curve RADIUS]\n"
    "                      [--cant MM] [--irregularities none|good|bad] [--seed N]\n"
    "                      [--identifiers FILE] [--inertial-rails] [--accuracy 1e-4]\n"
    "Runs the vehicle as railwear simulate does for --settle seconds (default 1; --length\n"
    "default 200 m), linearises it about the state reached and prints its modes as CSV, fastest\n"
    "first: eigenvalue (1/s), damped frequency, damping ratio, the step up to which\n"
    "Runge-Kutta-Merson damps the mode, and the bodies and mobilities carrying it (Ground axes).\n"
    "The last lines (stderr) name the mode that bounds the explicit step and the least damped one.\n";

const std::set<std::string> kRunValues{"speed", "length", "curve", "cant", "irregularities", "seed", "identifiers", "accuracy"};

// The vehicle file (with its identifier overrides) and the run settings both commands share.
struct VehicleRunOptions {
    VehicleDescription vehicle;
    RunSettings run;
};

VehicleRunOptions vehicleRunOptions(const CommandLine& cl, const char* command, double defaultLength) {
    if (cl.positionals().size() != 1)
        throw Error(std::string("give exactly one VEHICLE.xml (see railwear ") + command + " --help)");
    const auto speed = cl.number("speed");
    if (!speed) throw Error("--speed KMH is required");
    Identifiers overrides;
    if (const auto f = cl.value("identifiers")) overrides = readIdentifiers(*f);
    VehicleRunOptions o{readVehicle(cl.positionals().front(), overrides), {}};
    RunSettings& run = o.run;
    run.speed = *speed / 3.6;
    run.length = cl.number("length", defaultLength);
    if (!(run.length > 0.0)) throw Error("--length M is required");
    run.radius = cl.number("curve");
    run.cant = 1e-3 * cl.number("cant", 0.0);
    run.irregularities = cl.value("irregularities", "none");
    run.seed = static_cast<std::uint64_t>(cl.number("seed", 1.0));
    run.accuracy = cl.number("accuracy", run.accuracy);
    if (cl.flag("inertial-rails")) run.trackModel = TrackModel::InertialRails;
    return o;
}

std::set<std::string> with(std::set<std::string> names, std::initializer_list<const char*> more) {
    names.insert(more.begin(), more.end());
    return names;
}

}  // namespace

int runSimulate(const std::vector<std::string>& args) {
    const CommandLine cl(args, with(kRunValues, {"out"}), {"help", "inertial-rails"});
    if (cl.flag("help")) {
        std::fputs(kSimulateHelp, stdout);
        return 0;
    }
    const VehicleRunOptions o = vehicleRunOptions(cl, "simulate", std::numeric_limits<double>::quiet_NaN());
    const RunResult r = runVehicle(o.vehicle, o.run);

    const std::filesystem::path out = cl.value("out", "simulate-out");
    std::filesystem::create_directories(out);
    writeFileAtomically((out / "time-histories.csv").string(), r.csv);
    if (!r.failure.empty()) throw Error(r.failure + " (time histories up to there in " + (out / "time-histories.csv").string() + ")");
    std::fprintf(stderr, "%s: %.2f s simulated in %ld steps (%ld evaluations), largest |y| %.2f mm, largest Y/Q %.3f\n",
                 o.vehicle.name.c_str(), r.simulated, r.steps, r.evaluations, 1e3 * r.maxLateral, r.maxYQ);
    std::printf("real-time factor: %.2f\n", r.realTimeFactor());
    return 0;
}

int runModes(const std::vector<std::string>& args) {
    const CommandLine cl(args, with(kRunValues, {"settle"}), {"help", "inertial-rails"});
    if (cl.flag("help")) {
        std::fputs(kModesHelp, stdout);
        return 0;
    }
    const VehicleRunOptions o = vehicleRunOptions(cl, "modes", 200.0);
    const std::vector<VehicleMode> modes = vehicleModes(o.vehicle, o.run, cl.number("settle", 1.0));
    std::printf("mode,real_1_s,imag_1_s,frequency_Hz,damping_ratio,merson_step_ms,carried_by\n");
    const VehicleMode* bound = nullptr;
    const VehicleMode* leastDamped = nullptr;
    for (std::size_t k = 0; k < modes.size(); ++k) {
        const LinearisedMode& m = modes[k].mode;
        const double step = mersonStableStep(m.eigenvalue);
        std::printf("%zu,%.3f,%.3f,%.3f,%.4f,%.4g,\"%s\"\n", k + 1, m.eigenvalue.real(), m.eigenvalue.imag(), m.frequency(),
                    m.dampingRatio(), 1e3 * step, modes[k].carriedBy.c_str());
        if (!bound || step < mersonStableStep(bound->mode.eigenvalue)) bound = &modes[k];
        if (m.frequency() > 0.0 && (!leastDamped || m.dampingRatio() < leastDamped->mode.dampingRatio())) leastDamped = &modes[k];
    }
    if (bound)
        std::fprintf(stderr, "Runge-Kutta-Merson is stable up to %.3f ms, bounded by the mode at %.1f/s (%s)\n",
                     1e3 * mersonStableStep(bound->mode.eigenvalue), bound->mode.eigenvalue.real(), bound->carriedBy.c_str());
    if (leastDamped)
        std::fprintf(stderr, "least damped oscillation: %.2f Hz, damping ratio %.4f (%s)\n", leastDamped->mode.frequency(),
                     leastDamped->mode.dampingRatio(), leastDamped->carriedBy.c_str());
    return 0;
}

}  // namespace railwear::cli
