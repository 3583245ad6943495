#pragma once
// Where a ray crosses a level set {p : d(p) = level} of a distance function d: the offset
// surfaces that SecondSkin projects shell curves onto and the isosurfaces on which Skippy places
// candidate vertices. d must be 1-Lipschitz (a Euclidean distance, exact or from a distance
// field), so a step of |d - level| never jumps over a crossing; the march then brackets each sign
// change and bisects it.

#include "skein/geometry/ray.h"
#include "skein/scene/distance_field.h"
#include "skein/scene/ray_scene.h"
#include "skein/types.h"

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace skein::scene {

// A distance from a world point to some geometry (world units, >= 0, 1-Lipschitz).
using DistanceFunction = std::function<double(const Vec3&)>;

// One crossing of the level set along a ray.
struct LevelCrossing {
  double t = 0.0;             // world units along the (unit) ray
  Vec3 point = Vec3::Zero();  // ray.at(t)
  bool entering = false;      // true where d falls below the level (the ray goes inside)
};

struct LevelSetRayOptions {
  double tolerance = 1e-6;  // world units: |t| accuracy of each crossing (bisection stops there)
  double minStep = 0.0;  // world units: the smallest march step; 0 = 1e-3 x (level + tMax / 1000)
  std::size_t maxSteps = 100'000;  // march steps before giving up (the crossings found so far)
};

// Every crossing of d = level along `ray` for t in [0, tMax], in order of t. tMax must be finite
// and level >= 0 (throws InputError otherwise). A crossing that only grazes the level set within
// minStep may be missed; crossings closer together than minStep may merge.
std::vector<LevelCrossing> levelCrossings(const geometry::Ray& ray, double tMax, double level,
                                          const DistanceFunction& distance,
                                          const LevelSetRayOptions& options = {});

// The exact distance to every object of a ray scene (Embree closest point). The scene must
// outlive the function.
DistanceFunction sceneDistance(const RayScene& scene);

// The distance to the nearest of several distance fields (one per object). The fields must
// outlive the function. Beyond a field's band, its band width stands in (never more than the
// true distance, so marches stay safe).
DistanceFunction fieldDistance(std::vector<const DistanceField*> fields);

// The distance from p to the nearest object (world units): the smallest in-band value of the
// fields when it is decided (no larger than the band of every field p is beyond), else the exact
// closest point of `exact` searched within maxDistance. Where that finds nothing (or `exact` is
// null), a lower bound stands in: the larger of maxDistance (when `exact` searched) and the
// smallest in-band value or band (+max double when there is nothing). Accurate to about a voxel
// where a field decides; exact below maxDistance elsewhere; never more than the true distance
// (up to the fields' accuracy), so marches on it stay safe.
double bandedDistance(const std::vector<const DistanceField*>& fields, const RayScene* exact,
                      const Vec3& p, double maxDistance = std::numeric_limits<double>::infinity());

// bandedDistance() as a DistanceFunction; the fields and `exact` must outlive it.
DistanceFunction bandedDistanceFunction(
    std::vector<const DistanceField*> fields, const RayScene* exact,
    double maxDistance = std::numeric_limits<double>::infinity());

}  // namespace skein::scene
