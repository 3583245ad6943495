#pragma once
// Base models and ground-truth strokes for the SecondSkin tests: primitives and compounds of them
// (a sphere, a bunny-like blob, a character-like body, a cylinder limb) seen by a perspective
// camera, and strokes made by projecting known 3D curves of each curve type into that camera:
// offset silhouettes (shell contours), curves on offset surfaces (shell projections), straight
// lines in tangent planes of the offset surface (tangent plane curves) and curves leaving the
// surface along its normal (normal plane curves). Everything here is computed independently of
// the classifier (ray hits, analytic offsets, vertex normals).

#include "skein/geometry/arc_length.h"
#include "skein/mesh/primitives.h"
#include "skein/mesh/triangle_mesh.h"
#include "skein/scene/ray_scene.h"
#include "skein/scene/silhouette.h"
#include "skein/tools/shell/shell_scene.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace skein::tools::shell::testing {

using geometry::Polyline2;

// A base model: meshes (one ray-scene object each), their area-weighted vertex normals, the
// camera, and the ShellScene the classifier sees (visible contour runs, no features).
struct BaseModel {
  std::string name;
  std::vector<std::shared_ptr<const mesh::TriangleMesh>> meshes;
  std::vector<std::vector<Vec3>> normals;  // per mesh, per vertex
  scene::RayScene rays;
  view::Camera camera;
  // The exact unit normal at a surface point when the model knows it (analytic shapes); else
  // contour points take the normal of the nearest mesh vertex.
  std::function<Vec3(const Vec3&)> exactNormal;
  ShellScene shell;
};

// Area-weighted vertex normals (the triangles' winding side).
inline std::vector<Vec3> vertexNormals(const mesh::TriangleMesh& m) {
  std::vector<Vec3> n(m.vertices.size(), Vec3::Zero());
  for (const Vec3i& t : m.triangles) {
    const Vec3 a = m.vertices[static_cast<std::size_t>(t[0])];
    const Vec3 b = m.vertices[static_cast<std::size_t>(t[1])];
    const Vec3 c = m.vertices[static_cast<std::size_t>(t[2])];
    const Vec3 face = (b - a).cross(c - a);  // |face| = 2 area
    for (int k = 0; k < 3; ++k) {
      n[static_cast<std::size_t>(t[k])] += face;
    }
  }
  for (Vec3& v : n) {
    if (v.norm() > 0.0) {
      v.normalize();
    }
  }
  return n;
}

// The default view of the tests: perspective, 40 degrees, 1280 x 800, from the front and a little
// above and to the right of `target`, at `distance`.
inline view::Camera testCamera(const Vec3& target, double distance) {
  const Vec3 dir = Vec3(0.15, 0.25, 1.0).normalized();
  return view::Camera::lookAt(target + distance * dir, target, Vec3::UnitY(), 40.0, 1280, 800);
}

inline std::unique_ptr<BaseModel> makeModel(const std::string& name,
                                            std::vector<mesh::TriangleMesh> meshes,
                                            const view::Camera& camera) {
  auto model = std::make_unique<BaseModel>();
  model->name = name;
  model->camera = camera;
  std::vector<Polyline3> contours;
  for (mesh::TriangleMesh& m : meshes) {
    auto shared = std::make_shared<const mesh::TriangleMesh>(std::move(m));
    model->normals.push_back(vertexNormals(*shared));
    const std::vector<Polyline3> c = scene::occludingContours(*shared, camera);
    contours.insert(contours.end(), c.begin(), c.end());
    model->rays.add(shared);
    model->meshes.push_back(shared);
  }
  model->shell.camera = camera;
  model->shell.base = &model->rays;
  model->shell.contours = visibleContourRuns(contours, camera, model->rays);
  return model;
}

inline std::unique_ptr<BaseModel> sphereModel() {
  auto m =
      makeModel("sphere", {mesh::sphere({1.0, Vec3::Zero(), 96})}, testCamera(Vec3::Zero(), 5.0));
  m->exactNormal = [](const Vec3& p) -> Vec3 { return p.normalized(); };
  return m;
}

