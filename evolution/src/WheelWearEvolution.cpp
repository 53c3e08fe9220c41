#include "railwear/evolution/WheelWearEvolution.h"

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>

#include <cctype>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>

#include "ConfigurationTrack.h"
#include "ExactNumbers.h"
#include "ResultsFiles.h"
#include "RunSupport.h"
#include "ResultsLayout.h"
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
using detail::buildOnce;
using detail::csvMillimetres;
using detail::depthFile;
using detail::firstAlike;
using detail::kParametersFile;
using detail::kParametersHeader;
using detail::profileFile;
using detail::sideName;
using detail::stepName;
using detail::WearTask;
using detail::wheelName;

constexpr const char* kStateFile = "state.rwstate";

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Everything a run needs, built from the project.
struct Evolution {
    const WheelWearProject& project;
    EvolutionOptions options;
    std::unique_ptr<WearModel> model;
    VehicleDescription vehicle;
    std::vector<VehicleDescription> vehicles;     // per configuration: with its identifiers
    std::vector<std::shared_ptr<Track>> tracks;   // per configuration
    std::vector<Profile> reference, current;      // per wheel: wheelset k, side m at 2k + m
    std::vector<Profile> tabled;                  // per wheel: what the contact tables were built of
    double drift = 0.0;                           // Σ of the steps' largest depths since [m]
    std::vector<double> radiusAtZero;             // per wheel
    std::vector<double> halfLength;               // per configuration: of the vehicle
    int wheelsets = 4;
    std::vector<std::vector<std::shared_ptr<WheelsetTrackContact>>> contacts;  // [configuration][wheelset]
    std::vector<std::unique_ptr<WearTask>> tasks;
    std::vector<std::pair<int, int>> taskIndex;   // (configuration, speed)
    std::vector<std::string> boundary;            // per task: its state at the last wear step
    std::string log;                              // lines not yet appended to run.log
    detail::AppendedFiles files;                  // control-parameters.csv and run.log
    std::vector<std::size_t> order;               // tasks, the longest runs first
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

    Evolution(const WheelWearProject& p, const EvolutionOptions& o)
        : project(p), options(o), files(o.out, kParametersFile) {
        model = makeWearModel(p.wear.model, p.wear.parameters, p.file);
        Identifiers ids;
        if (p.vehicleIdentifiers) ids = readIdentifiers(*p.vehicleIdentifiers);
        vehicle = readVehicle(p.vehicleFile, ids);
        const WheelsetData& w = vehicle.wheelset;
        const Profile left = loadProfileNamedIn(vehicle.file, w.profile, ProfileKind::Wheel);
        const Profile right = loadProfileNamedIn(vehicle.file, w.profileRight.value_or(w.profile), ProfileKind::Wheel);
        const WheelsetDimensions dims = w.dimensions();
        for (int k = 0; k < wheelsets; ++k)
            for (const Profile* pr : {&left, &right}) {
                reference.push_back(*pr);
                radiusAtZero.push_back(mountWheel(*pr, dims).radiusAtZero);
            }
        current = tabled = reference;
        if (p.wear.symmetricWheels && left.length() != right.length())
            throw Error("symmetrical wear of the wheels of a wheelset needs the same profile on both wheels", p.file);
        for (const WearConfiguration& c : p.configurations) {
            Identifiers own = ids;  // the configuration's identifiers over the project's
            if (c.identifierFile)
                for (auto& [name, value] : readIdentifiers(*c.identifierFile)) own.insert_or_assign(name, value);
            vehicles.push_back(c.identifierFile ? readVehicle(p.vehicleFile, own) : vehicle);
            const double half = halfWheelsetSpread(vehicles.back());
            halfLength.push_back(half);
            if (c.wearStart < half + 5.0)
                throw Error("configuration '" + c.name + "': the wear section must start at least " +
                                std::to_string(half + 5.0) + " m in (half the vehicle and 5 m)", p.file, 0, "wear-start");
            if (c.length - c.wearStart <= 2.0 * half)
                throw Error("configuration '" + c.name + "': the wear section is shorter than the vehicle", p.file, 0, "length");
            // Beyond the configuration's end, room for the front of the vehicle.
            tracks.push_back(detail::makeTrack(c.track, std::max(c.trackLength, c.length) + half + 20.0, p.file));
        }
        for (const RcfWheels& w : p.rcf)
            if (w.wheelset > wheelsets)
                throw Error("<rcf wheelset=\"" + std::to_string(w.wheelset) + "\">: the vehicle has " +
                                std::to_string(wheelsets) + " wheelsets", p.file, 0, "wheelset");
    }

