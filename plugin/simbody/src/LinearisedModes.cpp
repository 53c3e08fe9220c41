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

// The variables: indices into the state's Y = (q, u, z), and for each u which body and mobility.
struct Variables {
    std::vector<int> y;
    std::vector<std::pair<int, ModeShare>> u;  // position in y, its mobility
};

Variables freeVariables(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) {
    Variables v;
    const int nq = s.getNQ(), nu = s.getNU();
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& m = matter.getMobilizedBody(b);
        if (m.getQMotionMethod(s) == SimTK::Motion::Free)
            for (int k = 0; k < m.getNumQ(s); ++k) v.y.push_back(m.getFirstQIndex(s) + k);
    }
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& m = matter.getMobilizedBody(b);
        if (m.getUMotionMethod(s) == SimTK::Motion::Free)
            for (int k = 0; k < m.getNumU(s); ++k) {
                v.u.push_back({static_cast<int>(v.y.size()), ModeShare{static_cast<int>(b), k, 0.0}});
                v.y.push_back(nq + m.getFirstUIndex(s) + k);
            }
    }
    for (int k = 0; k < s.getNZ(); ++k) v.y.push_back(nq + nu + k);
    return v;
}

Eigen::VectorXd derivative(const SimTK::MultibodySystem& system, SimTK::State& s, const std::vector<int>& y) {
    system.realize(s, SimTK::Stage::Acceleration);
    Eigen::VectorXd d(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) d[i] = s.getYDot()[y[i]];
    return d;
}

Eigen::MatrixXd jacobian(const SimTK::MultibodySystem& system, const SimTK::State& state, const std::vector<int>& y) {
    SimTK::State s = state;
    Eigen::MatrixXd J(y.size(), y.size());
    for (std::size_t j = 0; j < y.size(); ++j) {
        const double x = state.getY()[y[j]], h = kRelativeStep * std::max(1.0, std::abs(x));
        s.updY()[y[j]] = x + h;
        const Eigen::VectorXd plus = derivative(system, s, y);
        s.updY()[y[j]] = x - h;
        J.col(j) = (plus - derivative(system, s, y)) / (2.0 * h);
        s.updY()[y[j]] = x;
    }
    return J;
}

std::vector<ModeShare> shape(const Eigen::VectorXcd& vector, const Variables& v) {
    double total = 0.0;
    for (const auto& [i, m] : v.u) total += std::norm(vector[i]);
    std::vector<ModeShare> out;
    if (!(total > 0.0)) return out;
    for (const auto& [i, m] : v.u) {
        ModeShare s = m;
        s.share = std::norm(vector[i]) / total;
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
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(jacobian(system, state, v.y));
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
