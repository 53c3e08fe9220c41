#pragma once
// One (configuration, speed) run of a wheel-wear evolution: its own Simbody system with the
// vehicle on the configuration's track, a WearRecorder per wheelset fed by ContactReporters,
// what else it records, and its integrator, advanced stretch by stretch (internal header).

#include <memory>
#include <string>
#include <vector>

#include "RcfRecorder.h"
#include "railwear/plugin/ContactReporter.h"
#include "railwear/plugin/WearRecorder.h"
#include "railwear/vehicles/TimeHistory.h"
#include "railwear/vehicles/Vehicle.h"

namespace railwear::detail {

class WearTask {
public:
    /// What the run records besides wear (RcfRecorder.h, TimeHistory.h).
    struct Records {
        /// Wheel RCF data sets: which wheels of which wheelset (0-based), how often [s].
        std::vector<std::pair<int, std::array<bool, 2>>> wheels;
        double wheelInterval = 0.0;
        /// Rail RCF data sets: which rails (none: no data sets) under every wheelset, at how many
        /// sections of the wear section.
        std::array<bool, 2> rails{};
        int railSections = 0;
        double railInterval = 0.0;  ///< how often the rail data sets sample [s]
        /// Time histories (the list of variables) every `historyInterval` [s]; 0: none.
        double historyInterval = 0.0;
    };

    /// The vehicle starts at station `start` (car body) on `track` with the shared `contacts`;
    /// wear is booked after every integrator step into histograms of bins `width` [m] wide, of the
    /// wheels with `wheelModel`, of the rails with `railModel` (null: not booked).
    /// `name` (configuration and speed) names the run in errors.
    WearTask(std::string name, const VehicleDescription& vehicle, std::shared_ptr<const Track> track,
             const ContactModel& contact, std::vector<std::shared_ptr<WheelsetTrackContact>> contacts,
             const WearModel* wheelModel, const WearModel* railModel, double speed, double start,
             double width, WearSection section, const Records& records);

    /// Integrates until the car body reaches station s (at the constant speed).
    void advanceTo(double station);
    /// What the last advanceTo() cost the integrator: its steps and its evaluations of the system.
    struct Effort {
        int steps = 0, evaluations = 0;
    };
    Effort lastEffort() const { return effort_; }
    /// Starts the histograms afresh (same profiles).
    void clearWear();

    const Vehicle& vehicle() const { return *vehicle_; }
    const WearRecorder& recorder(std::size_t wheelset) const { return *recorders_[wheelset]; }
    /// The RCF recorders, with their wheelsets (0-based): the wheels' in the order asked, then
    /// the rails' from the front wheelset.
    const std::vector<std::pair<int, std::unique_ptr<RcfRecorder>>>& rcf() const { return rcf_; }
    /// The time histories (null when not asked for).
    TimeHistory* history() const { return history_.get(); }
    double speed() const { return speed_; }
    const std::string& name() const { return name_; }
    double start() const { return start_; }

    /// The integration state (time, q, u, z) as text, exactly (hexadecimal floating point).
    std::string state() const;
    /// Goes on from a state() of a task built the same way, with fresh histograms (a fresh task
    /// restored takes the same steps as the task the state came from would, were it rebuilt).
    /// @throws Error if it does not fit
    void restore(const std::string& text);
    /// Goes on from where it stands after the shared contact tables changed, with fresh
    /// histograms: the state's contact results are computed afresh and the integrator restarts
    /// from it. Cheaper than a task rebuilt and restored, but not the same bits (the System keeps
    /// its guesses), so where a continued run would start, restore instead.
    /// @throws Error if the state does not fit the new tables
    void goOnWithNewTables();

private:
    void restartFrom(const SimTK::State& s);
    void bookWear(double step);

    RailSystem system_;
    std::unique_ptr<Vehicle> vehicle_;
    std::vector<std::unique_ptr<WearRecorder>> recorders_;
    std::vector<std::pair<int, std::unique_ptr<RcfRecorder>>> rcf_;
    std::unique_ptr<TimeHistory> history_;
    std::unique_ptr<SimTK::RungeKuttaMersonIntegrator> integrator_;
    std::unique_ptr<SimTK::TimeStepper> stepper_;
    PatchSet patches_;  // bookWear's scratch
    std::string name_;
    double speed_, start_;
    Effort effort_;
};

}  // namespace railwear::detail
