#pragma once
// The closest points of two 3D polylines (or of stretches of them): where two curves come nearest
// to each other, as curve tightening needs it.

#include "skein/types.h"

#include <cstddef>

namespace skein::geometry {

// A point on a polyline: on segment `segment` (from vertex segment to segment + 1) at parameter
// t in [0, 1]; a one-point polyline has segment 0 and t 0.
struct PolylinePoint {
  std::size_t segment = 0;
  double t = 0;
  Vec3 point = Vec3::Zero();  // world position, the polyline's units
};

// The closest pair of points of two polylines, and their distance.
struct PolylineClosest {
  PolylinePoint a;
  PolylinePoint b;
  double distance = 0;  // |a.point - b.point|
};

// A half-open range of segment indices [first, last) of a polyline.
struct SegmentRange {
  std::size_t first = 0;
  std::size_t last = 0;
};

// The closest points of segments [p0, p1] and [q0, q1] as parameters s, t in [0, 1] (a degenerate
// segment is a point). Ties (parallel segments) take the smallest s.
std::pair<double, double> closestSegmentParameters(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                                   const Vec3& q1);

// The closest points of the segments `ra` of a and `rb` of b (every pair compared, O(|ra| |rb|)).
// A one-point polyline counts as one degenerate segment (range {0, 1}). Throws InputError for an
// empty or non-finite polyline or an empty or out-of-range range.
PolylineClosest closestPointsBetween(const Polyline3& a, SegmentRange ra, const Polyline3& b,
                                     SegmentRange rb);

// The same over every segment of both polylines.
PolylineClosest closestPointsBetween(const Polyline3& a, const Polyline3& b);

// The point of the segments `range` of `line` nearest p. Throws as closestPointsBetween.
PolylinePoint closestPointOn(const Polyline3& line, SegmentRange range, const Vec3& p);

}  // namespace skein::geometry
