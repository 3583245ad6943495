#pragma once
// What a Skippy stroke is inferred against: the ray scene, one distance field per object, and the
// workspace whose bounding cube is the paper's unit cube (skippy.txt, Sec. 4).

#include "skein/geometry/bounding_box.h"
#include "skein/scene/distance_field.h"
#include "skein/scene/layered_distance.h"
#include "skein/scene/ray_scene.h"
#include "skein/types.h"

#include <functional>
#include <limits>
#include <vector>

namespace skein::tools {
struct ToolContext;
}

namespace skein::tools::skip {

// Borrowed views of the scene; everything must outlive the SkipScene (for a tool: one event).
struct SkipScene {
  const scene::RayScene* rays = nullptr;            // every object, for hits and closest points
  std::vector<const scene::DistanceField*> fields;  // one per object (may be empty: exact only)
  geometry::BoundingBox workspace;                  // bounds of the objects (empty: no geometry)

  // World units per unit of the paper's unit-cube workspace: the longest side of `workspace`
  // (1 when empty or flat).
  double unitScale() const;
  // The smallest voxel size of the fields (0 when there are none).
  double voxelSize() const;

  // The Euclidean distance from p to the nearest object (world units): scene::layeredDistance,
  // the fields' fine band, then their coarse far level, else the exact closest point of `rays`.
  // 1-Lipschitz up to the fields' accuracy (about a voxel). +max double when there is nothing.
  double distance(const Vec3& p) const;
  // distance(p), except that beyond every field's far level, when their far bands are at least
  // maxDistance, that lower bound stands in for the exact query (never more than the truth).
  double distance(const Vec3& p, double maxDistance) const;
  // The smallest far band of the fields (world units): within it distance() needs no exact
  // query; 0 when there are no fields.
  double farReach() const;
  // The unit gradient of distance() at p (away from the nearest surface); zero when undefined.
  Vec3 gradient(const Vec3& p) const;
  // distance(p) and gradient(p) from one query (scene::layeredDistanceAndGradient, whose
  // `reach` is a likely upper bound of the distance).
  scene::DistanceAndGradient distanceAndGradient(
      const Vec3& p, double reach = std::numeric_limits<double>::infinity()) const;
  // distance() as a scene::DistanceFunction (for scene::levelCrossings); borrows *this.
  std::function<double(const Vec3&)> distanceFunction() const;
};

// The scene of a tool's context: context.scene, the derived cache's distance field of every scene
// mesh of the document (cache.distanceField, built once per mesh), and their bounds. Valid until
// the next event (the cache's references).
SkipScene skipScene(const ToolContext& context);

}  // namespace skein::tools::skip
