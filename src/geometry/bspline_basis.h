#pragma once
// B-spline basis functions and their derivatives (The NURBS Book, A2.1 and A2.3), shared by the
// geometry area's sources. Private to src/geometry.

#include "skein/geometry/bspline.h"

#include <array>
#include <vector>

namespace skein::geometry::detail {

// Rows of basis values: ders[k][j] is the k-th derivative of N_{span - degree + j, degree}.
using BasisRows = std::array<std::array<double, kMaxBSplineDegree + 1>, kMaxBSplineDegree + 1>;

// The span index k (degree <= k < count) with knots[k] <= t < knots[k + 1], t clamped to the
// range; k = count - 1 at the end. count is the number of control points.
int findSpan(int degree, const std::vector<double>& knots, int count, double t);

// The basis functions that are non-zero on `span` and their derivatives up to `order` at t
// (rows above the degree are zero). Precondition: order <= kMaxBSplineDegree.
void basisDerivatives(int span, double t, int degree, const std::vector<double>& knots, int order,
                      BasisRows& ders);

}  // namespace skein::geometry::detail
