#pragma once
// Arc length along a polyline: the cumulative lengths of its vertices, and the point at a given
// length. Shared by the fitting, averaging, splicing, joining, gesture and epipolar code.

#include "skein/geometry/bspline.h"

#include <cstddef>
#include <vector>

namespace skein::geometry {

// The arc length at each vertex, from the first (0) to the last (the polyline's length), in the
// input's units. Empty for an empty polyline.
template <int Dim>
std::vector<double> cumulativeArcLength(const PolylineN<Dim>& points);

// The point at arc length s along `points` whose cumulative lengths are `arc` (from
// cumulativeArcLength), linearly interpolated and clamped to the ends; zero-length pieces are
// passed over. Precondition: points is not empty and arc.size() == points.size().
template <int Dim>
VecN<Dim> pointAtArcLength(const PolylineN<Dim>& points, const std::vector<double>& arc, double s);

// `count` points equispaced in arc length from the first point to the last (both included).
// Precondition: points is not empty and count >= 2; a polyline of length 0 gives count copies of
// its first point.
template <int Dim>
PolylineN<Dim> equispacedSamples(const PolylineN<Dim>& points, std::size_t count);

}  // namespace skein::geometry
