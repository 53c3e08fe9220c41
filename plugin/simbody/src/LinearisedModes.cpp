#include "railwear/plugin/LinearisedModes.h"

#include <Simbody.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace railwear {
namespace {

constexpr double kRelativeStep = 1e-7;  // central difference of each variable
constexpr double kShownShare = 0.05;

// The variables x. A free body's orientation is R = Rz(ψ)·Rx(φ)·Ry(β) (yaw, roll, then pitch or
// spin about the body's y axis) and its position p: a wheelset rolling steadily is then a fixed
// point with β cyclic. Its quaternion's four q, rotating at half the spin rate, would add modes
// of their own (eigenvalues ±i·Ω/2). Other mobilizers keep their q. Then every free u, then z.
struct Variables {
    std::vector<SimTK::MobilizedBody> rigid;  // x[6i .. 6i+5] = ψ, φ, β, p
    std::vector<int> q, u;                    // state indices
    std::vector<ModeShare> mobility;          // of each u
    int nz = 0;
    int size() const { return static_cast<int>(6 * rigid.size() + q.size() + u.size()) + nz; }
    int firstU() const { return static_cast<int>(6 * rigid.size() + q.size()); }
};

Variables freeVariables(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) {
    Variables v;
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& m = matter.getMobilizedBody(b);
        if (m.getQMotionMethod(s) != SimTK::Motion::Free) continue;
        if (SimTK::MobilizedBody::Free::isInstanceOf(m) && m.getNumQ(s) == 7) v.rigid.push_back(m);
        else
            for (int k = 0; k < m.getNumQ(s); ++k) v.q.push_back(m.getFirstQIndex(s) + k);
    }
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& m = matter.getMobilizedBody(b);
        if (m.getUMotionMethod(s) == SimTK::Motion::Free)
            for (int k = 0; k < m.getNumU(s); ++k) {
                v.u.push_back(m.getFirstUIndex(s) + k);
                v.mobility.push_back({static_cast<int>(b), k, 0.0});
            }
    }
    v.nz = s.getNZ();
    return v;
}

SimTK::Rotation orientation(const double* a) {
    return SimTK::Rotation(SimTK::BodyRotationSequence, a[0], SimTK::ZAxis, a[1], SimTK::XAxis, a[2], SimTK::YAxis);
}

Eigen::VectorXd variablesOf(const Variables& v, SimTK::State& s, const SimTK::MultibodySystem& system) {
    system.realize(s, SimTK::Stage::Position);
    Eigen::VectorXd x(v.size());
    int i = 0;
    for (const SimTK::MobilizedBody& m : v.rigid) {
        const SimTK::Transform& X = m.getBodyTransform(s);
        const SimTK::Vec3 a = X.R().convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis,
                                                                          SimTK::XAxis, SimTK::YAxis);
        for (int k = 0; k < 3; ++k) x[i + k] = a[k], x[i + 3 + k] = X.p()[k];
        i += 6;
    }
    for (int k : v.q) x[i++] = s.getQ()[k];
    for (int k : v.u) x[i++] = s.getU()[k];
    for (int k = 0; k < v.nz; ++k) x[i++] = s.getZ()[k];
    return x;
}

void setVariables(const Variables& v, const Eigen::VectorXd& x, SimTK::State& s) {
    int i = 0;
    for (const SimTK::MobilizedBody& m : v.rigid) {
        m.setQToFitTransform(s, SimTK::Transform(orientation(&x[i]), SimTK::Vec3(x[i + 3], x[i + 4], x[i + 5])));
        i += 6;
    }
    for (int k : v.q) s.updQ()[k] = x[i++];
    for (int k : v.u) s.updU()[k] = x[i++];
    for (int k = 0; k < v.nz; ++k) s.updZ()[k] = x[i++];
}

