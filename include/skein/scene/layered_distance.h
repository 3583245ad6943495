#pragma once
// The distance to the nearest of several objects from their distance fields' two levels (the fine
// narrow band, then the coarse far level), falling back to the exact closest point only beyond
// both. Skippy's distance (tools/skip) queries it millions of times a stroke, mostly beyond the
// fine band, where an exact Embree query costs about a hundred trilinear lookups.

#include "skein/scene/distance_field.h"
#include "skein/scene/ray_scene.h"
#include "skein/types.h"

#include <limits>
#include <optional>
#include <vector>

namespace skein::scene {

// The distance from p to the nearest object (world units). Each field gives its fine value within
// its band, else its coarse value (at least its band) within its far band, else its far band as a
// lower bound. The smallest value is the answer when no lower bound is below it; otherwise the
// exact closest point of `exact` (or, when `exact` is null, the smallest lower bound). Accurate to
// about a voxel near the surface and to about farVoxel^2 / distance farther out; +max double when
// there is nothing. When the lower bound is at least maxDistance, it is returned without the
// exact query (a march towards a level below maxDistance only needs to know it is farther).
// Safe to call from several threads.
double layeredDistance(const std::vector<const DistanceField*>& fields, const RayScene* exact,
                       const Vec3& p, double maxDistance = std::numeric_limits<double>::infinity());

// The unit gradient of layeredDistance at p (away from the nearest object): the deciding field's
// fine or coarse gradient, else the direction from the exact closest point; zero when undefined.
Vec3 layeredGradient(const std::vector<const DistanceField*>& fields, const RayScene* exact,
                     const Vec3& p);

// layeredDistance (without maxDistance) and layeredGradient at p, from one reading of the
// fields and at most one exact query: the same two values as the two calls. `reach`, when
// finite, is a guess of an upper bound of the distance (e.g. a nearby point's distance plus the
// step from it): the exact query searches within it first, and unbounded only when it finds
// nothing there (so a wrong guess costs time, never accuracy). The distance from a point near p
// to `closest`, when there is one, is such a guess for it.
struct DistanceAndGradient {
  double distance = 0.0;
  Vec3 gradient = Vec3::Zero();
  std::optional<Vec3> closest;  // the exact closest point, when the distance is an exact query's
};
DistanceAndGradient layeredDistanceAndGradient(
    const std::vector<const DistanceField*>& fields, const RayScene* exact, const Vec3& p,
    double reach = std::numeric_limits<double>::infinity());

}  // namespace skein::scene
