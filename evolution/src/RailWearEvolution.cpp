#include "railwear/evolution/RailWearEvolution.h"

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ConfigurationTrack.h"
#include "ExactNumbers.h"
#include "ResultsFiles.h"
#include "ResultsLayout.h"
#include "RunSupport.h"
#include "WearTask.h"
#include "railwear/contact/AtomicFile.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/ProfileIO.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/vehicles/VehicleFile.h"
#include "railwear/wear/ControlParameters.h"
#include "railwear/wear/ProfileWear.h"

namespace railwear {
namespace {

namespace fs = std::filesystem;
using detail::WearTask;

using detail::csvMillimetres;
using detail::iterationName;
using detail::kRailParametersFile;
using detail::kRailParametersHeader;

constexpr double kSampleInterval = 1e-3;  // rail RCF sampling [s]
constexpr const char* kStateFile = "state.rwstate";

// "experiment-NNN" (1-based), the experiment's files.
std::string experimentSlug(std::size_t n) {
    char b[32];
    std::snprintf(b, sizeof b, "experiment-%03zu", n + 1);
    return b;
}

// A CSV field in double quotes (quotes doubled).
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

// One numerical experiment, set up: its vehicle, speed and track (friction), weight α_i·β_ij.
struct Experiment {
    std::string name, family, alternatives;
    VehicleDescription vehicle;
    double speed = 0.0, weight = 0.0, mass = 0.0;
    std::shared_ptr<Track> track;
    Profile wheel;
};

struct Evolution {
    const RailWearProject& project;
    EvolutionOptions options;
    std::unique_ptr<WearModel> model;
    std::vector<Experiment> experiments;
    std::vector<Profile> reference, current;  // left, right rail
    std::string log;
    detail::AppendedFiles files;
    double scale = 0.0;                       // c_scale (16.18)
    std::vector<std::vector<WearHistogram>> booked;  // per experiment: its last iteration's rails' wear
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

    Evolution(const RailWearProject& p, const EvolutionOptions& o)
        : project(p), options(o), files(o.out, kRailParametersFile) {
        model = makeWearModel(p.wear.model, p.wear.parameters, p.file);
        const double length = p.wear.sectionEnd + 50.0;  // room for the vehicle beyond S_e
        const auto base = detail::makeTrack(p.track, length, p.file);
        reference = {base->rails.left, base->rails.right};
        current = reference;
        double meanMass = 0.0;
        for (std::size_t i = 0; i < p.families.size(); ++i)
            for (const RailWearExperiment& e : railWearExperiments(p, i)) {
                const VehicleFamily& f = p.families[i];
                const ExperimentSettings s = experimentSettings(p, e.values);
                if (!s.speed) throw Error("family '" + f.name + "': every experiment needs a speed (an alternative setting 'speed')", p.file);
                VehicleDescription v = readVehicle(f.vehicleFile, s.vehicle);
                auto track = std::make_shared<Track>(*base);
                track->rails.friction = s.friction;
                Profile wheel = loadProfileNamedIn(v.file, v.wheelset.profile, ProfileKind::Wheel);
                char name[200];
                std::snprintf(name, sizeof name, "%s experiment %zu", f.name.c_str(), experiments.size() + 1);
                if (p.wear.sectionBegin < halfWheelsetSpread(v) + 5.0)
                    throw Error("the wear section must start at least half the vehicle and 5 m in", p.file, 0, "section-start");
                const RailWearOutputs& o = p.outputs;
                if ((o.rcfRails[0] || o.rcfRails[1]) &&
                    (p.wear.sectionEnd - p.wear.sectionBegin) / o.rcfSections < *s.speed * kSampleInterval)
                    throw Error("the RCF rail sections lie closer than the " + f.name + " runs between two samples of " +
                                "its patches: fewer sections", p.file, 0, "sections");
                const double mass = vehicleMass(v);
                std::string alternatives;
                for (const std::string& l : e.labels) alternatives += (alternatives.empty() ? "" : " | ") + l;
                Experiment x{name, f.name, alternatives, std::move(v), *s.speed, f.weight * e.weight, mass, std::move(track), std::move(wheel)};
                meanMass += x.weight * x.mass;
                experiments.push_back(std::move(x));
            }
        scale = p.wear.tonnage / meanMass;
    }