// ẋ at x: the angles' rates from ω = ψ̇·z + φ̇·Rz(ψ)·x + β̇·Rz(ψ)·Rx(φ)·y.
Eigen::VectorXd rates(const Variables& v, const Eigen::VectorXd& x, SimTK::State& s, const SimTK::MultibodySystem& system) {
    setVariables(v, x, s);
    system.realize(s, SimTK::Stage::Acceleration);
    Eigen::VectorXd d(x.size());
    int i = 0;
    for (const SimTK::MobilizedBody& m : v.rigid) {
        const SimTK::Rotation yaw(x[i], SimTK::ZAxis), roll(x[i + 1], SimTK::XAxis);
        const SimTK::Vec3 axes[3] = {SimTK::Vec3(0, 0, 1), yaw * SimTK::Vec3(1, 0, 0), yaw * (roll * SimTK::Vec3(0, 1, 0))};
        Eigen::Matrix3d W;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) W(r, c) = axes[c][r];
        const SimTK::Vec3& w = m.getBodyAngularVelocity(s);
        d.segment<3>(i) = W.partialPivLu().solve(Eigen::Vector3d(w[0], w[1], w[2]));
        const SimTK::Vec3& p = m.getBodyOriginVelocity(s);
        d.segment<3>(i + 3) = Eigen::Vector3d(p[0], p[1], p[2]);
        i += 6;
    }
    for (int k : v.q) d[i++] = s.getQDot()[k];
    for (int k : v.u) d[i++] = s.getUDot()[k];
    for (int k = 0; k < v.nz; ++k) d[i++] = s.getZDot()[k];
    return d;
}

Eigen::MatrixXd jacobian(const SimTK::MultibodySystem& system, const SimTK::State& state, const Variables& v) {
    SimTK::State s = state;
    const Eigen::VectorXd x0 = variablesOf(v, s, system);
    Eigen::MatrixXd J(x0.size(), x0.size());
    for (int j = 0; j < x0.size(); ++j) {
        const double h = kRelativeStep * std::max(1.0, std::abs(x0[j]));
        Eigen::VectorXd x = x0;
        x[j] = x0[j] + h;
        const Eigen::VectorXd plus = rates(v, x, s, system);
        x[j] = x0[j] - h;
        J.col(j) = (plus - rates(v, x, s, system)) / (2.0 * h);
    }
    return J;
}

std::vector<ModeShare> shape(const Eigen::VectorXcd& vector, const Variables& v) {
    const int first = v.firstU();
    double total = 0.0;
    for (std::size_t k = 0; k < v.u.size(); ++k) total += std::norm(vector[first + k]);
    std::vector<ModeShare> out;
    if (!(total > 0.0)) return out;
    for (std::size_t k = 0; k < v.u.size(); ++k) {
        ModeShare s = v.mobility[k];
        s.share = std::norm(vector[first + k]) / total;
        if (s.share >= kShownShare) out.push_back(s);
    }
    std::sort(out.begin(), out.end(), [](const ModeShare& a, const ModeShare& b) { return a.share > b.share; });
    return out;
}

}  // namespace

double LinearisedMode::frequency() const { return std::abs(eigenvalue.imag()) / (2.0 * SimTK::Pi); }

double LinearisedMode::dampingRatio() const {
    const double m = std::abs(eigenvalue);
    return m > 0.0 ? -eigenvalue.real() / m : 0.0;
}

std::vector<LinearisedMode> linearisedModes(const SimTK::MultibodySystem& system, const SimTK::State& state) {
    const Variables v = freeVariables(system.getMatterSubsystem(), state);
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(jacobian(system, state, v));
    std::vector<LinearisedMode> modes;
    for (int k = 0; k < solver.eigenvalues().size(); ++k) {
        const std::complex<double> lambda = solver.eigenvalues()[k];
        if (lambda.imag() < 0.0) continue;  // the conjugate of another
        modes.push_back({lambda, shape(solver.eigenvectors().col(k), v)});
    }
    std::sort(modes.begin(), modes.end(),
              [](const LinearisedMode& a, const LinearisedMode& b) { return std::abs(a.eigenvalue) > std::abs(b.eigenvalue); });
    return modes;
}

double mersonStableStep(std::complex<double> lambda) {
    const double magnitude = std::abs(lambda);
    if (lambda.real() > 0.0 || magnitude == 0.0) return std::numeric_limits<double>::infinity();
    const auto amplification = [&](double h) {
        const std::complex<double> z = h * lambda;
        return std::abs(1.0 + z * (1.0 + z * (1.0 / 2.0 + z * (1.0 / 6.0 + z * (1.0 / 24.0 + z / 144.0)))));
    };
    // Out along the ray to the first step that amplifies, then bisect: below that, every step damps.
    double stable = 0.0, unstable = 0.0;
    for (double h = 0.01 / magnitude; h < 5.0 / magnitude; h += 0.01 / magnitude) {
        if (amplification(h) > 1.0 + 1e-12) {
            unstable = h;
            break;
        }
        stable = h;
    }
    if (unstable == 0.0) return std::numeric_limits<double>::infinity();
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (stable + unstable);
        (amplification(mid) > 1.0 + 1e-12 ? unstable : stable) = mid;
    }
    return stable;
}

}  // namespace railwear
