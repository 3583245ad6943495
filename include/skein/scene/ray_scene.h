#pragma once
// Ray and closest-point queries on a set of triangle meshes (Embree 3). Each object is a geometry
// of one dynamic scene whose two-level builder keeps a BVH per geometry, so adding or removing an
// object builds only its BVH and the small top level. Queries are const and safe to call from
// several threads at once.

#include "skein/geometry/bounding_box.h"
#include "skein/geometry/ray.h"
#include "skein/mesh/triangle_mesh.h"
#include "skein/types.h"

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace skein::scene {

using ObjectId = std::uint32_t;

// A ray-surface intersection, as precise as Embree's single-precision traversal (relative error
// about 1e-7 of the coordinates); RayScene::refine() makes it exact in double precision.
struct Hit {
  double t = 0.0;              // distance along the (unit) ray direction
  Vec3 point = Vec3::Zero();   // world position
  Vec3 normal = Vec3::Zero();  // unit geometric normal of the triangle (its winding's side)
  bool frontFacing = false;    // true when the ray enters through the normal's side
  ObjectId object = 0;
  std::uint32_t triangle = 0;
  Vec2 barycentric = Vec2::Zero();  // (u, v): point = (1-u-v) a + u b + v c
};

// The closest surface point to a query point.
struct ClosestPoint {
  Vec3 point = Vec3::Zero();
  double distance = 0.0;
  ObjectId object = 0;
  std::uint32_t triangle = 0;
};

class RayScene {
 public:
  RayScene();
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;
  RayScene(RayScene&& other) noexcept;
  RayScene& operator=(RayScene&& other) noexcept;

  // Adds a mesh (world space, validated by the caller) and builds its BVH; returns its id.
  ObjectId add(std::shared_ptr<const mesh::TriangleMesh> worldMesh);
  // Removes an object; other objects' BVHs are untouched. Throws std::out_of_range if unknown.
  void remove(ObjectId id);
  // Number of live objects.
  std::size_t objectCount() const;
  // Bounds of all live objects (empty when there are none).
  geometry::BoundingBox bounds() const;
  // The mesh of a live object.
  const mesh::TriangleMesh& mesh(ObjectId id) const;

  // The nearest hit with t in [0, tMax], or nullopt.
  std::optional<Hit> firstHit(const geometry::Ray& ray,
                              double tMax = std::numeric_limits<double>::infinity()) const;
  // True when the ray meets a surface with t in [0, tMax] (tMax rounded to float): an occlusion
  // test, cheaper than firstHit() since it stops at any hit and builds no record.
  bool anyHit(const geometry::Ray& ray,
              double tMax = std::numeric_limits<double>::infinity()) const;
  // Every hit with t in [0, tMax], sorted by t (entries and exits alike); a ray through a shared
  // edge or vertex yields one hit there, not one per triangle.
  std::vector<Hit> allHits(const geometry::Ray& ray,
                           double tMax = std::numeric_limits<double>::infinity()) const;
  // The hit recomputed in double precision on its triangle (t, point, barycentric; the normal
  // from the double-precision vertices). Costs a few memory reads per hit.
  Hit refine(const geometry::Ray& ray, const Hit& hit) const;

  // The closest surface point within maxDistance of p, or nullopt.
  std::optional<ClosestPoint> closestPoint(
      const Vec3& p, double maxDistance = std::numeric_limits<double>::infinity()) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skein::scene
