#pragma once
// A smooth local displacement of a polyline: one point moved exactly by an offset, its
// neighbours within a radius of arc length moved less and less, the rest untouched. Curve
// tightening moves curves to a common point with it.

#include "skein/geometry/polyline_closest_points.h"
#include "skein/types.h"

#include <cstddef>

namespace skein::geometry {

// The falloff of the displacement at arc-length distance d from the anchor, x = d / radius:
// w(x) = (1 - x^2)^2 for x < 1, else 0. w(0) = 1 and w'(0) = 0 (the curve's tangent at the
// anchor keeps its direction), w(1) = w'(1) = 0 (the moved stretch joins the untouched rest
// with a continuous tangent), so a smooth curve stays C1-looking.
double displacementFalloff(double x);

// `line` with a vertex at `at` (on segment at.segment at parameter at.t), unless at is within
// 1e-12 of the parameter range's ends of that segment (then that vertex is it). Returns the
// polyline and the index of the vertex at `at`. Precondition: at.segment is a segment of line
// (or 0 for a one-point polyline).
std::pair<Polyline3, std::size_t> withVertexAt(const Polyline3& line, const PolylinePoint& at);

// `line` with every segment that starts or ends within arc-length distance `radius` of vertex
// `anchor` cut into equal pieces no longer than maxSegment (so that a displacement of that
// stretch is drawn smoothly); the other vertices are kept bit for bit. Returns the polyline and
// the anchor's new index. Throws InputError for an anchor out of range or a non-positive
// maxSegment.
std::pair<Polyline3, std::size_t> subdividedNear(const Polyline3& line, std::size_t anchor,
                                                 double radius, double maxSegment);

// `line` with vertex `anchor` moved by exactly `offset` and every vertex at arc-length distance
// d < radius from it (along the polyline) by displacementFalloff(d / radius) * offset; vertices
// farther away are returned bit for bit. A closed curve is treated as open (distances do not wrap
// around). Throws InputError for an anchor out of range, a non-positive or non-finite radius, or
// a non-finite offset.
Polyline3 displaceLocally(const Polyline3& line, std::size_t anchor, const Vec3& offset,
                          double radius);

}  // namespace skein::geometry
