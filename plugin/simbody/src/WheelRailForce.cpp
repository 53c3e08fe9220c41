#include "railwear/plugin/WheelRailForce.h"

#include "railwear/plugin/Conversions.h"

namespace railwear {

using SimTK::Stage;
using SimTK::State;

class WheelRailForce::Contact : public SimTK::Force::Custom::Implementation {
public:
    Contact(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& wheelset,
            std::shared_ptr<WheelsetTrackContact> contact, const InertialRailBodies* rails)
        : forces_(forces), wheelset_(wheelset), contact_(std::move(contact)) {
        if (rails) rails_ = *rails;
        patches_.detail = PatchDetail::Forces;  // the dynamics' own; calcPatches solves in full
    }

    WheelsetTrackContact& contact() { return *contact_; }
    const WheelsetTrackContact& contact() const { return *contact_; }
    const SimTK::MobilizedBody& wheelset() const { return wheelset_; }

    void realizeTopology(State& state) const override {
        WheelsetTrackGeometry unplaced;
        unplaced.placement.s = SimTK::NaN;  // the first projection searches the whole track
        geometryIndex_ = forces_.allocateCacheEntry(state, Stage::Position,
                                                    new SimTK::Value<WheelsetTrackGeometry>(unplaced));
        loadsIndex_ = forces_.allocateCacheEntry(state, Stage::Dynamics,
                                                 new SimTK::Value<WheelsetLoads>());
        workIndex_ = forces_.allocateZ(state, SimTK::Vector(1, 0.0));
    }

    void realizePosition(const State& state) const override {
        auto& geometry = SimTK::Value<WheelsetTrackGeometry>::updDowncast(
                             forces_.updCacheEntry(state, geometryIndex_)).upd();
        // The previous result of this state is the best guess for the projection.
        const double guess = geometry.placement.s;
        const SimTK::Transform& X_GB = wheelset_.getBodyTransform(state);
        if (!hasInertialRails()) {
            contact_->locate(toEigen(X_GB.R()), toEigen(X_GB.p()), guess, geometry);
            return;
        }
        // Each rail's displacement from its carrier, the track frame at the carrier's station:
        // the carrier runs at the nominal speed, not exactly with this wheelset, so the frame at
        // the wheelset's own station takes the displacement (locate composes them).
        std::array<Frame, 2> railFrames;
        for (int k = 0; k < 2; ++k) {
            const SimTK::MobilizedBody& rail = rails_.rail[k];
            const SimTK::Transform X_CR = ~rail.getParentMobilizedBody().getBodyTransform(state) * rail.getBodyTransform(state);
            railFrames[k] = {toEigen(X_CR.R()), toEigen(X_CR.p())};
        }
        contact_->locate(toEigen(X_GB.R()), toEigen(X_GB.p()), guess, geometry, &railFrames);
    }

    void calcForce(const State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        auto& loads = SimTK::Value<WheelsetLoads>::updDowncast(
                          forces_.updCacheEntry(state, loadsIndex_)).upd();
        solve(state, patches_, loads);
        const SimTK::Vec3 p = wheelset_.getBodyOriginLocation(state);
        for (int k = 0; k < 2; ++k) {
            const SpatialLoad& w = loads.wheel[k];
            bodyForces[wheelset_.getMobilizedBodyIndex()] +=
                SimTK::SpatialVec(toSimTK(w.moment), toSimTK(w.force));
            if (rails_.rail[k].isEmptyHandle()) continue;
            // The rail gets the opposite load, about the same point (the axle centre).
            const SimTK::MobilizedBody& rail = rails_.rail[k];
            const SimTK::Vec3 arm = p - rail.getBodyOriginLocation(state);
            bodyForces[rail.getMobilizedBodyIndex()] -=
                SimTK::SpatialVec(toSimTK(w.moment) + arm % toSimTK(w.force), toSimTK(w.force));
        }
    }

    SimTK::Real calcPotentialEnergy(const State&) const override { return 0.0; }

    void realizeAcceleration(const State& state) const override {
        const WheelsetLoads& loads = getLoads(state);
        forces_.updZDot(state)[workIndex_] = loads.frictionalPower + loads.dampingPower;
    }

