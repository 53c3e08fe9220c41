#include "railwear/vehicles/Vehicle.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <filesystem>

#include "railwear/contact/Error.h"
#include "railwear/contact/QuasiStaticContact.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/plugin/Conversions.h"
#include "railwear/plugin/InertialRails.h"
#include "railwear/plugin/SpinInertiaScaling.h"
#include "railwear/vehicles/SpeedControl.h"

namespace railwear {
namespace {

constexpr double kGravity = 9.81;  // as RailSystem's

SimTK::Body::Rigid rigidBody(const RigidBodyData& d) {
    return SimTK::Body::Rigid(SimTK::MassProperties(
        d.mass, SimTK::Vec3(0), SimTK::Inertia(d.inertia[0], d.inertia[1], d.inertia[2])));
}

std::array<AxisCharacteristic, 3> characteristics(const SpringDamperData& d, double verticalPreload) {
    std::array<AxisCharacteristic, 3> a;
    for (int i = 0; i < 3; ++i) {
        a[i].stiffness = d.stiffness[i];
        a[i].damping = d.damping[i];
    }
    a[2].preload = verticalPreload;
    return a;
}

const char* sideName(int k) { return k == 0 ? "left" : "right"; }

}  // namespace

Vehicle::Vehicle(RailSystem& system, const VehicleDescription& d, std::shared_ptr<const Track> track,
                 const ContactModel& contact, double start, double speed,
                 std::vector<std::shared_ptr<WheelsetTrackContact>> contacts)
    : system_(system), description_(d), track_(std::move(track)), contact_(contact), start_(start), speed_(speed),
      given_(std::move(contacts)) {
    if (!(speed > 0.0)) throw Error("the vehicle needs a forward speed", d.file, 0, "speed");
    addBody("car body", d.carBody, {0.0, 0.0, d.carBody.height});
    for (int bogie = 0; bogie < 2; ++bogie) {
        const double x = (bogie == 0 ? 0.5 : -0.5) * d.bogieCentres;
        if (const auto* b = std::get_if<TwoAxleBogieData>(&d.bogie)) buildTwoAxleBogie(bogie, x, *b);
        else buildThreePieceBogie(bogie, x, std::get<ThreePieceBogieData>(d.bogie));
    }
    SpeedControl(system_.forces, carBody(), track_, speed_, mass_);
}

SimTK::MobilizedBody Vehicle::addBody(const std::string& name, const RigidBodyData& data, const SimTK::Vec3& position,
                                      bool wheelset) {
    SimTK::MobilizedBody::Free body(system_.matter.updGround(), rigidBody(data));
    bodies_.push_back({name, body, position, wheelset});
    mass_ += data.mass;
    return body;
}

std::string Vehicle::bodyName(SimTK::MobilizedBodyIndex body) const {
    for (const Body& b : bodies_)
        if (b.body.getMobilizedBodyIndex() == body) return b.name;
    return {};
}

const Vehicle::Body& Vehicle::bodyOf(const SimTK::MobilizedBody& m) const {
    for (const Body& b : bodies_)
        if (b.body.getMobilizedBodyIndex() == m.getMobilizedBodyIndex()) return b;
    throw Error("internal: body not in the vehicle");
}

SuspensionElement Vehicle::addSpring(const std::string& name, const Body& a, const Body& b, const SimTK::Vec3& point,
                                     const SpringDamperData& data, double preload) {
    if (b.wheelset && data.rotationalStiffness != std::array<double, 3>{})
        throw Error("'" + name + "': rotational stiffness on a spinning wheelset", description_.file, 0, "rotational-stiffness");
    SuspensionElement e(system_.forces, a.body, b.body, point - a.position, point - b.position,
                        characteristics(data, preload), data.rotationalStiffness);
    springs_.push_back({name, e, preload, data.stiffness[2] > 0.0 ? preload / data.stiffness[2] : 0.0});
    return e;
}

void Vehicle::addWheelset(const std::string& name, double x, double load) {
    const WheelsetData& w = description_.wheelset;
    const std::size_t index = wheelsets_.size();
    auto contact = index < given_.size() ? given_[index] : ownContact();
    // Sit the wheelset at the static approach of its wheel load.
    QuasiStaticCase c;
    c.verticalForce = load;
    c.motion.velocity = {1.0, 0.0, 0.0};
    c.motion.angularVelocity = {0.0, 1.0 / w.radius, 0.0};
    ContactWorkspace ws;
    WheelsetContact state;
    PatchSet patches;
    const double height = solveQuasiStatic(contact->geometry(), contact->model(), c, ws, state, patches).pose.z;

    RigidBodyData spinning = w.body;
    spinning.inertia[1] *= w.spinInertiaFactor;
    const SimTK::MobilizedBody body = addBody("wheelset " + name, spinning, {x, 0.0, height}, true);
    if (w.spinInertiaFactor > 1.0) SpinInertiaScaling(system_.forces, body, spinning.inertia[1] - w.body.inertia[1]);
    VehicleWheelset out{name, x, height, load, body, contact, {}};
    if (track_->model == TrackModel::InertialRails) {
        followers_.emplace_back(system_.matter, track_, start_ + x, speed_);
        const InertialRailBodies rails = addInertialRails(system_.forces, system_.gravity, followers_.back(), *track_);
        out.force = WheelRailForce(system_.forces, body, contact, &rails);
    } else {
        out.force = WheelRailForce(system_.forces, body, contact);
    }
    wheelsets_.push_back(out);
}

std::optional<std::string> Vehicle::derailment(const SimTK::State& state) const {
    SimTK::State s = state;
    try {
        system_.system.realize(s, SimTK::Stage::Position);
    } catch (const Error& e) {
        return std::string(e.what());  // the contact found the wheelset off its table
    }
    for (std::size_t k = 0; k < wheelsets_.size(); ++k) {
        const WheelRailForce& f = wheelsets_[k].force;
        if (const auto d = f.getContact().climbing(f.getGeometry(s)))
            return "wheelset " + std::to_string(k + 1) + " derails: " + *d;
    }
    return std::nullopt;
}

std::shared_ptr<WheelsetTrackContact> Vehicle::ownContact() const {
    const WheelsetData& w = description_.wheelset;
    const std::string& file = description_.file;
    return std::make_shared<WheelsetTrackContact>(
        track_, loadProfileNamedIn(file, w.profile, ProfileKind::Wheel),
        loadProfileNamedIn(file, w.profileRight.value_or(w.profile), ProfileKind::Wheel),
        w.dimensions(), contact_);
}

void Vehicle::buildTwoAxleBogie(int index, double x, const TwoAxleBogieData& b) {
    const VehicleDescription& d = description_;
    const std::string bogie = "bogie " + std::to_string(index + 1);
    const double carLoad = 0.5 * d.carBody.mass * kGravity;  // on this bogie
    const double frameLoad = carLoad + b.frame.mass * kGravity;
    const SimTK::MobilizedBody frame = addBody(bogie + " frame", b.frame, {x, 0.0, b.frame.height});
    for (int axle = 0; axle < 2; ++axle) {
        const double xw = x + (axle == 0 ? 0.5 : -0.5) * b.wheelbase;
        const double wheelLoad = 0.25 * frameLoad + 0.5 * d.wheelset.body.mass * kGravity;
        addWheelset(std::to_string(wheelsets_.size() + 1), xw, wheelLoad);
        const Body& ws = bodies_.back();
        for (int k = 0; k < 2; ++k) {
            const double y = (k == 0 ? 0.5 : -0.5) * b.primary.lateralSpacing;
            addSpring(bogie + " axle " + std::to_string(axle + 1) + " primary " + sideName(k), bodyOf(frame), ws,
                      {xw, y, ws.position[2]}, b.primary, 0.25 * frameLoad);
        }
    }
    const Body& car = bodies_.front();
    for (int k = 0; k < 2; ++k) {
        const double y = (k == 0 ? 0.5 : -0.5) * b.secondary.lateralSpacing;
        addSpring(bogie + " secondary " + sideName(k), car, bodyOf(frame), {x, y, b.secondary.height}, b.secondary,
                  0.5 * carLoad);
    }
    if (b.antiRollBar > 0.0) AntiRollBar(system_.forces, car.body, frame, b.antiRollBar);
    if (b.lateralStop) {
        SuspensionElement(system_.forces, car.body, frame, SimTK::Vec3(x, 0.0, b.secondary.height) - car.position,
                          SimTK::Vec3(x, 0.0, b.secondary.height) - bodyOf(frame).position,
                          {AxisCharacteristic{}, AxisCharacteristic{0.0, b.lateralStop->stiffness, 0.0, b.lateralStop->clearance},
                           AxisCharacteristic{}});
    }
}

void Vehicle::buildThreePieceBogie(int index, double x, const ThreePieceBogieData& b) {
    const VehicleDescription& d = description_;
    const std::string bogie = "bogie " + std::to_string(index + 1);
    const double carLoad = 0.5 * d.carBody.mass * kGravity;
    const double setLoad = 0.5 * (carLoad + b.bolster.mass * kGravity);  // per spring set
    const double adapterLoad = 0.5 * (setLoad + b.sideFrame.mass * kGravity);
    const SimTK::MobilizedBody bolster = addBody(bogie + " bolster", b.bolster, {x, 0.0, b.bolster.height});
    std::array<SimTK::MobilizedBody, 2> sideFrames;
    for (int k = 0; k < 2; ++k)
        sideFrames[k] = addBody(bogie + " side frame " + sideName(k), b.sideFrame,
                                {x, (k == 0 ? 0.5 : -0.5) * b.bearingAdapter.lateralSpacing, b.sideFrame.height});
    for (int axle = 0; axle < 2; ++axle) {
        const double xw = x + (axle == 0 ? 0.5 : -0.5) * b.wheelbase;
        addWheelset(std::to_string(wheelsets_.size() + 1), xw, adapterLoad + 0.5 * d.wheelset.body.mass * kGravity);
        const Body& ws = bodies_.back();
        for (int k = 0; k < 2; ++k)
            addSpring(bogie + " axle " + std::to_string(axle + 1) + " bearing adapter " + sideName(k), bodyOf(sideFrames[k]),
                      ws, {xw, bodyOf(sideFrames[k]).position[1], ws.position[2]}, b.bearingAdapter, adapterLoad);
    }
    for (int k = 0; k < 2; ++k) {
        const double y = (k == 0 ? 0.5 : -0.5) * b.springSet.lateralSpacing;
        const SimTK::Vec3 point(x, y, b.springSet.height);
        const SuspensionElement set = addSpring(bogie + " spring set " + sideName(k), bodyOf(bolster),
                                                bodyOf(sideFrames[k]), point, b.springSet, setLoad);
        FrictionParameters wedge;
        wedge.coefficient = b.wedgeFriction;
        wedge.stickStiffness = b.wedgeStickStiffness;
        wedge.axes = {false, true, true};
        FrictionDamper(system_.forces, bolster, sideFrames[k], point - bodyOf(bolster).position,
                       point - bodyOf(sideFrames[k]).position, set, 2, wedge);
    }
    const Body& car = bodies_.front();
    const SimTK::Vec3 bowl(x, 0.0, b.centreBowl.height);
    const SuspensionElement centre = addSpring(bogie + " centre bowl", car, bodyOf(bolster), bowl, b.centreBowl, carLoad);
    FrictionParameters yaw;
    yaw.coefficient = b.centreBowlFriction;
    yaw.stickStiffness = b.centreBowlStickStiffness;
    yaw.yaw = true;
    yaw.radius = b.centreBowlRadius;
    FrictionDamper(system_.forces, car.body, bolster, bowl - car.position, bowl - bodyOf(bolster).position, centre, 2, yaw);
    for (int k = 0; k < 2; ++k) {
        const SimTK::Vec3 point(x, (k == 0 ? 0.5 : -0.5) * b.sideBearer.lateralSpacing, b.sideBearer.height);
        std::array<AxisCharacteristic, 3> axes{};
        axes[2].stiffness = b.sideBearer.stiffness[2];
        axes[2].clearance = b.sideBearerClearance;
        axes[2].oneSided = 1;  // closes as the bolster rises towards the body
        const SuspensionElement bearer(system_.forces, car.body, bolster, point - car.position,
                                       point - bodyOf(bolster).position, axes);
        springs_.push_back({bogie + " side bearer " + sideName(k), bearer, 0.0, 0.0});
        FrictionParameters slide;
        slide.coefficient = b.sideBearerFriction;
        slide.stickStiffness = b.sideBearerStickStiffness;
        slide.axes = {true, true, false};
        FrictionDamper(system_.forces, car.body, bolster, point - car.position, point - bodyOf(bolster).position, bearer, 2,
                       slide);
    }
}

std::vector<std::shared_ptr<WheelsetTrackContact>> Vehicle::contacts() const {
    std::vector<std::shared_ptr<WheelsetTrackContact>> out;
    for (const VehicleWheelset& w : wheelsets_) out.push_back(w.contact);
    return out;
}

double Vehicle::halfLength() const {
    double half = 0.0;
    for (const VehicleWheelset& w : wheelsets_) half = std::max(half, std::abs(w.offset));
    return half;
}

SimTK::State Vehicle::initialState() const {
    SimTK::State state = system_.system.getDefaultState();
    for (const Body& b : bodies_) {
        const TrackPoint p = track_->layout.at(start_ + b.position[0]);
        Eigen::Matrix3d R = p.rotation();
        Eigen::Vector3d x = p.origin() + R * Eigen::Vector3d(0.0, b.position[1], b.position[2]);
        if (b.wheelset) {
            // Onto its rails as the irregularities displace them (shifted, and rolled about the
            // track centre as WheelsetTrackContact rolls them): set on the design track, a wheel
            // over a raised rail would start deep in it (MN, not kN).
            const double s = start_ + b.position[0];
            const RailDeviation l = track_->railDeviation(Side::Left, s), r = track_->railDeviation(Side::Right, s);
            const Eigen::Matrix3d roll = Eigen::AngleAxisd(track_->railRoll(s), Eigen::Vector3d::UnitX()).toRotationMatrix();
            const Eigen::Vector3d shift(0.0, 0.5 * (l.lateral + r.lateral), 0.5 * (l.vertical + r.vertical));
            x = p.origin() + R * (shift + roll * Eigen::Vector3d(0.0, b.position[1], b.position[2]));
            R = R * roll;
        }
        b.body.setQToFitTransform(state, SimTK::Transform(toSimTK(R), toSimTK(x)));
        Eigen::Vector3d w(0.0, 0.0, speed_ * p.curvature);
        if (b.wheelset) w += R * Eigen::Vector3d(0.0, speed_ / description_.wheelset.radius, 0.0);
        b.body.setUToFitVelocity(state, SimTK::SpatialVec(toSimTK(w), toSimTK(Eigen::Vector3d(R * Eigen::Vector3d(speed_, 0, 0)))));
    }
    system_.system.prescribe(state);
    return state;
}

}  // namespace railwear
