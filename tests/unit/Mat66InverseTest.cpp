// RailWear's 6 × 6 inverse for Simbody (railwear/plugin/Mat66Inverse.h), reached as Simbody
// reaches it, through the dynamic linker (the test never names it, so that it holds the
// definition only by the plugin's link option): the definition the calls bind to is this
// executable's, it is LAPACK's inverse to rounding and reports a singular matrix as LAPACK's
// does, and a free body's accelerations through it satisfy the Newton–Euler equations.

#include <gtest/gtest.h>

#include <Simbody.h>
#include <dlfcn.h>

namespace {

using Mat66 = SimTK::Mat<6, 6, double, 6, 1>;
const char* const kSymbol = "_ZN5SimTK13lapackInverseILi6EdLi6ELi1EEENS_3MatIXT_EXT_ET0_XT1_EXT2_EE7TInvertERKS3_";

using Inverse = Mat66 (*)(const Mat66&);

// What the process's global scope binds the symbol to, as it does Simbody's PLT calls.
Inverse boundInverse() { return reinterpret_cast<Inverse>(dlsym(RTLD_DEFAULT, kSymbol)); }

// LAPACK's inverse, called directly: the reference.
Mat66 lapackReference(const Mat66& m) {
    Mat66 inverse = m;
    int pivots[6], info = 0;
    double work[6];
    SimTK::Lapack::getrf<double>(6, 6, &inverse(0, 0), 6, pivots, info);
    SimTK::Lapack::getri<double>(6, &inverse(0, 0), 6, pivots, work, 6, info);
    return inverse;
}

// Non-symmetric, zero on the diagonal (so that it needs row interchanges), condition ~1e3.
Mat66 pivotingMatrix() {
    Mat66 m;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) m(i, j) = std::sin(1.0 + 7.0 * i + 3.0 * j) + (i == j ? 0.0 : 0.1 * (i - j));
    m(0, 0) = m(3, 3) = 0.0;
    m(2, 4) = 1e3;
    return m;
}

TEST(Mat66Inverse, IsLapacksInverseToRounding) {
    const Mat66 m = pivotingMatrix();
    const Mat66 ours = boundInverse()(m), reference = lapackReference(m);
    double difference = 0.0, residual = 0.0;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            difference = std::max(difference, std::abs(ours(i, j) - reference(i, j)));
            residual = std::max(residual, std::abs(m.row(i) * ours.col(j) - (i == j ? 1.0 : 0.0)));
        }
    EXPECT_LT(difference, 1e-13 * reference.norm());
    EXPECT_LT(residual, 1e-12);
}

TEST(Mat66Inverse, ReportsASingularMatrixLikeLapackInverse) {
    Mat66 m = pivotingMatrix();
    for (int i = 0; i < 6; ++i) m(i, 1) = 0.0;  // rank 5: elimination meets an exactly zero pivot
    EXPECT_THROW(boundInverse()(m), SimTK::Exception::Base);
}

TEST(Mat66Inverse, IsTheDefinitionSimbodysCallsBindTo) {
    // Simbody's library holds its own (weak) instantiation; the global scope must name the one in
    // this executable, beside this file's own functions.
    void* simbody = dlopen("libSimTKsimbody.so.3.7", RTLD_NOW | RTLD_NOLOAD);
    ASSERT_NE(simbody, nullptr) << "this test expects Debian's libSimTKsimbody 3.7 loaded";
    void* libraryCopy = dlsym(simbody, kSymbol);
    dlclose(simbody);
    ASSERT_NE(libraryCopy, nullptr);
    Dl_info bound{}, library{}, here{};
    ASSERT_NE(dladdr(reinterpret_cast<void*>(boundInverse()), &bound), 0);
    ASSERT_NE(dladdr(libraryCopy, &library), 0);
    ASSERT_NE(dladdr(reinterpret_cast<void*>(&lapackReference), &here), 0);
    EXPECT_EQ(bound.dli_fbase, here.dli_fbase) << "bound in " << bound.dli_fname;
    EXPECT_NE(library.dli_fbase, here.dli_fbase);
}

TEST(Mat66Inverse, AFreeBodysAccelerationsSatisfyNewtonEuler) {
    // At rest (no gyroscopic terms), a force F at station r from the body origin O, with the mass
    // centre at c: m·(a_O + α × c) = F and I_O·α + m·c × a_O = r × F + τ.
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    const double mass = 2300.0;
    const SimTK::Vec3 c(0.3, -0.2, 0.5), r(1.0, 0.4, -0.7), F(1200.0, -300.0, 2500.0), tau(40.0, 700.0, -90.0);
    const SimTK::Inertia centralInertia(900.0, 1400.0, 1100.0, 35.0, -60.0, 20.0);
    SimTK::MobilizedBody::Free body(matter.updGround(),
                                    SimTK::Body::Rigid(SimTK::MassProperties(mass, c, centralInertia.shiftFromMassCenter(c, mass))));
    SimTK::Force::ConstantForce(forces, body, r, F);
    SimTK::Force::ConstantTorque(forces, body, tau);
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    system.realize(s, SimTK::Stage::Acceleration);
    const SimTK::Vec3 alpha = body.getBodyAngularAcceleration(s), a = body.getBodyOriginAcceleration(s);
    const SimTK::Inertia inertiaAtOrigin = centralInertia.shiftFromMassCenter(c, mass);
    EXPECT_LT((mass * (a + SimTK::cross(alpha, c)) - F).norm(), 1e-10 * F.norm());
    EXPECT_LT((inertiaAtOrigin * alpha + mass * SimTK::cross(c, a) - SimTK::cross(r, F) - tau).norm(), 1e-10 * F.norm());
}

}  // namespace
