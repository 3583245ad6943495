#pragma once
// Turning a closed loop of curves into the 3 or 4 sides of a Coons patch (SecondSkin section 4.2):
// loops of 1 or 2 curves are split at equal arc length until there are 4 curves; loops of 5 or
// more are combined: of every choice of 4 of the curve junctions as corners, the one with the
// largest footprint quadrilateral wins.

#include "skein/types.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace skein::geometry {

// The footprint area of the quadrilateral a-b-c-d (in this order) projected onto the plane with
// unit normal `normal`: the larger of its two triangulations' areas (abc + acd, abd + bcd), so
// that a fold-over quadrilateral does not score above a convex one by accident. World units^2.
double footprintArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                     const Vec3& normal);

// The unit normal of the least-squares plane through `points` (the eigenvector of their
// covariance with the smallest eigenvalue; sign: +z, else +y, else +x side). Precondition: at
// least one point; a degenerate set gives some unit vector.
Vec3 bestFitNormal(const std::vector<Vec3>& points);

// The indices i < j < k < l of the 4 corners, among `junctions` (a closed polygon's vertices, in
// loop order), whose quadrilateral has the largest footprintArea about `normal`; ties keep the
// first in lexicographic order. Precondition: at least 4 junctions.
std::array<std::size_t, 4> largestFootprintCorners(const std::vector<Vec3>& junctions,
                                                   const Vec3& normal);

// The sides of a Coons patch for a closed loop of curves given head to tail (curve k ends where
// curve k + 1 starts; a single curve ends where it starts), each a world polyline of >= 2
// points: 1 curve is cut at equal arc length into 4, 2 curves each into 2 halves, 3 and 4 stay,
// 5 or more are joined between the 4 junctions of largestFootprintCorners (about `normal`, or
// the best-fit plane of all the loop's points when absent). The sides start at: curve 0's start
// (1, 2, 3, 4 curves) or the first chosen corner. Throws InputError for no curves, a curve with
// fewer than 2 points or of zero length.
std::vector<Polyline3> loopSides(const std::vector<Polyline3>& curves,
                                 const std::optional<Vec3>& normal = std::nullopt);

}  // namespace skein::geometry
