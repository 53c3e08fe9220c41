#include "WearTask.h"

#include <cstdio>
#include <sstream>

#include "ExactNumbers.h"
#include "railwear/contact/Error.h"

namespace railwear::detail {
namespace {

constexpr double kAccuracy = 1e-4;  // as railwear simulate

void write(std::ostringstream& out, const SimTK::Vector& v) {
    out << v.size();
    for (int i = 0; i < v.size(); ++i) out << exact(v[i]);
    out << "\n";
}

void read(std::istringstream& in, SimTK::Vector& v) {
    int n = 0;
    in >> n;
    if (!in || n != v.size()) throw Error("the saved state does not fit this project (different model)");
    for (int i = 0; i < n; ++i) v[i] = readExact(in, "a run's state");
}

}  // namespace

WearTask::WearTask(std::string name, const VehicleDescription& vehicle, std::shared_ptr<const Track> track,
                   const ContactModel& contact, std::vector<std::shared_ptr<WheelsetTrackContact>> contacts,
                   const WearModel* wheelModel, const WearModel* railModel, double speed, double start,
                   double width, WearSection section, const Records& records)
    : name_(std::move(name)), speed_(speed), start_(start) {
    vehicle_ = std::make_unique<Vehicle>(system_, vehicle, std::move(track), contact, start, speed, std::move(contacts));
    for (const VehicleWheelset& w : vehicle_->wheelsets())
        recorders_.push_back(std::make_unique<WearRecorder>(w.force, wheelModel, railModel, width, section));
    for (const auto& [k, sides] : records.wheels) {
        rcf_.emplace_back(k, RcfRecorder::wheels(sides, section));
        system_.system.addEventReporter(
            new ContactReporter(vehicle_->wheelsets()[k].force, *rcf_.back().second, records.wheelInterval));
    }
    if (records.rails[0] || records.rails[1])
        for (std::size_t k = 0; k < vehicle_->wheelsets().size(); ++k) {
            rcf_.emplace_back(k, RcfRecorder::rails(records.rails, section, records.railSections, static_cast<int>(k)));
            system_.system.addEventReporter(new ContactReporter(vehicle_->wheelsets()[k].force, *rcf_.back().second, records.railInterval));
        }
    if (records.historyInterval > 0.0) {
        history_ = std::make_unique<TimeHistory>(*vehicle_);
        system_.system.addEventReporter(new TimeHistoryReporter(system_.system, *history_, records.historyInterval));
    }
    system_.system.realizeTopology();
    integrator_ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system_.system);
    integrator_->setAccuracy(kAccuracy);
    // Wear is booked after every integrator step (bookWear): each step returns, and none ends
    // beyond the time asked for, so the booked steps tile the run.
    integrator_->setReturnEveryInternalStep(true);
    integrator_->setAllowInterpolation(false);
    stepper_ = std::make_unique<SimTK::TimeStepper>(system_.system, *integrator_);
    stepper_->setReportAllSignificantStates(true);
    stepper_->initialize(vehicle_->initialState());
}

void WearTask::advanceTo(double station) {
    const double t = (station - start_) / speed_;
    effort_ = {};
    if (t <= integrator_->getTime()) return;
    const Effort before{integrator_->getNumStepsTaken(), integrator_->getNumRealizations()};
    try {
        while (integrator_->getTime() < t) {
            const double t0 = integrator_->getTime();
            stepper_->stepTo(t);
            bookWear(integrator_->getTime() - t0);
        }
        effort_ = {integrator_->getNumStepsTaken() - before.steps, integrator_->getNumRealizations() - before.evaluations};
    } catch (const std::exception& e) {
        const double at = integrator_->getTime();
        char where[96];
        std::snprintf(where, sizeof where, " stopped at t = %.4f s (car body at %.2f m): ", at, start_ + speed_ * at);
        // Where a wheel climbs its rail the step size shrinks to nothing: say so plainly.
        const auto derailed = vehicle_->derailment(integrator_->getState());
        throw Error(name_ + where + (derailed ? *derailed : e.what()));
    }
}

// The wear rate at the end of a step stands for the whole step: a Riemann sum over the
// integrator's own steps (about 1 ms). Sampling at fixed times instead had Simbody interpolate,
// copy and realize a state for every sample: a quarter of a run.
void WearTask::bookWear(double step) {
    if (!(step > 0.0)) return;
    const SimTK::State& s = integrator_->getState();
    for (std::size_t k = 0; k < recorders_.size(); ++k) {
        const WheelRailForce& force = vehicle_->wheelsets()[k].force;
        if (!recorders_[k]->books(s, force)) continue;  // before the wear section: no patches to solve
        force.calcPatches(s, patches_);
        recorders_[k]->observe(s, force, patches_, step);
    }
}

void WearTask::clearWear() {
    for (std::size_t k = 0; k < recorders_.size(); ++k) recorders_[k]->reset(vehicle_->wheelsets()[k].force);
    for (auto& r : rcf_) r.second->take();
    if (history_) history_->take();
}

std::string WearTask::state() const {
    const SimTK::State& s = integrator_->getState();
    std::ostringstream out;
    out << exact(s.getTime()) << "\n";
    write(out, s.getQ());
    write(out, s.getU());
    write(out, s.getZ());
    return out.str();
}

void WearTask::restore(const std::string& text) {
    SimTK::State s = integrator_->getState();
    std::istringstream in(text);
    s.setTime(readExact(in, "a run's state"));
    read(in, s.updQ());
    read(in, s.updU());
    read(in, s.updZ());
    restartFrom(s);
}

void WearTask::goOnWithNewTables() {
    SimTK::State s = integrator_->getState();
    s.invalidateAll(SimTK::Stage::Position);  // its contact results came from the old tables
    restartFrom(s);
}

void WearTask::restartFrom(const SimTK::State& s) {
    clearWear();
    try {
        stepper_->initialize(s);
    } catch (const std::exception& e) {
        // On new contact tables a state may no longer fit them (a wheel beyond a table's end).
        throw Error(name_ + " cannot go on from its state at t = " + std::to_string(s.getTime()) + " s on the new profiles: " +
                    e.what());
    }
}

}  // namespace railwear::detail
