#pragma once
// The closest points of two rays' lines: the least-squares meeting point of two viewing rays.

#include "skein/geometry/ray.h"
#include "skein/types.h"

#include <optional>

namespace skein::geometry {

// The closest points of the lines carrying rays a and b (parameters may be negative: check them
// against 0 to know whether the point is in front of each origin).
struct RayPairClosest {
  double ta = 0;                 // parameter on a, world units
  double tb = 0;                 // parameter on b, world units
  Vec3 midpoint = Vec3::Zero();  // halfway between a.at(ta) and b.at(tb): the least-squares point
  double gap = 0;                // |a.at(ta) - b.at(tb)|, world units
  double sinAngle = 0;           // |sin| of the angle between the directions, in [0, 1]
};

// nullopt when the directions are parallel (sinAngle below 1e-9). Precondition: unit directions.
std::optional<RayPairClosest> closestPoints(const Ray& a, const Ray& b);

}  // namespace skein::geometry
