#pragma once
/// @file
/// The linearised modes of a multibody system about a state: the eigenvalues of the Jacobian of
/// the state derivative (q̇, u̇, ż) with respect to the free state variables (q, u, z), by central
/// differences, and for each mode the mobilities that carry its velocity.
///
/// In rail vehicle dynamics this shows two things. The least damped modes: hunting, whose damping
/// falls with speed (a critical speed where it crosses zero). And the fast real modes of the
/// wheelsets, where creep forces damp a small inertia (spin against longitudinal creep at
/// λ = −(2·f11/V)·(1/m + r²/I_y), yaw at −2·f11·b²/(I_z·V), lateral against f22): they bound the
/// step of an explicit integrator, in inverse proportion to the speed.
///
/// Variables: a free body's (MobilizedBody::Free with quaternions) orientation as yaw, roll and
/// pitch, R = Rz(ψ)·Rx(φ)·Ry(β), and its position; other mobilizers' own q; every u; every z.
/// Prescribed q and u (Motion::Prescribed or Zero, e.g. a TrackFollower) are not variables. In
/// these angles a wheelset rolling steadily is a fixed point, its spin angle β a cyclic
/// coordinate; a quaternion would rotate at half the spin rate and add modes of ±i·Ω/2 that are
/// none of the vehicle's. Coordinates the forces do not depend on (the station along tangent
/// track, the spin angle) give modes of eigenvalue zero. Eigenvalues in 1/s. The header holds no
/// Simbody header, so that code built without Simbody's flags can take the results.
/// Linearising through contact tables: the central difference is taken over ±1e-7 of each
/// variable, inside one table cell, where the table is linear.

#include <complex>
#include <vector>

namespace SimTK {
class MultibodySystem;
class State;
}  // namespace SimTK

namespace railwear {

/// A mobility's part in a mode: |u_k|² of the eigenvector over Σ|u|² (the mode's velocity).
struct ModeShare {
    int body = 0;      ///< its SimTK::MobilizedBodyIndex
    int mobility = 0;  ///< within the body's mobilizer (Free: ω_x, ω_y, ω_z, v_x, v_y, v_z in Ground)
    double share = 0.0;
};

struct LinearisedMode {
    std::complex<double> eigenvalue;  ///< one of a complex pair (Im ≥ 0) [1/s]
    std::vector<ModeShare> shape;     ///< mobilities with at least 5 % of the mode, largest first
    double frequency() const;         ///< damped frequency Im λ / 2π [Hz]
    double dampingRatio() const;      ///< −Re λ / |λ| (1 for a real decay, < 0 unstable)
};

/// The modes at `state` (realized or not; it is not changed), by decreasing |λ|.
std::vector<LinearisedMode> linearisedModes(const SimTK::MultibodySystem& system, const SimTK::State& state);

/// The largest step for which the classical Runge-Kutta-Merson method (the fourth-order
/// solution, stability polynomial Σ z^k/k! to k = 4 plus z⁵/144) damps a mode of eigenvalue λ:
/// 3.55/|λ| on the negative real axis, 3.46/|λ| on the imaginary one. Infinite for modes with
/// Re λ ≥ 0, which no step size damps [s].
double mersonStableStep(std::complex<double> eigenvalue);

}  // namespace railwear
