#pragma once

#include "skein/geometry/plane.h"
#include "skein/types.h"

#include <array>
#include <vector>

namespace skein::geometry {

// The lines of a square grid on a plane, centred on the projection of `centre` onto it, with
// side 2 * halfSize and `cells` cells a side (cells + 1 lines each way). Precondition: cells >= 1.
std::vector<Polyline3> gridOnPlane(const Plane& plane, const Vec3& centre, double halfSize,
                                   int cells);

// The corners of that grid's square, counter-clockwise about the plane normal (for a fill).
std::array<Vec3, 4> squareOnPlane(const Plane& plane, const Vec3& centre, double halfSize);

}  // namespace skein::geometry
