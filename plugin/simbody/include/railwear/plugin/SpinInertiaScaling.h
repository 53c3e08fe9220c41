#pragma once
/// @file
/// A wheelset whose spin answers k times more slowly to a torque, and in every other respect
/// moves as before: the explicit integrator's friend.
///
/// Why: longitudinal creep damps the spin of a wheelset within τ = I_y·V/(Σ f11·r²·(1 + I_y/(m·r²)))
/// — 0.13 ms for the 18-100's wheelsets at 40 km/h (LinearisedModes.h) — the fastest motion of
/// a rail vehicle, and an explicit integrator must step within about 3.5·τ. Nothing a track
/// excites is that fast: lateral creep relaxes about 2.4 times more slowly, and irregularities,
/// curving and hunting act over milliseconds to seconds. A spin inertia k·I_y (k ≈ 4) brings
/// the spin to the pace of the lateral creep, which bounds the step next; the wheelset's spin
/// then follows its quasi-static value with a lag of k·τ, still far below the track's time
/// scales.
///
/// How: the wheelset body carries I_y' = k·I_y about its axle, and this element applies the
/// torque ΔI·Ω·(ω × a), ΔI = (k − 1)·I_y, Ω = ω·a the spin, a the axle (the body's y axis),
/// ω the angular velocity: it cancels the gyroscopic and precession moments of the extra
/// inertia, so that roll and yaw see the true I_y·Ω (with I' = I + ΔI·a·aᵀ, Euler's equation
/// I'·ω̇ + ω × I'·ω = τ + ΔI·Ω·ω × a is I·ω̇ + ΔI·a·(a·ω̇) + ω × I·ω = τ). The torque does no
/// work (it is normal to ω); the kinetic energy Simbody reports includes ½·ΔI·Ω².

#include <Simbody.h>

namespace railwear {

class SpinInertiaScaling : public SimTK::Force::Custom {
public:
    /// @param wheelset a body whose y axis is its axle, about which it is axisymmetric (I_x = I_z,
    ///        so that only torques about the axle change its spin), whose mass properties already
    ///        carry the scaled inertia k·I_y about it
    /// @param extraInertia ΔI = (k − 1)·I_y [kg·m²]
    SpinInertiaScaling(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& wheelset, double extraInertia);
    SpinInertiaScaling() = default;

private:
    class Implementation;
};

}  // namespace railwear