    // Whether iteration `it` (1-based) saves its results, and its time histories.
    bool saves(int it) const { return it % project.outputs.saveEvery == 0 || it == project.wear.iterations; }
    bool savesVariables(int it) const {
        const int every = project.outputs.variablesEvery;
        return every > 0 && (it % every == 0 || it == project.wear.iterations);
    }

    // Per experiment, the contact (wheels and table on the current rails, mounted as the new
    // ones) of the first experiment with the same wheelset: one table per distinct wheel profile
    // and dimensions, built in parallel.
    std::vector<std::shared_ptr<const WheelsetTrackContact>> contactTables() const {
        const auto source = detail::firstAlike(experiments.size(), [&](std::size_t m, std::size_t n) {
            const Profile &a = experiments[m].wheel, &b = experiments[n].wheel;
            return a.points() == b.points() && a.flangeBack() == b.flangeBack() &&
                   experiments[m].vehicle.wheelset.dimensions() == experiments[n].vehicle.wheelset.dimensions();
        });
        std::vector<std::shared_ptr<const WheelsetTrackContact>> tables(experiments.size());
        detail::buildOnce(
            source,
            [&](std::size_t n) {
                const Experiment& x = experiments[n];
                auto contact = std::make_shared<WheelsetTrackContact>(x.track, x.wheel, x.wheel, x.vehicle.wheelset.dimensions(),
                                                                      project.contact);
                if (current[0].points() != reference[0].points() || current[1].points() != reference[1].points())
                    contact->setRailProfiles(current[0], current[1]);
                tables[n] = std::move(contact);
            },
            [&](std::size_t n, std::size_t from) { tables[n] = tables[from]; });
        return tables;
    }

    // All experiments of iteration `it` on the current rails; returns the weighted, scaled rail
    // histograms. Each experiment writes its own RCF data sets and time histories.
    std::array<WearHistogram, 2> runIteration(int it) {
        const RailWearOutputs& o = project.outputs;
        WearTask::Records records;
        if (saves(it)) records.rails = o.rcfRails, records.railSections = o.rcfSections, records.railInterval = kSampleInterval;
        if (savesVariables(it)) records.historyInterval = o.variablesInterval;
        const auto tables = contactTables();
        booked.assign(experiments.size(), {});
        tbb::parallel_for(std::size_t(0), experiments.size(), [&](std::size_t n) {
            const Experiment& x = experiments[n];
            // One contact for the four wheelsets (same profiles), on the experiment's track.
            auto contact = std::make_shared<WheelsetTrackContact>(x.track, *tables[n]);
            const double half = halfWheelsetSpread(x.vehicle);
            WearTask task(x.name, x.vehicle, x.track, project.contact, {contact, contact, contact, contact}, nullptr,
                          model.get(), x.speed, half + 5.0, project.wear.interval,
                          WearSection{project.wear.sectionBegin, project.wear.sectionEnd}, records);
            task.advanceTo(project.wear.sectionEnd + half + 0.5);  // the last wheelset past S_e
            std::vector<WearHistogram> h{WearHistogram(current[0].length(), project.wear.interval),
                                         WearHistogram(current[1].length(), project.wear.interval)};
            for (std::size_t k = 0; k < task.vehicle().wheelsets().size(); ++k)
                for (int m = 0; m < 2; ++m) h[m].add(task.recorder(k).rail(static_cast<Side>(m)), 1.0);
            booked[n] = std::move(h);
            writeRecords(it, n, task);
        });
        std::array<WearHistogram, 2> sum{WearHistogram(current[0].length(), project.wear.interval),
                                         WearHistogram(current[1].length(), project.wear.interval)};
        for (std::size_t n = 0; n < experiments.size(); ++n)  // fixed order: the same for any thread count
            for (int m = 0; m < 2; ++m) sum[m].add(booked[n][m], experiments[n].weight * scale);
        return sum;
    }

