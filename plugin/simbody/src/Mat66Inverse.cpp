#include "railwear/plugin/Mat66Inverse.h"

#include <cmath>
#include <utility>

namespace SimTK {

template <>
Mat<6, 6, double, 6, 1>::TInvert lapackInverse<6, double, 6, 1>(const Mat<6, 6, double, 6, 1>& m) {
    constexpr int n = 6;
    double a[n][n];
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) a[i][j] = m(i, j);
    int pivotRow[n];
    for (int c = 0; c < n; ++c) {
        int p = c;
        for (int r = c + 1; r < n; ++r)
            if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
        SimTK_ERRCHK1_ALWAYS(a[p][c] != 0.0, "lapackInverse(Mat<6,6>)",
                             "Matrix is singular so can't be inverted (zero pivot in column %d).", c + 1);
        pivotRow[c] = p;
        if (p != c) std::swap(a[p], a[c]);
        // In place: column c of the unit matrix takes the place of column c of a.
        const double inversePivot = 1.0 / a[c][c];
        a[c][c] = 1.0;
        for (int j = 0; j < n; ++j) a[c][j] *= inversePivot;
        for (int r = 0; r < n; ++r) {
            if (r == c) continue;
            const double f = a[r][c];
            a[r][c] = 0.0;
            for (int j = 0; j < n; ++j) a[r][j] -= f * a[c][j];
        }
    }
    // a now holds (P·m)⁻¹ = m⁻¹·Pᵀ: undo the row interchanges on the columns, last first.
    for (int c = n - 1; c >= 0; --c)
        if (pivotRow[c] != c)
            for (int i = 0; i < n; ++i) std::swap(a[i][c], a[i][pivotRow[c]]);
    Mat<6, 6, double, 6, 1>::TInvert inverse;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) inverse(i, j) = a[i][j];
    return inverse;
}

}  // namespace SimTK