    // The wheelset whose contact table wheelset k uses: with symmetrical wear of the wheelsets
    // the first and last (second and last but one, …) wear alike, so they share one table.
    int tableOwner(int k) const { return project.wear.symmetricWheelsets ? std::min(k, wheelsets - 1 - k) : k; }

    // (configuration, wheelset) of every table of its own.
    std::vector<std::pair<std::size_t, int>> ownTables() const {
        std::vector<std::pair<std::size_t, int>> out;
        for (std::size_t i = 0; i < tracks.size(); ++i)
            for (int k = 0; k < wheelsets; ++k)
                if (tableOwner(k) == k) out.emplace_back(i, k);
        return out;
    }

    static bool sameProfile(const Profile& a, const Profile& b) {
        return a.points() == b.points() && a.flangeBack() == b.flangeBack();
    }
    static bool sameWheels(const std::vector<Profile>& profiles, int a, int b) {
        return sameProfile(profiles[2 * a], profiles[2 * b]) && sameProfile(profiles[2 * a + 1], profiles[2 * b + 1]);
    }

    void buildContacts() {
        const WheelsetData& w = vehicle.wheelset;
        const WheelsetDimensions dims = w.dimensions();
        contacts.assign(tracks.size(), std::vector<std::shared_ptr<WheelsetTrackContact>>(wheelsets));
        const auto jobs = ownTables();
        const auto source = firstAlike(jobs.size(), [&](std::size_t m, std::size_t n) {
            return tracks[jobs[m].first]->rails.laysSameAs(tracks[jobs[n].first]->rails) &&
                   sameWheels(reference, jobs[m].second, jobs[n].second) && sameWheels(tabled, jobs[m].second, jobs[n].second);
        });
        buildOnce(
            source,
            [&](std::size_t n) {
                const auto [i, k] = jobs[n];
                // Mounted as new, whatever the current wear: a worn profile keeps the new one's mounting.
                contacts[i][k] = std::make_shared<WheelsetTrackContact>(tracks[i], reference[2 * k], reference[2 * k + 1],
                                                                         dims, project.contact);
                if (tabled[2 * k].points() != reference[2 * k].points() ||
                    tabled[2 * k + 1].points() != reference[2 * k + 1].points())
                    contacts[i][k]->setWheelProfiles(tabled[2 * k], tabled[2 * k + 1]);
            },
            [&](std::size_t n, std::size_t from) {
                const auto [i, k] = jobs[n];
                contacts[i][k] = std::make_shared<WheelsetTrackContact>(tracks[i], *contact(jobs[from]));
            });
        for (auto& c : contacts)
            for (int k = 0; k < wheelsets; ++k) c[k] = c[tableOwner(k)];
        followWear();
    }

    // The tables carry the wheels' wear since they were built to first order (UntabledWear.h):
    // computed once for wheels that the symmetries made alike. The runs go on without a restart:
    // the first stage of each one's next step reuses the last derivative, from the step before's
    // wear (a depth of 0.4–1 µm a step in the full sample), as its later stages see the new.
    void followWear() {
        std::vector<UntabledWear> wear(current.size());
        const auto like = firstAlike(current.size(), [&](std::size_t m, std::size_t n) {
            return sameProfile(tabled[m], tabled[n]) && sameProfile(current[m], current[n]);
        });
        buildOnce(
            like,
            [&](std::size_t w) {
                if (!sameProfile(tabled[w], current[w])) wear[w] = UntabledWear(tabled[w], current[w]);
            },
            [&](std::size_t w, std::size_t from) { wear[w] = wear[from]; });
        for (const auto& [i, k] : ownTables()) contacts[i][k]->setUntabledWear(wear[2 * k], wear[2 * k + 1]);
    }
    WheelsetTrackContact* contact(std::pair<std::size_t, int> job) const { return contacts[job.first][job.second].get(); }