// A bunny-like blob: a lumpy body (a sphere displaced by smooth waves), a head and two ears.
inline std::unique_ptr<BaseModel> blobModel() {
  mesh::TriangleMesh body = mesh::sphere({1.0, Vec3::Zero(), 96});
  for (Vec3& v : body.vertices) {
    const Vec3 u = v.normalized();
    const double r = 1.0 + 0.08 * std::sin(3.0 * u.x() + 1.0) * std::cos(2.0 * u.y()) +
                     0.05 * std::sin(4.0 * u.z());
    v = Vec3(1.15 * r * u.x(), 0.85 * r * u.y(), r * u.z());
  }
  mesh::TriangleMesh head = mesh::sphere({0.5, Vec3(0.75, 0.75, 0.2), 64});
  mesh::TriangleMesh earL =
      mesh::capsule({0.12, 0.8, Vec3(0.6, 1.4, 0.15), Vec3(-0.3, 1.0, 0.0), 32});
  mesh::TriangleMesh earR =
      mesh::capsule({0.12, 0.8, Vec3(0.95, 1.4, 0.25), Vec3(0.3, 1.0, 0.0), 32});
  return makeModel("blob", {body, head, earL, earR}, testCamera(Vec3(0.2, 0.3, 0.0), 6.0));
}

// A character-like body: torso and head, arms and legs (capsules), one mesh each.
inline std::unique_ptr<BaseModel> characterModel() {
  std::vector<mesh::TriangleMesh> parts;
  parts.push_back(mesh::capsule({0.45, 1.6, Vec3(0, 0.2, 0), Vec3::UnitY(), 64}));
  parts.push_back(mesh::sphere({0.33, Vec3(0, 1.35, 0), 64}));
  parts.push_back(mesh::capsule({0.14, 1.3, Vec3(-0.85, 0.35, 0), Vec3(-1, -0.6, 0), 32}));
  parts.push_back(mesh::capsule({0.14, 1.3, Vec3(0.85, 0.35, 0), Vec3(1, -0.6, 0), 32}));
  parts.push_back(mesh::capsule({0.18, 1.5, Vec3(-0.25, -1.2, 0), Vec3::UnitY(), 32}));
  parts.push_back(mesh::capsule({0.18, 1.5, Vec3(0.25, -1.2, 0), Vec3::UnitY(), 32}));
  return makeModel("character", parts, testCamera(Vec3(0, 0.1, 0), 7.0));
}

// A limb: a horizontal cylinder (capped) seen from the front.
inline std::unique_ptr<BaseModel> limbModel() {
  auto m = makeModel("limb", {mesh::cylinder({0.45, 3.0, Vec3::Zero(), Vec3::UnitX(), 96})},
                     testCamera(Vec3::Zero(), 5.0));
  m->exactNormal = [](const Vec3& p) -> Vec3 { return Vec3(0, p.y(), p.z()).normalized(); };
  return m;
}

// Deterministic pen jitter: uniform in [-amplitude, amplitude] px per coordinate.
class Jitter {
 public:
  explicit Jitter(std::uint64_t seed) : state_(seed * 2654435761U + 1) {}
  double next(double amplitude) {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state_ >> 11U) * 0x1.0p-53;
    return amplitude * (2.0 * u - 1.0);
  }

 private:
  std::uint64_t state_;
};

// The stroke a pen draws along a world curve: its projection resampled every `spacing` px, with
// jitter of `jitter` px.
inline Polyline2 penStroke(const view::Camera& camera, const Polyline3& world, Jitter& rng,
                           double jitter = 0.4, double spacing = 2.5) {
  Polyline2 projected;
  if (world.size() < 2) {
    ADD_FAILURE() << "no curve to draw";
    return {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)};
  }
  for (const Vec3& p : world) {
    projected.push_back(camera.project(p).head<2>());
  }
  const std::vector<double> arc = geometry::cumulativeArcLength(projected);
  const auto count = static_cast<std::size_t>(std::max(3.0, std::ceil(arc.back() / spacing)) + 1);
  Polyline2 out = geometry::equispacedSamples(projected, count);
  for (Vec2& p : out) {
    p += Vec2(rng.next(jitter), rng.next(jitter));
  }
  return out;
}

