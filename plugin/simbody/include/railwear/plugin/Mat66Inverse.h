#pragma once
/// @file
/// A fixed-size inverse of SimTK::Mat66, in place of the LAPACK one Simbody calls for every
/// six-degree-of-freedom mobilizer at every evaluation.
///
/// Why: Simbody's articulated-body pass inverts each Free mobilizer's 6 × 6 articulated inertia
/// D = Hᵀ·P·H through SimTK::lapackInverse<6> (SimTKcommon/internal/SmallMatrixMixed.h:
/// SimTK::inverse() has closed forms up to 3 × 3 only), that is, LAPACK's dgetrf and dgetri with
/// their workspace queries and BLAS calls. A rail vehicle is all Free bodies (car body, bolsters,
/// side frames, wheelsets): on the loaded 18-100 wagon at 80 km/h perf counts a tenth of the
/// run's samples in LAPACK and BLAS, and the run is a sixth faster with the elimination below.
///
/// How: the specialisation below is the same inverse by Gauss–Jordan elimination with partial
/// pivoting (row interchanges, undone as column interchanges), unrolled by the compiler for
/// the fixed size, with no calls. Debian's libSimTKsimbody calls its lapackInverse<6>
/// instantiation through its procedure linkage table, so the dynamic linker binds those calls
/// to this definition once an executable holds it; linking RailWear::plugin makes sure it does
/// (the target's interface passes `--undefined` for the symbol, which pulls this object in).
/// Were Simbody ever built to inline the call, nothing breaks: it keeps its own inverse.
///
/// Like LAPACK's getrf, it reports an exactly zero pivot as a singular matrix, by the
/// SimTK::Exception that lapackInverse throws; NaN entries give NaN entries.

#include <SimTKcommon.h>

namespace SimTK {

/// The inverse of a general (not necessarily symmetric) 6 × 6 matrix; see the file comment.
template <>
Mat<6, 6, double, 6, 1>::TInvert lapackInverse<6, double, 6, 1>(const Mat<6, 6, double, 6, 1>& m);

}  // namespace SimTK
