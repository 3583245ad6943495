#pragma once
// An extruded (generalised cylinder) sketch surface: a 3D generator polyline swept along a fixed
// direction, unbounded both ways. The orthographic extruded surface is the case of a principal
// axis, the oblique one of any direction (ILoveSketch, Figs. 13 and 14).

#include "skein/geometry/ray.h"
#include "skein/types.h"

#include <optional>

namespace skein::geometry {

// The surface {g(s) + h * direction : s along the generator, h real}, world space.
struct ExtrudedSurface {
  Polyline3 generator;             // >= 2 finite points
  Vec3 direction = Vec3::UnitZ();  // unit extrusion direction

  // A validated surface; the direction is normalised here. Throws InputError like validate().
  static ExtrudedSurface fromCurve(Polyline3 generator, const Vec3& direction);

  // Throws InputError naming the problem: fewer than 2 generator points, a non-finite point, a
  // zero or non-finite direction, or a generator parallel to the direction (the surface would
  // have no width: it projects to a point along the direction).
  void validate() const;
};

// Where a ray meets an extruded surface.
struct SurfaceHit {
  double t = 0;                 // ray parameter, world units along the ray, >= 0
  int segment = 0;              // generator segment (points segment, segment + 1) under the hit
  double segmentParameter = 0;  // in [0, 1] along that segment
  double height = 0;            // signed distance along direction from the generator point
  Vec3 point = Vec3::Zero();    // the hit, world space
};

// The hit nearest the ray origin (smallest t >= 0); nullopt when the ray misses: it runs
// parallel to the extrusion direction, or every crossing is behind its origin. Precondition: the
// surface is valid.
std::optional<SurfaceHit> intersect(const Ray& ray, const ExtrudedSurface& surface);

}  // namespace skein::geometry
