#pragma once
// Planes for reading a stroke drawn in one view (SecondSkin, Sec. 3.2; ILoveSketch's planes):
// the minimum-skew view plane, the plane containing a point and a direction that is best aligned
// with the view plane there (least skewed from the viewer), and the least-foreshortened of the
// three axis planes through a point.

#include "skein/geometry/plane.h"
#include "skein/types.h"

#include <array>

namespace skein::geometry {

// The minimum-skew view plane through `point` containing `direction`: its normal is
// D x (R x D) (normalised), the part of the view ray R orthogonal to D, where R is
// `viewDirection`, the direction from the eye to the point (forward for an orthographic camera).
// When D is parallel to R (within 1e-9 rad) every such plane contains the ray; the view plane
// through the point (normal R) is returned instead. Throws InputError when R is zero or anything
// is not finite. A zero D gives the view plane too.
Plane minimumSkewPlane(const Vec3& point, const Vec3& direction, const Vec3& viewDirection);

// The minimum-skew view plane through two points a and b (P = a, D = b - a); the view plane
// through a when they coincide.
Plane minimumSkewPlaneThrough(const Vec3& a, const Vec3& b, const Vec3& viewDirection);

// The least foreshortened of the planes x = p.x, y = p.y, z = p.z: the one whose normal is most
// aligned with `viewDirection` (ties: x before y before z). Throws InputError when the direction
// is zero or anything is not finite.
Plane leastForeshortenedAxisPlane(const Vec3& point, const Vec3& viewDirection);

// The three axis planes through a point, x first.
std::array<Plane, 3> axisPlanes(const Vec3& point);

}  // namespace skein::geometry