    // Fresh runs from the start of every configuration with the current profiles.
    void startIteration() {
        taskIndex.clear();
        for (std::size_t i = 0; i < project.configurations.size(); ++i)
            for (std::size_t j = 0; j < project.configurations[i].speeds.size(); ++j) taskIndex.emplace_back(i, j);
        tasks.resize(taskIndex.size());
        order.resize(taskIndex.size());
        std::iota(order.begin(), order.end(), std::size_t(0));
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return runTime(a) > runTime(b); });
        forEachTask([&](std::size_t n) { tasks[n] = makeTask(n); });
    }

    // f(n) for every task, the longest runs first, each handed to the next free thread, so that
    // the threads are not left waiting on one long run at the end of a step.
    template <class F>
    void forEachTask(F&& f) const {
        std::atomic<std::size_t> next{0};
        tbb::task_group group;
        for (int t = 0; t < tbb::this_task_arena::max_concurrency(); ++t)
            group.run([&] {
                for (std::size_t k; (k = next++) < order.size();) f(order[k]);
            });
        group.wait();
    }
    // Simulated time of a task's wear step [s].
    double runTime(std::size_t n) const {
        const auto [i, j] = taskIndex[n];
        return stepLength(i) / project.configurations[i].speeds[j].speed;
    }

    std::unique_ptr<WearTask> makeTask(std::size_t n) const {
        const auto [i, j] = taskIndex[n];
        const WearConfiguration& c = project.configurations[i];
        char name[160];
        std::snprintf(name, sizeof name, "%s at %.0f km/h", c.name.c_str(), 3.6 * c.speeds[j].speed);
        WearTask::Records records;
        for (const RcfWheels& w : project.rcf) records.wheels.emplace_back(w.wheelset - 1, w.sides);
        records.wheelInterval = 2.0 * M_PI * vehicle.wheelset.radius / (c.speeds[j].speed * project.recordsPerRevolution);
        return std::make_unique<WearTask>(name, vehicles[i], tracks[i], project.contact, contacts[i], model.get(),
                                          nullptr, c.speeds[j].speed, halfLength[i] + 5.0, project.wear.interval,
                                          WearSection{c.wearStart, c.length}, records);
    }

    // Every task goes on from the state it reached, rebuilt afresh (where a state is saved): a
    // run continued from the state file then takes the very same steps as one that went on (a
    // System keeps guesses and an integrator its step-size history).
    void restartTasks() {
        boundary.resize(tasks.size());
        forEachTask([&](std::size_t n) {
            boundary[n] = tasks[n]->state();
            tasks[n] = makeTask(n);
            tasks[n]->restore(boundary[n]);
        });
    }

    double stepLength(std::size_t i) const {
        const WearConfiguration& c = project.configurations[i];
        return (c.length - c.wearStart - 2.0 * halfLength[i]) / project.wear.steps;
    }
    // Car body station at the start of wear step k of configuration i.
    double stepStart(std::size_t i, int k) const {
        return project.configurations[i].wearStart + halfLength[i] + k * stepLength(i);
    }

    // Every run's next stretch; returns what the slowest run took, for the log: its name, wall
    // time and integrator effort (the step's critical path: the lock-step waits for it).
    std::string runStep(int k) {
        std::vector<double> wall(tasks.size());
        forEachTask([&](std::size_t n) {
            const auto t0 = std::chrono::steady_clock::now();
            tasks[n]->advanceTo(stepStart(taskIndex[n].first, k + 1));
            wall[n] = seconds(std::chrono::steady_clock::now() - t0);
        });
        const std::size_t slowest = std::max_element(wall.begin(), wall.end()) - wall.begin();
        const WearTask::Effort effort = tasks[slowest]->lastEffort();
        char b[200];
        std::snprintf(b, sizeof b, "%s, %.2f s, %d integrator steps, %d evaluations", tasks[slowest]->name().c_str(),
                      wall[slowest], effort.steps, effort.evaluations);
        return b;
    }

    // Eq. 16.11, 16.15: what a run's wear weighs in the step's wear: its configuration's and
    // speed's weights and the mileage scaling.
    double weightOf(std::size_t n) const {
        const auto [i, j] = taskIndex[n];
        const WearConfiguration& c = project.configurations[i];
        return c.weight * c.speeds[j].weight * project.wear.mileage / stepLength(i);
    }

    // The run that booked the most weighted wear into any one bin of any wheel: where a burst
    // of wear came from.
    std::string heaviestRun() const {
        std::size_t heaviest = 0;
        double most = -1.0;
        for (std::size_t n = 0; n < tasks.size(); ++n) {
            double largest = 0.0;
            for (int k = 0; k < wheelsets; ++k)
                for (Side side : {Side::Left, Side::Right})
                    largest = std::max(largest, tasks[n]->recorder(k).wheel(side).largest());
            if (weightOf(n) * largest > most) {
                most = weightOf(n) * largest;
                heaviest = n;
            }
        }
        return tasks[heaviest]->name();
    }

    // Eq. 16.11, 16.13–16.15: the weighted, scaled, symmetrised histogram of every wheel.
    std::vector<WearHistogram> combine() const {
        std::vector<WearHistogram> h;
        for (int k = 0; k < wheelsets; ++k)
            for (int m = 0; m < 2; ++m) h.emplace_back(current[2 * k + m].length(), project.wear.interval);
        for (std::size_t n = 0; n < tasks.size(); ++n) {  // fixed order: bit-identical for any thread count
            const double weight = weightOf(n);
            // Booked on the tabled profiles, which lag the current ones by micrometres: stretched
            // onto the current arcs (once a profile's length crosses a bin boundary, the bin
            // counts differ; the full sample met that at 40,000 km).
            for (int k = 0; k < wheelsets; ++k)
                for (int m = 0; m < 2; ++m) {
                    WearHistogram& into = h[2 * k + m];
                    into.add(tasks[n]->recorder(k).wheel(static_cast<Side>(m)).stretchedTo(into.arcLength()), weight);
                }
        }
        if (project.wear.symmetricWheels)
            for (int k = 0; k < wheelsets; ++k) average(h[2 * k], h[2 * k + 1]);
        if (project.wear.symmetricWheelsets)
            for (int k = 0; k < wheelsets / 2; ++k)
                for (int m = 0; m < 2; ++m) average(h[2 * k + m], h[2 * (wheelsets - 1 - k) + m]);
        return h;
    }

    static void average(WearHistogram& a, WearHistogram& b) {
        WearHistogram sum = a;
        sum.add(b, 1.0);
        sum.scale(0.5);
        a = sum;
        b = sum;
    }

    // Eq. 16.16–16.17 for every wheel; the contact tables follow once the profiles have moved by
    // more than the tolerance since they were built. Returns the largest depth and whether the
    // tables were rebuilt.
    std::pair<double, bool> update(const std::vector<WearHistogram>& h, int step) {
        ProfileWearOptions o;
        o.degeneration = project.wear.interruptOnDegeneration ? DegenerationPolicy::Stop : DegenerationPolicy::RollBack;
        double deepest = 0.0;
        std::vector<Profile> next = current;
        // Wheels that the symmetries made alike wear alike: the update is the same function of
        // the same profile, histogram and radius.
        const auto like = firstAlike(current.size(), [&](std::size_t m, std::size_t n) {
            return sameProfile(current[m], current[n]) && h[m].volumes() == h[n].volumes() && radiusAtZero[m] == radiusAtZero[n];
        });
        std::vector<std::optional<WornProfile>> worn(current.size());
        buildOnce(
            like, [&](std::size_t w) { worn[w] = wearWheelProfile(current[w], WearDistribution(h[w]), radiusAtZero[w], o); },
            [&](std::size_t w, std::size_t from) { worn[w] = worn[from]; });
        for (std::size_t w = 0; w < current.size(); ++w) {
            deepest = std::max(deepest, worn[w]->maxDepth);
            if (!worn[w]->rolledBack.empty())
                log += "step " + std::to_string(step) + ": wheelset " + std::to_string(w / 2 + 1) + " " + sideName(w % 2) +
                       ": degenerated section rolled back (" + std::to_string(worn[w]->rolledBackVolume * 1e9) + " mm^3)\n";
            next[w] = worn[w]->profile;
            next[w].setName(reference[w].name());
        }
        current = std::move(next);
        drift += deepest;
        if (drift <= project.wear.tableTolerance) {
            followWear();
            return {deepest, false};
        }
        tabled = current;
        drift = 0.0;
        const auto jobs = ownTables();
        const auto source = firstAlike(jobs.size(), [&](std::size_t m, std::size_t n) {
            return sameWheels(tabled, jobs[m].second, jobs[n].second) && contact(jobs[m])->sharesRailsWith(*contact(jobs[n]));
        });
        buildOnce(
            source,
            [&](std::size_t n) {
                const int k = jobs[n].second;
                contact(jobs[n])->setWheelProfiles(tabled[2 * k], tabled[2 * k + 1]);
            },
            [&](std::size_t n, std::size_t from) { contact(jobs[n])->setWheelProfilesFrom(*contact(jobs[from])); });
        return {deepest, true};
    }

    // Wheels that the symmetries made alike have the same parameters: computed once.
    std::vector<WheelControlParameters> parameters() const {
        const auto like = firstAlike(current.size(), [&](std::size_t m, std::size_t n) {
            return sameProfile(current[m], current[n]) && sameProfile(reference[m], reference[n]);
        });
        std::vector<WheelControlParameters> out(current.size());
        buildOnce(
            like, [&](std::size_t w) { out[w] = wheelControlParameters(current[w], &reference[w]); },
            [&](std::size_t w, std::size_t from) { out[w] = out[from]; });
        return out;
    }

    // The saved step: its profiles (atomically), then its rows appended to the CSV, then the log.
    void record(int step, const std::vector<WheelControlParameters>& p) {
        const fs::path out(options.out);
        fs::create_directories(out / "profiles" / stepName(step));
        for (std::size_t w = 0; w < current.size(); ++w)
            writeProfile(profileFile(out, step, static_cast<int>(w / 2 + 1), static_cast<int>(w % 2)).string(), current[w]);
        std::string rows;
        char b[256];
        for (std::size_t w = 0; w < p.size(); ++w) {
            std::snprintf(b, sizeof b, "%d,%.3f,%zu,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", step,
                          step * project.wear.mileage * 1e-3, w / 2 + 1, sideName(w % 2), csvMillimetres(p[w].Sd),
                          csvMillimetres(p[w].Sh), csvMillimetres(p[w].qR), csvMillimetres(p[w].Tw.value_or(0.0)),
                          csvMillimetres(p[w].St), csvMillimetres(p[w].dSd.value_or(0.0)),
                          csvMillimetres(p[w].dSt.value_or(0.0)));
            rows += b;
        }
        files.appendCsv(rows);
        files.appendLog(log);
    }

    // A fresh run: the CSV with its header, an empty log, no state of an earlier run.
    void startFiles() {
        const fs::path out(options.out);
        fs::remove(out / kStateFile);
        files.start(kParametersHeader);
    }

    // The RCF records of the step just run: rcf/step-NNNNNN/<configuration>-<speed>-wsK-side.csv.
    void writeRcf(int step) const {
        if (project.rcf.empty()) return;
        const fs::path dir = fs::path(options.out) / "rcf" / stepName(step);
        fs::create_directories(dir);
        for (std::size_t n = 0; n < tasks.size(); ++n) {
            const auto [i, j] = taskIndex[n];
            char run[160];
            std::snprintf(run, sizeof run, "%s-%.0fkmh", project.configurations[i].name.c_str(),
                          3.6 * project.configurations[i].speeds[j].speed);
            std::string slug(run);
            for (char& ch : slug)
                if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-') ch = '_';
            for (const auto& [k, recorder] : tasks[n]->rcf()) {
                const auto rows = recorder->take();
                for (int m = 0; m < 2; ++m)
                    if (!rows[m].empty())
                        writeFileAtomically((dir / (slug + "-" + wheelName(k + 1, m) + ".csv")).string(),
                                            detail::kWheelRcfHeader + rows[m]);
            }
        }
    }

    void writeDepth(int step, const std::vector<Profile>& before) {
        const fs::path file = depthFile(options.out, step);
        fs::create_directories(file.parent_path());
        std::string text = "wheel,arc_mm,step_depth_mm,total_depth_mm\n";
        for (std::size_t w = 0; w < current.size(); ++w)
            text += detail::depthRows(wheelName(static_cast<int>(w / 2 + 1), static_cast<int>(w % 2)), reference[w], before[w], current[w]);
        writeFileAtomically(file.string(), text);
    }

    std::optional<std::string> finished(const std::vector<WheelControlParameters>& p) const {
        for (const FinishCondition& f : project.finish)
            for (std::size_t w = 0; w < p.size(); ++w) {
                const double v = f.parameter == "Sd" ? p[w].Sd : f.parameter == "Sh" ? p[w].Sh : f.parameter == "qR" ? p[w].qR
                               : f.parameter == "St" ? p[w].St : f.parameter == "Tw" ? p[w].Tw.value_or(0.0)
                               : f.parameter == "dSd" ? p[w].dSd.value_or(0.0) : p[w].dSt.value_or(0.0);
                if (f.below ? v < f.limit : v > f.limit) {
                    char b[160];
                    std::snprintf(b, sizeof b, "%s %s %.3f mm on wheelset %zu %s (%.3f mm)", f.parameter.c_str(),
                                  f.below ? "<" : ">", 1e3 * f.limit, w / 2 + 1, sideName(w % 2), 1e3 * v);
                    return std::string(b);
                }
            }
        return std::nullopt;
    }

    // What a saved state depends on besides the profiles and runs: resuming with other settings
    // (the quick setting's state with --full, say) would mix step lengths and mileages.
    std::string settings() const {
        std::string out;
        char b[96];
        std::snprintf(b, sizeof b, "settings %d %d %a %zu", project.wear.iterations, project.wear.steps,
                      project.wear.mileage, project.configurations.size());
        out += b;
        for (const WearConfiguration& c : project.configurations) {
            std::snprintf(b, sizeof b, " %a %a %zu", c.wearStart, c.length, c.speeds.size());
            out += b;
        }
        return out;
    }

    void saveState(int iteration, int step, int global) const {
        std::ostringstream out;
        out << "railwear-wheel-wear-state 3\n" << settings() << "\n";
        out << iteration << " " << step << " " << global;
        files.writeLengths(out);
        out << detail::exact(drift) << "\n";
        detail::writeProfilesExact(out, current);
        detail::writeProfilesExact(out, tabled);
        out << "tasks " << boundary.size() << "\n";
        for (const std::string& b : boundary) out << b;
        writeFileAtomically((fs::path(options.out) / kStateFile).string(), out.str());
    }

    // Restores the profiles, cuts the CSV and the log back to the saved step and returns
    // (iteration, step, global); the tables are built and the runs restored by the caller.
    std::array<int, 3> loadState() {
        const fs::path out(options.out);
        const std::string path = (out / kStateFile).string();
        std::ifstream f(path);
        if (!f) throw Error("nothing to continue: no " + std::string(kStateFile) + " in the results directory", path);
        std::string magic, saved;
        int version = 0;
        f >> magic >> version;
        if (magic != "railwear-wheel-wear-state" || version != 3) throw Error("not a RailWear state file (version 3)", path);
        f.get();
        std::getline(f, saved);
        if (saved != settings())
            throw Error("the state was saved by a run with other settings (the quick setting and --full differ): "
                        "continue with the settings it was started with", path);
        std::array<int, 3> at{};
        f >> at[0] >> at[1] >> at[2];
        files.readLengths(f);
        drift = detail::readExact(f, "the state's table drift");
        if (!f || at[1] < 0 || at[1] >= project.wear.steps || at[0] < 0 || at[0] > project.wear.iterations)
            throw Error("the state file is damaged (position)", path);
        std::stringstream rest;
        rest << f.rdbuf();
        std::istringstream in(rest.str());
        current = detail::readProfilesExact(in, reference);
        tabled = detail::readProfilesExact(in, reference);
        std::string word, line;
        std::size_t count = 0;
        in >> word >> count;
        if (word != "tasks") throw Error("the state file is damaged (tasks)", path);
        std::getline(in, line);
        boundary.assign(count, {});
        for (std::string& b : boundary)
            for (int row = 0; row < 4 && std::getline(in, line); ++row) b += line + "\n";
        files.cutBack();
        return at;
    }

    // The runs of the iteration a state was saved in, at their saved states.
    void restoreTasks() {
        startIteration();
        if (boundary.size() != tasks.size()) throw Error("the state file does not fit this project (tasks)");
        forEachTask([&](std::size_t n) { tasks[n]->restore(boundary[n]); });
    }

    void progress(int global, int total, int iteration, const WheelControlParameters& p) const {
        if (options.quiet) return;
        std::fprintf(stderr, "\r%s step %d/%d it %d/%d %.0f km Sd %.2f Sh %.2f qR %.2f ",
                     detail::progressBar(global, total, started).c_str(), global, total, iteration + 1,
                     project.wear.iterations, global * project.wear.mileage * 1e-3, 1e3 * p.Sd, 1e3 * p.Sh, 1e3 * p.qR);
        std::fflush(stderr);
    }
};

}  // namespace

