#pragma once
// Scenes for the Skippy tests: analytic spheres as ray scene + one distance field each, and
// cameras that look at them.

#include "skein/document/document.h"
#include "skein/mesh/primitives.h"
#include "skein/scene/distance_field.h"
#include "skein/scene/ray_scene.h"
#include "skein/session/session.h"
#include "skein/tools/skip/skip_scene.h"
#include "skein/view/camera.h"

#include <algorithm>
#include <memory>
#include <vector>

namespace skein::tools::skip::test {

struct Ball {
  Vec3 center = Vec3::Zero();
  double radius = 1.0;
};

// Owns the geometry a SkipScene borrows.
struct TestScene {
  scene::RayScene rays;
  std::vector<std::unique_ptr<scene::DistanceField>> fields;

  // One sphere mesh per ball (fine tessellation), with its distance field unless exactOnly.
  explicit TestScene(const std::vector<Ball>& balls, bool exactOnly = false) {
    for (const Ball& b : balls) {
      auto m = std::make_shared<mesh::TriangleMesh>(mesh::sphere({b.radius, b.center, 96}));
      rays.add(m);
      if (!exactOnly) {
        // Coarser than the default (diagonal / 128) to keep the tests fast; trilinear error on a
        // sphere of radius >= 0.3 stays below 1e-3.
        const double voxel = std::min(0.05, b.radius / 8.0);
        fields.push_back(std::make_unique<scene::DistanceField>(
            *m, scene::DistanceFieldOptions{voxel, 9.0 * voxel}));
      }
    }
  }

  SkipScene view() const {
    SkipScene s;
    s.rays = &rays;
    for (const auto& f : fields) {
      s.fields.push_back(f.get());
    }
    s.workspace = rays.bounds();
    return s;
  }
};

// An orthographic camera on +z looking at the origin, 800 x 800 px over 4 world units.
inline view::Camera orthoCamera() {
  view::Camera c =
      view::Camera::lookAt({0.0, 0.0, 10.0}, Vec3::Zero(), Vec3::UnitY(), 40.0, 800, 800);
  c.projection = view::Projection::Orthographic;
  c.orthoHeight = 4.0;
  c.validate();
  return c;
}

// A perspective camera on +z at distance 6.
inline view::Camera perspectiveCamera() {
  return view::Camera::lookAt({0.0, 0.0, 6.0}, Vec3::Zero(), Vec3::UnitY(), 40.0, 800, 800);
}

// The pixels of world points seen by a camera.
inline std::vector<Vec2> projectAll(const view::Camera& camera, const Polyline3& points) {
  std::vector<Vec2> out;
  for (const Vec3& p : points) {
    out.push_back(camera.project(p).head<2>());
  }
  return out;
}

// Distance of a line (origin + t dir, unit dir) to a point.
inline double lineDistance(const geometry::Ray& ray, const Vec3& p) {
  return (p - ray.origin).cross(ray.direction).norm();
}

// The newest curve of the session's top layer (precondition: it has one).
inline const document::Curve& lastCurve(const session::Session& s) {
  return s.document().layers.back().curves.back();
}

}  // namespace skein::tools::skip::test