    // rcf/iteration-NNNNNN/experiment-NNN-side.csv (wheelset after wheelset) and
    // variables/iteration-NNNNNN/experiment-NNN.csv of experiment n, where it recorded them.
    void writeRecords(int it, std::size_t n, const WearTask& task) const {
        const fs::path out(options.out);
        std::array<std::string, 2> rcf;
        for (const auto& [k, recorder] : task.rcf()) {
            const auto rows = recorder->take();
            for (int m = 0; m < 2; ++m) rcf[m] += rows[m];
        }
        for (int m = 0; m < 2; ++m) {
            if (rcf[m].empty()) continue;  // not recorded on this rail (or not this iteration)
            const fs::path dir = out / "rcf" / iterationName(it);
            fs::create_directories(dir);
            writeFileAtomically((dir / (experimentSlug(n) + "-" + detail::sideName(m) + ".csv")).string(),
                                detail::kRailRcfHeader + rcf[m]);
        }
        if (TimeHistory* history = task.history()) {
            const fs::path dir = out / "variables" / iterationName(it);
            fs::create_directories(dir);
            writeFileAtomically((dir / (experimentSlug(n) + ".csv")).string(), history->take());
        }
    }

    // The experiment that booked the most weighted wear into any one bin of either rail in the
    // last iteration: where a burst of wear came from.
    std::string heaviestExperiment() const {
        std::size_t heaviest = 0;
        double most = -1.0;
        for (std::size_t n = 0; n < experiments.size(); ++n)
            for (const WearHistogram& h : booked[n])
                if (experiments[n].weight * h.largest() > most) {
                    most = experiments[n].weight * h.largest();
                    heaviest = n;
                }
        return experiments[heaviest].name;
    }

    // Eq. 16.21 for both rails; returns the largest depth.
    double update(const std::array<WearHistogram, 2>& h, int iteration) {
        ProfileWearOptions o;
        o.degeneration = project.wear.interruptOnDegeneration ? DegenerationPolicy::Stop : DegenerationPolicy::RollBack;
        double deepest = 0.0;
        for (int m = 0; m < 2; ++m) {
            const WornProfile worn = wearRailProfile(current[m], WearDistribution(h[m]),
                                                     project.wear.sectionEnd - project.wear.sectionBegin, o);
            deepest = std::max(deepest, worn.maxDepth);
            if (!worn.rolledBack.empty())
                log += "iteration " + std::to_string(iteration) + ": " + toString(static_cast<Side>(m)) +
                       " rail: degenerated section rolled back\n";
            current[m] = worn.profile;
            current[m].setName(reference[m].name());
        }
        return deepest;
    }

    // The saved iteration's files; `before`: the rails before it (for the wear depth).
    void record(int iteration, const std::vector<Profile>& before) {
        const fs::path out(options.out);
        fs::create_directories(detail::railProfileFile(out, iteration, 0).parent_path());
        std::string rows;
        char b[160];
        for (int m = 0; m < 2; ++m) {
            const char* side = detail::sideName(m);
            writeProfile(detail::railProfileFile(out, iteration, m).string(), current[m]);
            const RailControlParameters w = railControlParameters(current[m], reference[m]);
            std::snprintf(b, sizeof b, "%d,%.3f,%s,%.4f,%.4f,%.4f,%.4f\n", iteration,
                          iteration * project.wear.tonnage * 1e-9, side, csvMillimetres(w.W1), csvMillimetres(w.W2),
                          csvMillimetres(w.W3), csvMillimetres(w.W4));
            rows += b;
        }
        files.appendCsv(rows);
        if (project.outputs.wearDepth && iteration > 0) writeDepth(iteration, before);
        files.appendLog(log);
    }

    // wear-depth/iteration-NNNNNN.csv: the depth of the iteration and in total.
    void writeDepth(int iteration, const std::vector<Profile>& before) const {
        const fs::path file = detail::railDepthFile(options.out, iteration);
        fs::create_directories(file.parent_path());
        std::string text = "rail,arc_mm,iteration_depth_mm,total_depth_mm\n";
        for (int m = 0; m < 2; ++m) text += detail::depthRows(detail::sideName(m), reference[m], before[m], current[m]);
        writeFileAtomically(file.string(), text);
    }

    // What a saved state depends on: not the number of iterations (a run may be continued for
    // more), but the tonnage, the section and the experiments.
    std::string settings() const {
        char b[160];
        std::snprintf(b, sizeof b, "settings %a %a %a %zu", project.wear.tonnage, project.wear.sectionBegin,
                      project.wear.sectionEnd, experiments.size());
        return b;
    }