EvolutionResult runWheelWear(const WheelWearProject& project, const EvolutionOptions& options) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, detail::threadCount(options, project.threads));
    fs::create_directories(options.out);
    Evolution e(project, options);
    const int total = project.wear.iterations * project.wear.steps;
    int firstIteration = 0, firstStep = 0, global = 0;
    if (options.resume) {
        const auto at = e.loadState();
        firstIteration = at[0], firstStep = at[1], global = at[2];
        e.log += "continued at step " + std::to_string(global) + "\n";
    }
    e.buildContacts();
    // A run continued at the start of an iteration starts it afresh, as an uninterrupted run does.
    const bool midIteration = options.resume && firstStep > 0;
    if (midIteration) e.restoreTasks();
    if (!options.resume) {
        e.startFiles();
        e.record(0, e.parameters());
    }
    EvolutionResult result;
    result.stopReason = "done";
    // A step far deeper than the steps before it goes into the profiles like any other: said.
    detail::BurstReport bursts("step", "steps", options.quiet);
    for (int it = firstIteration; it < project.wear.iterations; ++it) {
        if (!(midIteration && it == firstIteration)) {
            e.startIteration();
            e.forEachTask([&](std::size_t n) {
                e.tasks[n]->advanceTo(e.stepStart(e.taskIndex[n].first, 0));
                e.tasks[n]->clearWear();  // no wear before the whole vehicle is in the section
            });
        }
        for (int k = (midIteration && it == firstIteration) ? firstStep : 0; k < project.wear.steps; ++k) {
            const auto t0 = std::chrono::steady_clock::now();
            const std::string slowest = e.runStep(k);
            e.writeRcf(global + 1);
            const auto t1 = std::chrono::steady_clock::now();
            const std::vector<Profile> before = e.current;
            const auto [depth, rebuilt] = e.update(e.combine(), global + 1);
            ++global;
            bursts.next(global, depth, [&] { return e.heaviestRun(); }, e.log);
            const auto p = e.parameters();
            const bool last = global == total;
            const auto stop = e.finished(p);
            const bool saving = global % project.saveEvery == 0 || last || stop;
            // Where a state is saved the runs go on rebuilt from it, so that a run continued from
            // it takes the very same steps; on new tables elsewhere they go on in their Systems.
            const bool goesOn = k + 1 < project.wear.steps;
            if (goesOn && saving) e.restartTasks();
            else if (goesOn && rebuilt) e.forEachTask([&](std::size_t n) { e.tasks[n]->goOnWithNewTables(); });
            else e.forEachTask([&](std::size_t n) { e.tasks[n]->clearWear(); });  // the next step's wear afresh
            const auto t2 = std::chrono::steady_clock::now();
            char b[320];
            std::snprintf(b, sizeof b,
                          "step %d (iteration %d, wear step %d): largest depth %.4f mm; runs %.3f s (slowest: %s), "
                          "update %.4f s%s\n",
                          global, it + 1, k + 1, 1e3 * depth, seconds(t1 - t0), slowest.c_str(),
                          seconds(t2 - t1), rebuilt ? " (tables)" : "");
            e.log += b;
            if (saving) {
                e.record(global, p);
                if (project.saveWearDepth) e.writeDepth(global, before);
                e.saveState(k + 1 == project.wear.steps ? it + 1 : it, (k + 1) % project.wear.steps, global);
            }
            e.progress(global, total, it, p.front());
            if (stop) {
                result.stopReason = "finish condition: " + *stop;
                e.log += result.stopReason + "\n";
                it = project.wear.iterations;
                break;
            }
        }
    }
    if (!options.quiet) std::fprintf(stderr, "\n");
    result.steps = global;
    result.bursts = bursts.count();
    result.mileage = global * project.wear.mileage;
    result.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - e.started).count();
    e.log += "stopped: " + result.stopReason + "\n";
    e.files.appendLog(e.log);
    return result;
}

}  // namespace railwear