    const WheelsetTrackGeometry& getGeometry(const State& state) const {
        return SimTK::Value<WheelsetTrackGeometry>::downcast(
            forces_.getCacheEntry(state, geometryIndex_)).get();
    }
    const WheelsetLoads& getLoads(const State& state) const {
        return SimTK::Value<WheelsetLoads>::downcast(forces_.getCacheEntry(state, loadsIndex_)).get();
    }
    SimTK::Real getWork(const State& state) const { return forces_.getZ(state)[workIndex_]; }
    void setWork(State& state, SimTK::Real w) const { forces_.updZ(state)[workIndex_] = w; }

    void solve(const State& state, PatchSet& patches, WheelsetLoads& loads) const {
        const SimTK::SpatialVec& V = wheelset_.getBodyVelocity(state);
        if (!hasInertialRails()) {
            contact_->solve(getGeometry(state), toEigen(V[1]), toEigen(V[0]), patches, loads);
            return;
        }
        contact_->solve(getGeometry(state), toEigen(V[1]), toEigen(V[0]), patches, loads,
                        &railMaterialMotion(state));
    }

private:
    bool hasInertialRails() const { return !rails_.rail[0].isEmptyHandle(); }

    // Each rail's material moves with its mobilizer's velocity relative to the carrier that runs
    // along the track (the carrier's own motion is that of a frame, not of rail material). As a
    // rigid motion about the axle centre, Ground axes.
    const std::array<WheelsetMotion, 2>& railMaterialMotion(const State& state) const {
        const SimTK::Vec3 centre = wheelset_.getBodyOriginLocation(state);
        for (int k = 0; k < 2; ++k) {
            const SimTK::MobilizedBody& rail = rails_.rail[k];
            const SimTK::MobilizedBody& carrier = rail.getParentMobilizedBody();
            const SimTK::Vec3 station = rail.findStationAtGroundPoint(state, centre);
            const SimTK::Vec3 v = rail.findStationVelocityInAnotherBody(state, station, carrier);
            const SimTK::Vec3 w = rail.findBodyAngularVelocityInAnotherBody(state, carrier);
            const SimTK::Rotation& R_GC = carrier.getBodyRotation(state);
            railMotion_[k] = {toEigen(R_GC * v), toEigen(R_GC * w)};
        }
        return railMotion_;
    }

    const SimTK::GeneralForceSubsystem& forces_;
    SimTK::MobilizedBody wheelset_;
    std::shared_ptr<WheelsetTrackContact> contact_;
    InertialRailBodies rails_;
    mutable PatchSet patches_;  // scratch of calcForce (one System per thread)
    mutable std::array<WheelsetMotion, 2> railMotion_;
    mutable SimTK::CacheEntryIndex geometryIndex_, loadsIndex_;
    mutable SimTK::ZIndex workIndex_;
};

WheelRailForce::WheelRailForce(SimTK::GeneralForceSubsystem& forces,
                               const SimTK::MobilizedBody& wheelset,
                               std::shared_ptr<WheelsetTrackContact> contact,
                               const InertialRailBodies* rails)
    : SimTK::Force::Custom(forces, new Contact(forces, wheelset, std::move(contact), rails)) {}

const WheelRailForce::Contact& WheelRailForce::rep() const {
    return dynamic_cast<const Contact&>(getImplementation());
}
WheelRailForce::Contact& WheelRailForce::updRep() {
    return dynamic_cast<Contact&>(updImplementation());
}

const WheelsetTrackContact& WheelRailForce::getContact() const { return rep().contact(); }
const SimTK::MobilizedBody& WheelRailForce::getWheelset() const { return rep().wheelset(); }

const WheelsetTrackGeometry& WheelRailForce::getGeometry(const State& state) const {
    return rep().getGeometry(state);
}
const WheelsetLoads& WheelRailForce::getLoads(const State& state) const {
    return rep().getLoads(state);
}
SimTK::Real WheelRailForce::getDissipatedEnergy(const State& state) const {
    return rep().getWork(state);
}
void WheelRailForce::setDissipatedEnergy(State& state, SimTK::Real energy) const {
    rep().setWork(state, energy);
}

void WheelRailForce::calcPatches(const State& state, PatchSet& patches) const {
    WheelsetLoads loads;
    rep().solve(state, patches, loads);
}

void WheelRailForce::setWheelProfile(State& state, Side side, const Profile& profile) {
    updRep().contact().setWheelProfile(side, profile);
    state.invalidateAllCacheAtOrAbove(Stage::Position);
}

void WheelRailForce::setRailProfile(State& state, Side side, const Profile& profile) {
    updRep().contact().setRailProfile(side, profile);
    state.invalidateAllCacheAtOrAbove(Stage::Position);
}

}  // namespace railwear