// Samples of f on [0, 1].
inline Polyline3 sampleCurve(const std::function<Vec3(double)>& f, std::size_t n = 400) {
  Polyline3 out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(f(static_cast<double>(i) / static_cast<double>(n - 1)));
  }
  return out;
}

// A point on the base surface seen at a pixel, with its interpolated vertex normal (facing the
// eye).
struct SurfacePoint {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
};

inline std::optional<SurfacePoint> surfaceAt(const BaseModel& m, const Vec2& pixel) {
  const geometry::Ray ray = m.camera.rayThroughPixel(pixel);
  const auto hit = m.rays.firstHit(ray);
  if (!hit) {
    return std::nullopt;
  }
  const scene::Hit h = m.rays.refine(ray, *hit);
  const mesh::TriangleMesh& mesh = *m.meshes[h.object];
  const std::vector<Vec3>& n = m.normals[h.object];
  const Vec3i t = mesh.triangles[h.triangle];
  const double u = h.barycentric.x();
  const double v = h.barycentric.y();
  Vec3 normal = ((1.0 - u - v) * n[static_cast<std::size_t>(t[0])] +
                 u * n[static_cast<std::size_t>(t[1])] + v * n[static_cast<std::size_t>(t[2])])
                    .normalized();
  if (normal.dot(ray.direction) > 0.0) {
    normal = -normal;
  }
  return SurfacePoint{h.point, normal};
}

// The pixel of a world point.
inline Vec2 pixelOf(const view::Camera& camera, const Vec3& p) {
  return camera.project(p).head<2>();
}

// The normal at a contour vertex: the normal of the nearest mesh vertex (contours follow edges).
inline Vec3 contourNormal(const BaseModel& m, const Vec3& p) {
  if (m.exactNormal) {
    return m.exactNormal(p);
  }
  double best = std::numeric_limits<double>::infinity();
  Vec3 normal = Vec3::Zero();
  for (std::size_t k = 0; k < m.meshes.size(); ++k) {
    const std::vector<Vec3>& verts = m.meshes[k]->vertices;
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const double d = (verts[i] - p).squaredNorm();
      if (d < best) {
        best = d;
        normal = m.normals[k][i];
      }
    }
  }
  return normal;
}

// The stretch of the visible contour run nearest `anchor` (pixels) extending `halfLength` px of
// its image to either side of the point nearest the anchor, each point moved `height` world units
// along the surface normal there: an offset silhouette of the base surface.
inline Polyline3 offsetContour(const BaseModel& m, const Vec2& anchor, double halfLength,
                               double height) {
  const Polyline3* best = nullptr;
  std::size_t bestIndex = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (const Polyline3& run : m.shell.contours) {
    for (std::size_t i = 0; i + 1 < run.size(); ++i) {
      const Vec2 a = pixelOf(m.camera, run[i]);
      const Vec2 e = pixelOf(m.camera, run[i + 1]) - a;
      const double t = std::clamp((anchor - a).dot(e) / std::max(e.squaredNorm(), 1e-12), 0.0, 1.0);
      const double d = (a + t * e - anchor).norm();
      if (d < bestD) {
        bestD = d;
        best = &run;
        bestIndex = i;
      }
    }
  }
  EXPECT_NE(best, nullptr);
  EXPECT_LT(bestD, 40.0) << m.name << ": no contour near the anchor " << anchor.transpose();
  if (best == nullptr) {
    return {};
  }
  // The run densified (long straight contour edges get points every ~1 px).
  Polyline3 dense;
  for (std::size_t i = 0; i + 1 < best->size(); ++i) {
    const Vec3 a = (*best)[i];
    const Vec3 b = (*best)[i + 1];
    const double px = (pixelOf(m.camera, b) - pixelOf(m.camera, a)).norm();
    const auto steps = static_cast<std::size_t>(std::ceil(px)) + 1;
    for (std::size_t k = 0; k < steps; ++k) {
      dense.push_back(a + (b - a) * (static_cast<double>(k) / static_cast<double>(steps)));
    }
  }
  dense.push_back(best->back());
  Polyline2 image;
  for (const Vec3& p : dense) {
    image.push_back(pixelOf(m.camera, p));
  }
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    if ((image[i] - anchor).norm() < (image[nearest] - anchor).norm()) {
      nearest = i;
    }
  }
  (void)bestIndex;
  const std::vector<double> arc = geometry::cumulativeArcLength(image);
  const double from = arc[nearest] - halfLength;
  const double to = arc[nearest] + halfLength;
  Polyline3 out;
  for (std::size_t i = 0; i < dense.size(); ++i) {
    if (arc[i] >= from && arc[i] <= to) {
      const Vec3 p = dense[i];
      out.push_back(p + height * contourNormal(m, p));
    }
  }
  return out;
}