    void saveState(int iteration) const {
        std::ostringstream out;
        out << "railwear-rail-wear-state 1\n" << settings() << "\n" << iteration;
        files.writeLengths(out);
        out << "\n";
        detail::writeProfilesExact(out, current);
        writeFileAtomically((fs::path(options.out) / kStateFile).string(), out.str());
    }

    int loadState() {
        const fs::path out(options.out);
        const std::string path = (out / kStateFile).string();
        std::ifstream f(path);
        if (!f) throw Error("nothing to continue: no " + std::string(kStateFile) + " in the results directory", path);
        std::string magic, saved;
        int version = 0, iteration = 0;
        f >> magic >> version;
        if (magic != "railwear-rail-wear-state" || version != 1) throw Error("not a RailWear rail-wear state file", path);
        f.get();
        std::getline(f, saved);
        if (saved != settings())
            throw Error("the state was saved by a run with other settings (the quick setting and --full differ): "
                        "continue with the settings it was started with", path);
        f >> iteration;
        files.readLengths(f);
        if (!f || iteration < 0 || iteration > project.wear.iterations) throw Error("the state file is damaged (position)", path);
        current = detail::readProfilesExact(f, reference);
        files.cutBack();
        return iteration;
    }

    void startFiles() {
        const fs::path out(options.out);
        fs::remove(out / kStateFile);
        files.start(kRailParametersHeader);
        std::string list = "experiment,family,weight,speed_kmh,mass_t,alternatives\n";
        char b[160];
        for (std::size_t n = 0; n < experiments.size(); ++n) {
            const Experiment& x = experiments[n];
            std::snprintf(b, sizeof b, ",%.8g,%.4g,%.4g,", x.weight, 3.6 * x.speed, 1e-3 * x.mass);
            list += std::to_string(n + 1) + "," + quoted(x.family) + b + quoted(x.alternatives) + "\n";
        }
        writeFileAtomically((out / "experiments.csv").string(), list);
    }

    void progress(int done) const {
        if (options.quiet) return;
        std::fprintf(stderr, "\r%s iteration %d/%d %.1f Mt W1 %.3f/%.3f mm ",
                     detail::progressBar(done, project.wear.iterations, started).c_str(), done, project.wear.iterations,
                     done * project.wear.tonnage * 1e-9, 1e3 * railControlParameters(current[0], reference[0]).W1,
                     1e3 * railControlParameters(current[1], reference[1]).W1);
        std::fflush(stderr);
    }
};

}  // namespace

RailWearResult runRailWear(const RailWearProject& project, const EvolutionOptions& options) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, detail::threadCount(options, project.threads));
    fs::create_directories(options.out);
    Evolution e(project, options);
    int first = 0;
    if (options.resume) {
        first = e.loadState();
        e.log += "continued at iteration " + std::to_string(first) + "\n";
    } else {
        e.startFiles();
        char b[160];
        std::snprintf(b, sizeof b, "%zu numerical experiments per iteration; c_scale = %.6g (M_it %.4g t over the mean vehicle)\n",
                      e.experiments.size(), e.scale, project.wear.tonnage * 1e-3);
        e.log += b;
        e.record(0, e.current);
        e.saveState(0);
    }
    RailWearResult result;
    result.stopReason = "done";
    result.iterations = first;
    detail::BurstReport bursts("iteration", "iterations", options.quiet);
    for (int it = first; it < project.wear.iterations; ++it) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto h = e.runIteration(it + 1);
        const auto t1 = std::chrono::steady_clock::now();
        const std::vector<Profile> before = e.current;
        const double depth = e.update(h, it + 1);
        bursts.next(it + 1, depth, [&] { return e.heaviestExperiment(); }, e.log);
        char b[160];
        std::snprintf(b, sizeof b, "iteration %d: largest depth %.4f mm; runs %.2f s\n", it + 1, 1e3 * depth,
                      std::chrono::duration<double>(t1 - t0).count());
        e.log += b;
        if (e.saves(it + 1)) {
            e.record(it + 1, before);
            e.saveState(it + 1);
        }
        e.progress(it + 1);
        result.iterations = it + 1;
    }
    if (!options.quiet) std::fprintf(stderr, "\n");
    result.tonnage = result.iterations * project.wear.tonnage;
    result.bursts = bursts.count();
    result.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - e.started).count();
    e.log += "stopped: " + result.stopReason + "\n";
    e.files.appendLog(e.log);
    return result;
}

}  // namespace railwear