// A curve on the offset surface at `height`: the surface points under a pixel-space curve,
// moved along their normals. Every pixel must see the surface.
inline Polyline3 onOffsetSurface(const BaseModel& m, const std::function<Vec2(double)>& pixels,
                                 double height) {
  Polyline3 out;
  for (std::size_t i = 0; i < 300; ++i) {
    const Vec2 px = pixels(static_cast<double>(i) / 299.0);
    const auto s = surfaceAt(m, px);
    EXPECT_TRUE(s.has_value()) << m.name << ": pixel " << px.transpose() << " misses the surface";
    if (s) {
      out.push_back(s->point + height * s->normal);
    }
  }
  return out;
}

// A straight segment of `length` world units in the tangent plane of the offset surface above
// the surface point at `anchor`, along the screen direction `screenDir` (made tangent).
inline Polyline3 tangentLine(const BaseModel& m, const Vec2& anchor, const Vec2& screenDir,
                             double length, double height) {
  const auto s = surfaceAt(m, anchor);
  EXPECT_TRUE(s.has_value()) << m.name << ": anchor " << anchor.transpose() << " misses";
  if (!s) {
    return {};
  }
  const Vec3 world = screenDir.x() * m.camera.right() - screenDir.y() * m.camera.trueUp();
  const Vec3 d = (world - world.dot(s->normal) * s->normal).normalized();
  const Vec3 c = s->point + height * s->normal;
  return sampleCurve([&](double u) -> Vec3 { return c + (u - 0.5) * length * d; }, 50);
}

// A curve leaving the surface point at `anchor` along its normal for `length` world units,
// bending by `bend` (world units at the end) along the screen direction `bendDir`.
inline Polyline3 normalCurve(const BaseModel& m, const Vec2& anchor, double length, double bend,
                             const Vec2& bendDir = Vec2(0, -1)) {
  const auto s = surfaceAt(m, anchor);
  EXPECT_TRUE(s.has_value()) << m.name << ": anchor " << anchor.transpose() << " misses";
  if (!s) {
    return {};
  }
  const Vec3 world = bendDir.x() * m.camera.right() - bendDir.y() * m.camera.trueUp();
  const Vec3 b = (world - world.dot(s->normal) * s->normal).normalized();
  return sampleCurve(
      [&](double u) -> Vec3 { return s->point + u * length * s->normal + u * u * bend * b; }, 200);
}

// A handle: a cubic leaving the surface at `a` along the normal and returning at `b` along the
// normal there, `lift` world units out.
inline Polyline3 handleCurve(const BaseModel& m, const Vec2& a, const Vec2& b, double lift) {
  const auto sa = surfaceAt(m, a);
  const auto sb = surfaceAt(m, b);
  EXPECT_TRUE(sa.has_value() && sb.has_value()) << m.name << ": a handle end misses";
  if (!sa || !sb) {
    return {};
  }
  const Vec3 p0 = sa->point;
  const Vec3 p1 = sa->point + lift * sa->normal;
  const Vec3 p2 = sb->point + lift * sb->normal;
  const Vec3 p3 = sb->point;
  return sampleCurve(
      [&](double t) -> Vec3 {
        const double s = 1.0 - t;
        return s * s * s * p0 + 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t * p3;
      },
      200);
}

}  // namespace skein::tools::shell::testing
