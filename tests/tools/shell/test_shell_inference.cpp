// Ground truth for SecondSkin's inference (secondskin.txt, Sec. 3.2) and fitness (Sec. 3.3):
// known 3D curves over a sphere and a cylinder, built analytically here (offset silhouettes,
// curves on offset surfaces, normal curves, tangent lines), projected into perspective and
// orthographic cameras, replayed through inferCurve and compared point by point (each inferred
// point lies on its sample's ray, as does the known one) within 1 % of the base model's
// bounding-box diagonal, RMS and worst point.

#include "skein/error.h"
#include "skein/mesh/primitives.h"
#include "skein/scene/distance_field.h"
#include "skein/scene/level_set_ray.h"
#include "skein/scene/ray_scene.h"
#include "skein/scene/silhouette.h"
#include "skein/tools/shell/shell_inference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace skein::tools::shell {
namespace {

using geometry::Polyline2;

view::Camera perspectiveCamera() {
  return view::Camera::lookAt({1.5, 1.2, 4.5}, Vec3::Zero(), Vec3::UnitY(), 40.0, 1280, 800);
}

view::Camera orthographicCamera() {
  view::Camera camera = perspectiveCamera();
  camera.projection = view::Projection::Orthographic;
  camera.orthoHeight = 3.0;
  return camera;
}

// A base model: its mesh in a ray scene, and the shell scene of a camera over it.
struct Base {
  std::unique_ptr<scene::RayScene> rays = std::make_unique<scene::RayScene>();
  double diagonal = 0.0;

  explicit Base(const mesh::TriangleMesh& mesh) {
    rays->add(std::make_shared<mesh::TriangleMesh>(mesh));
    diagonal = rays->bounds().diagonal();
  }
  ShellScene scene(const view::Camera& camera) const {
    ShellScene s;
    s.camera = camera;
    s.base = rays.get();
    return s;
  }
};

Base sphereBase() {
  return Base(mesh::sphere({1.0, Vec3::Zero(), 160}));
}

Base cylinderBase() {
  mesh::CylinderOptions options;
  options.radius = 0.5;
  options.height = 3.0;
  options.resolution = 160;
  return Base(mesh::cylinder(options));
}

Polyline2 project(const view::Camera& camera, const Polyline3& curve) {
  Polyline2 out;
  for (const Vec3& p : curve) {
    out.push_back(camera.project(p).head<2>());
  }
  return out;
}

struct PointError {
  double rms = 0.0;
  double worst = 0.0;
};

PointError compare(const Polyline3& inferred, const Polyline3& truth) {
  EXPECT_EQ(inferred.size(), truth.size());
  PointError e;
  if (inferred.size() != truth.size() || truth.empty()) {
    e.rms = e.worst = std::numeric_limits<double>::infinity();
    return e;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double d = (inferred[i] - truth[i]).norm();
    sum += d * d;
    e.worst = std::max(e.worst, d);
  }
  e.rms = std::sqrt(sum / static_cast<double>(truth.size()));
  return e;
}

// Expects the inferred curve within 1 % of the diagonal, RMS and worst point.
void expectWithinOnePercent(const InferredCurve& curve, const Polyline3& truth, double diagonal,
                            const std::string& what) {
  const PointError e = compare(curve.points, truth);
  EXPECT_LE(e.rms, 0.01 * diagonal) << what << ": rms " << e.rms << " (" << curve.detail << ")";
  EXPECT_LE(e.worst, 0.01 * diagonal)
      << what << ": worst " << e.worst << " (" << curve.detail << ")";
  ::testing::Test::RecordProperty(what + "_rms_percent", std::to_string(100.0 * e.rms / diagonal));
  ::testing::Test::RecordProperty(what + "_worst_percent",
                                  std::to_string(100.0 * e.worst / diagonal));
  std::printf("%-40s rms %.4f%%  worst %.4f%% of the diagonal  [%s]\n", what.c_str(),
              100.0 * e.rms / diagonal, 100.0 * e.worst / diagonal, curve.detail.c_str());
}

// An orthonormal basis (u, v) of the plane orthogonal to the unit vector a, u near the camera's
// right axis.
std::pair<Vec3, Vec3> basisAcross(const Vec3& a, const view::Camera& camera) {
  Vec3 u = camera.right() - camera.right().dot(a) * a;
  u.normalize();
  return {u, a.cross(u)};
}

// The silhouette circle of the sphere (centre c, radius rho) seen by the camera, at angle phi
// about its axis (analytic: the tangent points of the rays from the eye, or the great circle
// orthogonal to the view direction for an orthographic camera).
Vec3 sphereSilhouette(const view::Camera& camera, const Vec3& c, double rho, double phi) {
  Vec3 centre = c;
  double radius = rho;
  Vec3 a = camera.forward();
  if (camera.projection == view::Projection::Perspective) {
    const Vec3 v = c - camera.eye;
    const double distance = v.norm();
    a = v / distance;
    centre = camera.eye + a * (distance - rho * rho / distance);
    radius = rho * std::sqrt(distance * distance - rho * rho) / distance;
  }
  const auto [u, w] = basisAcross(a, camera);
  return centre + radius * (std::cos(phi) * u + std::sin(phi) * w);
}

// The first intersection of a ray with the sphere |p - c| = rho, or nullopt.
std::optional<Vec3> raySphere(const geometry::Ray& ray, const Vec3& c, double rho) {
  const Vec3 oc = ray.origin - c;
  const double b = oc.dot(ray.direction);
  const double disc = b * b - (oc.squaredNorm() - rho * rho);
  if (disc < 0.0) {
    return std::nullopt;
  }
  const double t = -b - std::sqrt(disc);
  if (t < 0.0) {
    return std::nullopt;
  }
  return ray.at(t);
}

std::vector<view::Camera> bothCameras() {
  return {perspectiveCamera(), orthographicCamera()};
}

std::string cameraName(const view::Camera& camera) {
  return camera.projection == view::Projection::Perspective ? "perspective" : "orthographic";
}

// ---- Shell contours ----

TEST(ShellInference, MatchedShellContourIsTheOffsetSilhouette) {
  const Base base = sphereBase();
  const double h = 0.1;
  for (const view::Camera& camera : bothCameras()) {
    Polyline3 truth;
    ContourMatch match;
    for (int i = 0; i <= 80; ++i) {
      const double phi = 0.3 + 1.9 * i / 80.0;
      truth.push_back(sphereSilhouette(camera, Vec3::Zero(), 1.0 + h, phi));
    }
    for (int i = 0; i <= 200; ++i) {
      const double phi = 0.3 + 1.9 * i / 200.0;
      match.segment.push_back(sphereSilhouette(camera, Vec3::Zero(), 1.0, phi));
    }
    const InferredCurve curve = inferCurve(project(camera, truth), CurveType::ShellContour, match,
                                           base.scene(camera), {}, {}, false);
    EXPECT_EQ(curve.type, CurveType::ShellContour);
    EXPECT_FALSE(curve.fellBack);
    expectWithinOnePercent(curve, truth, base.diagonal, "matched_contour_" + cameraName(camera));
    EXPECT_NEAR(curve.height, h, 0.01 * base.diagonal);
  }
}

// The largest second difference of the view depths along a curve, |z_{i-1} - 2 z_i + z_{i+1}|:
// how much it wobbles towards and away from the eye from one sample to the next.
double depthWobble(const Polyline3& curve, const view::Camera& camera) {
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < curve.size(); ++i) {
    worst =
        std::max(worst, std::abs(camera.viewDepth(curve[i - 1]) - 2.0 * camera.viewDepth(curve[i]) +
                                 camera.viewDepth(curve[i + 1])));
  }
  return worst;
}

// A matched contour on a coarse sphere (96 segments around, as in the app test), traced through
// the classifier against the mesh's own occluding contour (which follows mesh edges and zigzags
// in depth across the silhouette's triangles): the curve follows the analytic offset silhouette
// (RMS within 1 % of the diagonal), its view depth wobbles by at most 1e-3 of the diagonal per
// sample (the largest second difference; the analytic curve's own are below 1e-4), and by at most
// half as much as without the contour's depth smoothing (contourSmoothingIterations = 0).
TEST(ShellInference, MatchedContourOfATessellatedSphereDoesNotWobble) {
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 96});
  const Base base(sphere);
  const double h = 0.1;
  for (const view::Camera& camera : bothCameras()) {
    ShellScene scene = base.scene(camera);
    scene.contours = scene::occludingContours(sphere, camera);
    Polyline3 truth;
    for (int i = 0; i <= 80; ++i) {
      truth.push_back(sphereSilhouette(camera, Vec3::Zero(), 1.0 + h, 0.3 + 1.9 * i / 80.0));
    }
    const Polyline2 pixels = project(camera, truth);
    const Classification classification = classifyStroke(pixels, scene);
    ASSERT_EQ(classification.pieces.size(), 1U);
    ASSERT_TRUE(classification.pieces[0].match.has_value());
    const InferredCurve curve = inferCurve(pixels, CurveType::ShellContour,
                                           classification.pieces[0].match, scene, {}, {}, false);
    InferenceOptions unsmoothed;
    unsmoothed.contourSmoothingIterations = 0;
    const InferredCurve raw =
        inferCurve(pixels, CurveType::ShellContour, classification.pieces[0].match, scene, {}, {},
                   false, unsmoothed);
    EXPECT_EQ(curve.type, CurveType::ShellContour);
    // RMS within 1 % of the diagonal; the worst point within 1.5 % (measured 1.31 % in
    // perspective: the paper's perspective approximation, 0.60 % on a fine sphere, plus the
    // inscribed polygon of a 96-segment silhouette).
    const PointError e = compare(curve.points, truth);
    EXPECT_LE(e.rms, 0.01 * base.diagonal) << cameraName(camera);
    EXPECT_LE(e.worst, 0.015 * base.diagonal) << cameraName(camera);
    std::printf("coarse matched contour %s: rms %.4f%%, worst %.4f%% of the diagonal\n",
                cameraName(camera).c_str(), 100.0 * e.rms / base.diagonal,
                100.0 * e.worst / base.diagonal);
    const double wobble = depthWobble(curve.points, camera);
    const double rawWobble = depthWobble(raw.points, camera);
    std::printf(
        "coarse matched contour %s: depth wobble %.5f of the diagonal, %.5f without the "
        "contour's smoothing (truth %.5f)\n",
        cameraName(camera).c_str(), wobble / base.diagonal, rawWobble / base.diagonal,
        depthWobble(truth, camera) / base.diagonal);
    EXPECT_LE(depthWobble(truth, camera), 1e-4 * base.diagonal);
    EXPECT_LE(wobble, 1e-3 * base.diagonal) << cameraName(camera);
    EXPECT_LE(wobble, 0.5 * rawWobble) << cameraName(camera);
  }
}

TEST(ShellInference, UnmatchedShellContourLiesOnTheMinimumSkewPlaneThroughS1AndSn) {
  const Base base = sphereBase();
  const double h = 0.1;
  for (const view::Camera& camera : bothCameras()) {
    // A quarter of the offset silhouette, off the sphere all along.
    Polyline3 truth;
    for (int i = 0; i <= 80; ++i) {
      truth.push_back(sphereSilhouette(camera, Vec3::Zero(), 1.0 + h, 0.4 + 1.2 * i / 80.0));
    }
    const InferredCurve curve = inferCurve(project(camera, truth), CurveType::ShellContour,
                                           std::nullopt, base.scene(camera), {}, {}, false);
    EXPECT_EQ(curve.type, CurveType::ShellContour);
    // S1 and Sn are the rays' tangent points on the offset sphere: the curve's ends (where the
    // distance along a tangent ray is flat, so they are the least well-defined points).
    EXPECT_LE((curve.points.front() - truth.front()).norm(), 0.01 * base.diagonal);
    EXPECT_LE((curve.points.back() - truth.back()).norm(), 0.01 * base.diagonal);
    expectWithinOnePercent(curve, truth, base.diagonal, "unmatched_contour_" + cameraName(camera));
  }
}

// ---- Shell projections ----

// A curve on the offset sphere from one side of its silhouette to the other across the front:
// the circle of the offset sphere through two silhouette points and a front point. No end is
// known, so the height is max(d1, dn) = h (the end rays touch the offset sphere).
TEST(ShellInference, ShellProjectionAcrossTheSphereAtTheEndsHeight) {
  const Base base = sphereBase();
  const double h = 0.15;
  const double rho = 1.0 + h;
  for (const view::Camera& camera : bothCameras()) {
    const Vec3 t1 = sphereSilhouette(camera, Vec3::Zero(), rho, std::numbers::pi + 0.3);
    const Vec3 t2 = sphereSilhouette(camera, Vec3::Zero(), rho, -0.2);
    const Vec3 toEye = -camera.forward();
    const Vec3 front = rho * (toEye + 0.35 * camera.trueUp()).normalized();
    const Vec3 normal = (t2 - t1).cross(front - t1).normalized();
    const Vec3 centre = normal * normal.dot(t1);
    const double radius = std::sqrt(rho * rho - centre.squaredNorm());
    const Vec3 e1 = (t1 - centre).normalized();
    const Vec3 e2 = normal.cross(e1);
    auto angle = [&](const Vec3& p) {
      double a = std::atan2((p - centre).dot(e2), (p - centre).dot(e1));
      return a < 0.0 ? a + 2.0 * std::numbers::pi : a;
    };
    double end = angle(t2);
    if (angle(front) > end) {
      end -= 2.0 * std::numbers::pi;
    }
    Polyline3 truth;
    for (int i = 0; i <= 100; ++i) {
      const double a = end * i / 100.0;
      truth.push_back(centre + radius * (std::cos(a) * e1 + std::sin(a) * e2));
    }
    const InferredCurve curve = inferCurve(project(camera, truth), CurveType::ShellProjection,
                                           std::nullopt, base.scene(camera), {}, {}, false);
    EXPECT_EQ(curve.type, CurveType::ShellProjection);
    EXPECT_NEAR(curve.height, h, 1e-3);
    expectWithinOnePercent(curve, truth, base.diagonal,
                           "shell_projection_sphere_" + cameraName(camera));
  }
}

// Known end heights: the heights are interpolated along the stroke, each sample on the offset
// sphere of its height (analytic ray-sphere intersections).
TEST(ShellInference, ShellProjectionInterpolatesKnownEndHeights) {
  const Base base = sphereBase();
  for (const view::Camera& camera : bothCameras()) {
    const Vec2 a = camera.project(Vec3(-0.6, -0.3, 0.5)).head<2>();
    const Vec2 b = camera.project(Vec3(0.5, 0.5, 0.6)).head<2>();
    Polyline2 pixels;
    for (int i = 0; i <= 60; ++i) {
      const double u = i / 60.0;
      const Vec2 bow = 40.0 * std::sin(std::numbers::pi * u) * Vec2(0.3, 1.0);
      pixels.push_back((1.0 - u) * a + u * b + bow);
    }
    std::vector<double> length(pixels.size(), 0.0);
    for (std::size_t i = 1; i < pixels.size(); ++i) {
      length[i] = length[i - 1] + (pixels[i] - pixels[i - 1]).norm();
    }
    const double h1 = 0.05;
    const double hn = 0.25;
    Polyline3 truth;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      const double u = length[i] / length.back();
      const auto p =
          raySphere(camera.rayThroughPixel(pixels[i]), Vec3::Zero(), 1.0 + (1.0 - u) * h1 + u * hn);
      ASSERT_TRUE(p.has_value());
      truth.push_back(*p);
    }
    EndConstraint start;
    start.height = h1;
    EndConstraint end;
    end.height = hn;
    const InferredCurve curve = inferCurve(pixels, CurveType::ShellProjection, std::nullopt,
                                           base.scene(camera), start, end, false);
    EXPECT_EQ(curve.type, CurveType::ShellProjection);
    expectWithinOnePercent(curve, truth, base.diagonal,
                           "shell_projection_heights_" + cameraName(camera));
    EXPECT_NEAR(curve.heights.front(), h1, 2e-3);
    EXPECT_NEAR(curve.heights.back(), hn, 2e-3);
  }
}

// The same over the sphere's distance field (InferenceOptions::offsetDistance) instead of the
// exact distance: within 1 % too.
TEST(ShellInference, ShellProjectionOnADistanceField) {
  const Base base = sphereBase();
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 160});
  const scene::DistanceField field(sphere);  // voxel: diagonal / 128
  InferenceOptions options;
  options.offsetDistance = scene::fieldDistance({&field});
  for (const view::Camera& camera : bothCameras()) {
    const Vec2 a = camera.project(Vec3(-0.7, -0.2, 0.5)).head<2>();
    const Vec2 b = camera.project(Vec3(0.6, 0.4, 0.6)).head<2>();
    Polyline2 pixels;
    Polyline3 truth;
    const double h = 0.12;
    for (int i = 0; i <= 60; ++i) {
      const double u = i / 60.0;
      pixels.push_back((1.0 - u) * a + u * b +
                       30.0 * std::sin(std::numbers::pi * u) * Vec2(0.2, 1.0));
      const auto p = raySphere(camera.rayThroughPixel(pixels.back()), Vec3::Zero(), 1.0 + h);
      ASSERT_TRUE(p.has_value());
      truth.push_back(*p);
    }
    EndConstraint known;
    known.height = h;
    const InferredCurve curve = inferCurve(pixels, CurveType::ShellProjection, std::nullopt,
                                           base.scene(camera), known, known, false, options);
    expectWithinOnePercent(curve, truth, base.diagonal,
                           "shell_projection_field_" + cameraName(camera));
  }
}

// Far beyond the fields' fine band (h = 0.8 > 16 voxels = 0.43): the march steps on the far
// level's lower bound, then on exact queries with probes ahead of the safe step. A line across
// the offset sphere's image out to 97 % of its silhouette (grazing rays at the ends), without the
// depth smoothing (which moves the steep ends off the offset sphere by up to 0.4 %): every
// sample's crossing on the offset sphere (analytic ray-sphere truth) within 0.1 % of the
// diagonal, on the base's fields (ShellScene::baseFields, as in the tool) and on the exact
// distance alike.
TEST(ShellInference, ShellProjectionFarBeyondTheBandIsOnTheOffsetSphere) {
  const Base base = sphereBase();
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 160});
  const scene::DistanceField field(sphere);
  ASSERT_GT(0.8, field.bandWidth());
  const double h = 0.8;
  const double rho = 1.0 + h;
  for (const view::Camera& camera : bothCameras()) {
    const Vec2 centre = camera.project(Vec3::Zero()).head<2>();
    const Vec2 a =
        camera.project(sphereSilhouette(camera, Vec3::Zero(), rho, std::numbers::pi + 0.1))
            .head<2>();
    const Vec2 b = camera.project(sphereSilhouette(camera, Vec3::Zero(), rho, 0.1)).head<2>();
    Polyline2 pixels;
    Polyline3 truth;
    for (int i = 0; i <= 80; ++i) {
      const double u = i / 80.0;
      pixels.push_back(centre + 0.97 * ((1.0 - u) * a + u * b - centre) +
                       25.0 * std::sin(std::numbers::pi * u) * Vec2(0.0, 1.0));
      const auto p = raySphere(camera.rayThroughPixel(pixels.back()), Vec3::Zero(), rho);
      ASSERT_TRUE(p.has_value());
      truth.push_back(*p);
    }
    EndConstraint known;
    known.height = h;
    InferenceOptions options;
    options.depthSmoothingIterations = 0;
    for (const bool onFields : {true, false}) {
      ShellScene scene = base.scene(camera);
      if (onFields) {
        scene.baseFields = {&field};
      }
      const InferredCurve curve = inferCurve(pixels, CurveType::ShellProjection, std::nullopt,
                                             scene, known, known, false, options);
      EXPECT_EQ(curve.detail.find("bridged"), std::string::npos) << curve.detail;
      const PointError e = compare(curve.points, truth);
      const std::string what = std::string("shell_projection_far_") +
                               (onFields ? "fields_" : "exact_") + cameraName(camera);
      EXPECT_LE(e.worst, 1e-3 * base.diagonal) << what << ": worst " << e.worst;
      std::printf("%-40s rms %.4f%%  worst %.4f%% of the diagonal  [%s]\n", what.c_str(),
                  100.0 * e.rms / base.diagonal, 100.0 * e.worst / base.diagonal,
                  curve.detail.c_str());
      for (const double height : curve.heights) {
        EXPECT_NEAR(height, h, 2e-3) << what;
      }
    }
  }
}

// Unknown ends far beyond the band: a stroke from one point of the silhouette of the sphere of
// radius 1.8 to another, bowed inwards. S_1 and S_n are the silhouette points and
// max(d_1, d_n) = 0.8 (analytic); found on the base's fields (the far level first, then exact
// queries where its bound allows a nearer point) as on the exact distance, the same curve both
// ways, on that sphere within 1 % RMS with its ends at the tangent points. (Its worst points,
// beside the ends, are 2.7-2.9 % off: rays that graze the offset sphere are ill-conditioned, the
// distance is flat along them; on both paths alike, and so before the march's probes.)
TEST(ShellInference, ShellProjectionFromTheFarSilhouetteTakesItsHeight) {
  const Base base = sphereBase();
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 160});
  const scene::DistanceField field(sphere);
  const double rho = 1.8;
  for (const view::Camera& camera : bothCameras()) {
    const Vec3 t1 = sphereSilhouette(camera, Vec3::Zero(), rho, std::numbers::pi + 0.4);
    const Vec3 t2 = sphereSilhouette(camera, Vec3::Zero(), rho, -0.3);
    const Vec2 a = camera.project(t1).head<2>();
    const Vec2 b = camera.project(t2).head<2>();
    const Vec2 inwards = (camera.project(Vec3::Zero()).head<2>() - 0.5 * (a + b)).normalized();
    Polyline2 pixels;
    Polyline3 truth;
    for (int i = 0; i <= 60; ++i) {
      const double u = i / 60.0;
      pixels.push_back((1.0 - u) * a + u * b + 40.0 * std::sin(std::numbers::pi * u) * inwards);
      if (i == 0 || i == 60) {
        truth.push_back(i == 0 ? t1 : t2);
        continue;
      }
      const auto p = raySphere(camera.rayThroughPixel(pixels.back()), Vec3::Zero(), rho);
      ASSERT_TRUE(p.has_value());
      truth.push_back(*p);
    }
    std::vector<InferredCurve> curves;
    for (const bool onFields : {true, false}) {
      ShellScene scene = base.scene(camera);
      if (onFields) {
        scene.baseFields = {&field};
      }
      const InferredCurve curve =
          inferCurve(pixels, CurveType::ShellProjection, std::nullopt, scene, {}, {}, false);
      const std::string what = std::string("shell_projection_far_ends_") +
                               (onFields ? "fields_" : "exact_") + cameraName(camera);
      EXPECT_NEAR(curve.height, rho - 1.0, 1e-3) << what;
      EXPECT_LE((curve.points.front() - t1).norm(), 0.01 * base.diagonal) << what;
      EXPECT_LE((curve.points.back() - t2).norm(), 0.01 * base.diagonal) << what;
      const PointError e = compare(curve.points, truth);
      EXPECT_LE(e.rms, 0.01 * base.diagonal) << what;
      std::printf("%-40s rms %.4f%%  worst %.4f%% of the diagonal  [%s]\n", what.c_str(),
                  100.0 * e.rms / base.diagonal, 100.0 * e.worst / base.diagonal,
                  curve.detail.c_str());
      curves.push_back(curve);
    }
    // The two paths find the same curve (the fields only skip queries, never decide a point).
    EXPECT_LE(compare(curves[0].points, curves[1].points).worst, 1e-3 * base.diagonal);
  }
}

// A horizontal arc around a cylinder limb at radius 0.5 + h from one silhouette generator to the
// other (the tangent points of the rays, analytic).
TEST(ShellInference, ShellProjectionAroundACylinder) {
  const Base base = cylinderBase();
  const double h = 0.12;
  const double radius = 0.5 + h;
  for (const view::Camera& camera : bothCameras()) {
    double centreAngle = 0.0;
    double half = std::numbers::pi / 2.0;
    if (camera.projection == view::Projection::Perspective) {
      centreAngle = std::atan2(camera.eye.z(), camera.eye.x());
      half = std::acos(radius / std::hypot(camera.eye.x(), camera.eye.z()));
    } else {
      centreAngle = std::atan2(-camera.forward().z(), -camera.forward().x());
    }
    Polyline3 truth;
    for (int i = 0; i <= 80; ++i) {
      const double a = centreAngle - half + 2.0 * half * i / 80.0;
      truth.push_back(Vec3(radius * std::cos(a), 0.2, radius * std::sin(a)));
    }
    const InferredCurve curve = inferCurve(project(camera, truth), CurveType::ShellProjection,
                                           std::nullopt, base.scene(camera), {}, {}, false);
    EXPECT_EQ(curve.type, CurveType::ShellProjection);
    EXPECT_NEAR(curve.height, h, 2e-3);
    expectWithinOnePercent(curve, truth, base.diagonal,
                           "shell_projection_cylinder_" + cameraName(camera));
  }
}

// The turning angle (degrees) of a polyline at its point k (0 < k < size - 1): the angle between
// the segments into and out of it.
double turningDegrees(const Polyline3& p, std::size_t k) {
  const Vec3 a = p[k] - p[k - 1];
  const Vec3 b = p[k + 1] - p[k];
  const double c = std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

// A shell projection whose middle runs off the offset surface: a stroke over the sphere (known
// end heights 0.1, so every sample's level is 0.1) that bulges out past the offset sphere's
// silhouette and comes back. The samples whose rays meet the offset sphere (analytic ray-sphere
// test) are projected onto it (within 1 % of the diagonal); the others are bridged. Near a
// grazing ray the offset surface's depth runs steeply away from the eye, so a bridge on the
// minimum-skew plane alone meets the projected part with a kink (the hook of
// docs/images/shell_layers_side.png); the Hermite bridge leaves it with its depth slope. The
// largest turning angle of the curve within 3 samples of each join must stay under 20 degrees,
// and the plane-only bridge must exceed that (measured: 6.3 / 5.7 degrees with the Hermite
// bridge, perspective / orthographic, 39.8 / 38.0 with the plane alone). 20 degrees is five
// times what the offset curve itself turns per sample next to the joins here (up to 3.6 degrees:
// its segments near a grazing ray are long, ~0.06, on a sphere of radius 1.1) and half the
// plane's kink.
TEST(ShellInference, ShellProjectionBridgeMeetsTheOffsetSurfaceWithoutAKink) {
  const Base base = sphereBase();
  const double h = 0.1;
  const double rho = 1.0 + h;
  constexpr double kBound = 20.0;
  for (const view::Camera& camera : bothCameras()) {
    const Vec2 centre = camera.project(Vec3::Zero()).head<2>();
    double silhouette = 0.0;  // the offset sphere's mean silhouette radius, px
    for (int k = 0; k < 16; ++k) {
      const Vec3 q = sphereSilhouette(camera, Vec3::Zero(), rho, 2.0 * std::numbers::pi * k / 16.0);
      silhouette += (camera.project(q).head<2>() - centre).norm() / 16.0;
    }
    Polyline2 pixels;
    constexpr int kSamples = 120;
    for (int i = 0; i < kSamples; ++i) {
      const double u = static_cast<double>(i) / (kSamples - 1);
      const double angle = -0.9 * std::numbers::pi + 0.5 * std::numbers::pi * u;
      const double r = silhouette * (0.7 + 0.5 * std::sin(std::numbers::pi * u));
      pixels.push_back(centre + r * Vec2(std::cos(angle), std::sin(angle)));
    }
    // The analytic on/off pattern: on at both ends, one run off in the middle.
    std::vector<std::optional<Vec3>> truth;
    for (const Vec2& pixel : pixels) {
      truth.push_back(raySphere(camera.rayThroughPixel(pixel), Vec3::Zero(), rho));
    }
    std::size_t p = 0;
    while (p + 1 < truth.size() && truth[p + 1]) {
      ++p;
    }
    std::size_t q = p + 1;
    while (q < truth.size() && !truth[q]) {
      ++q;
    }
    ASSERT_TRUE(truth.front() && truth.back()) << cameraName(camera);
    ASSERT_GT(q, p + 5) << cameraName(camera);
    ASSERT_LT(q + 5, truth.size()) << cameraName(camera);
    for (std::size_t k = q; k < truth.size(); ++k) {
      ASSERT_TRUE(truth[k]) << cameraName(camera) << ": one run off, sample " << k;
    }
    EndConstraint start;
    start.height = h;
    EndConstraint end;
    end.height = h;
    auto worstNearJoins = [&](const InferredCurve& curve) {
      double worst = 0.0;
      for (const std::size_t join : {p, q}) {
        for (std::size_t k = join - 3; k <= join + 3; ++k) {
          worst = std::max(worst, turningDegrees(curve.points, k));
        }
      }
      return worst;
    };
    InferenceOptions plane;
    plane.hermiteBridges = false;
    const InferredCurve planeCurve = inferCurve(pixels, CurveType::ShellProjection, std::nullopt,
                                                base.scene(camera), start, end, false, plane);
    for (const bool hermite : {true, false}) {
      const InferredCurve curve = hermite
                                      ? inferCurve(pixels, CurveType::ShellProjection, std::nullopt,
                                                   base.scene(camera), start, end, false)
                                      : planeCurve;
      EXPECT_EQ(curve.type, CurveType::ShellProjection) << curve.detail;
      ASSERT_EQ(curve.points.size(), pixels.size());
      // The projected samples lie on the offset sphere, away from the joins' smoothing.
      double worstProjected = 0.0;
      for (std::size_t k = 0; k < pixels.size(); ++k) {
        if (truth[k] && (k + 3 < p || k > q + 3)) {
          worstProjected = std::max(worstProjected, (curve.points[k] - *truth[k]).norm());
        }
      }
      EXPECT_LE(worstProjected, 0.01 * base.diagonal) << cameraName(camera);
      const double worst = worstNearJoins(curve);
      // Only the depth changes: every point is on its sample's ray (it projects onto the
      // stroke), and the Hermite bridge stays within half the plane bridge's length of the
      // plane bridge (bridgeSlopeLimit 2: end slopes of at most twice that length, and the
      // Hermite correction m0 h10(s) + m1 h11(s) is at most max(|m0|, |m1|) / 4, as
      // |h10| + |h11| = s (1 - s); measured: 0.49).
      double offRay = 0.0;
      double bulge = 0.0;
      double length = 0.0;
      for (std::size_t k = 0; k < pixels.size(); ++k) {
        offRay = std::max(offRay, (camera.project(curve.points[k]).head<2>() - pixels[k]).norm());
        bulge = std::max(bulge, (curve.points[k] - planeCurve.points[k]).norm());
        if (k >= p && k < q) {
          length += (planeCurve.points[k + 1] - planeCurve.points[k]).norm();
        }
      }
      EXPECT_LT(offRay, 1e-6) << cameraName(camera) << ": px off the stroke";
      EXPECT_LE(bulge, 0.5 * length) << cameraName(camera);
      std::printf("bridge %-8s %-12s bulge %.3f of the plane bridge's length %.3f\n",
                  hermite ? "hermite" : "plane", cameraName(camera).c_str(), bulge / length,
                  length);

      std::printf("bridge %-8s %-12s worst turning near the joins %.1f deg  [%s]\n",
                  hermite ? "hermite" : "plane", cameraName(camera).c_str(), worst,
                  curve.detail.c_str());
      ::testing::Test::RecordProperty(
          std::string("bridge_turning_") + (hermite ? "hermite_" : "plane_") + cameraName(camera),
          std::to_string(worst));
      if (hermite) {
        EXPECT_LT(worst, kBound) << cameraName(camera);
      } else {
        EXPECT_GT(worst, kBound) << cameraName(camera) << ": the plane bridge kinks";
      }
    }
  }
}

// ---- Tangent planes ----

// A straight line in the plane tangent to the offset sphere, the end heights known (anchors).
TEST(ShellInference, TangentLineOverTheSphere) {
  const Base base = sphereBase();
  const double h = 0.15;
  for (const view::Camera& camera : bothCameras()) {
    for (const double tilt : {0.0, 0.15}) {
      const Vec3 toEye = camera.projection == view::Projection::Perspective
                             ? Vec3(camera.eye.normalized())
                             : Vec3(-camera.forward());
      const Vec3 n0 = (toEye + tilt * camera.right()).normalized();
      const Vec3 along = n0.cross(camera.trueUp() + 0.4 * camera.right()).normalized();
      const Vec3 p = (1.0 + h) * n0;
      Polyline3 truth;
      for (int i = 0; i <= 60; ++i) {
        truth.push_back(p + (-0.55 + 1.1 * i / 60.0) * along);
      }
      EndConstraint start;
      start.height = h;
      EndConstraint end;
      end.height = h;
      const InferredCurve curve = inferCurve(project(camera, truth), CurveType::TangentPlane,
                                             std::nullopt, base.scene(camera), start, end, false);
      EXPECT_EQ(curve.type, CurveType::TangentPlane);
      EXPECT_NEAR(curve.height, h, 1e-9);
      expectWithinOnePercent(
          curve, truth, base.diagonal,
          "tangent_sphere_tilt" + std::to_string(tilt).substr(0, 4) + "_" + cameraName(camera));
    }
  }
}

TEST(ShellInference, TangentLineAlongACylinder) {
  const Base base = cylinderBase();
  const double h = 0.1;
  for (const view::Camera& camera : bothCameras()) {
    const Vec3 toEye(-camera.forward().x(), 0.0, -camera.forward().z());
    const Vec3 p = (0.5 + h) * toEye.normalized();
    Polyline3 truth;
    for (int i = 0; i <= 60; ++i) {
      truth.push_back(p + Vec3(0.0, -0.7 + 1.4 * i / 60.0, 0.0));
    }
    EndConstraint start;
    start.height = h;
    EndConstraint end;
    end.height = h;
    const InferredCurve curve = inferCurve(project(camera, truth), CurveType::TangentPlane,
                                           std::nullopt, base.scene(camera), start, end, false);
    EXPECT_EQ(curve.type, CurveType::TangentPlane);
    expectWithinOnePercent(curve, truth, base.diagonal, "tangent_cylinder_" + cameraName(camera));
  }
}

// Known end points: the minimum-skew view plane through both (the normal R - (R.D)D, computed
// here from its definition), or the least-foreshortened XYZ plane through one.
TEST(ShellInference, TangentPlaneWithKnownEndsFallsBackToTheirPlanes) {
  const Base base = sphereBase();
  for (const view::Camera& camera : bothCameras()) {
    const Vec3 a(-0.9, 0.6, 0.9);
    const Vec3 b(0.8, 0.9, 0.7);
    const Vec3 d = (b - a).normalized();
    const Vec3 r = camera.projection == view::Projection::Perspective
                       ? Vec3((a - camera.eye).normalized())
                       : camera.forward();
    const Vec3 normal = (r - r.dot(d) * d).normalized();
    const Vec3 bulge = normal.cross(d);
    Polyline3 truth;
    for (int i = 0; i <= 50; ++i) {
      const double u = i / 50.0;
      truth.push_back((1.0 - u) * a + u * b + 0.3 * std::sin(std::numbers::pi * u) * bulge);
    }
    EndConstraint start;
    start.point = a;
    EndConstraint end;
    end.point = b;
    const InferredCurve two = inferCurve(project(camera, truth), CurveType::TangentPlane,
                                         std::nullopt, base.scene(camera), start, end, false);
    EXPECT_EQ(two.type, CurveType::TangentPlane);
    expectWithinOnePercent(two, truth, base.diagonal, "tangent_two_known_" + cameraName(camera));

    // One known end: the camera looks mostly along -z, so the z plane through it.
    Polyline3 flat;
    for (int i = 0; i <= 50; ++i) {
      const double u = i / 50.0;
      flat.push_back(a + Vec3(1.2 * u, 0.4 * std::sin(std::numbers::pi * u), 0.0));
    }
    const InferredCurve one = inferCurve(project(camera, flat), CurveType::TangentPlane,
                                         std::nullopt, base.scene(camera), start, {}, false);
    expectWithinOnePercent(one, flat, base.diagonal, "tangent_one_known_" + cameraName(camera));
  }
}

// ---- Normal planes ----

TEST(ShellInference, NormalCurveLeavingTheSphere) {
  const Base base = sphereBase();
  for (const view::Camera& camera : bothCameras()) {
    const Vec3 toEye = -camera.forward();
    const Vec3 n1 = (toEye + 0.7 * camera.right() - 0.3 * camera.trueUp()).normalized();
    const Vec3 p1 = n1;  // on the unit sphere
    const Vec3 r = camera.projection == view::Projection::Perspective
                       ? Vec3((p1 - camera.eye).normalized())
                       : camera.forward();
    const Vec3 skewNormal = (r - r.dot(n1) * n1).normalized();
    const Vec3 side = skewNormal.cross(n1);
    Polyline3 straight;
    Polyline3 bent;
    for (int i = 0; i <= 50; ++i) {
      const double s = 0.8 * i / 50.0;
      straight.push_back(p1 + s * n1);
      bent.push_back(p1 + s * n1 + 0.5 * s * s * side);
    }
    for (const auto& [truth, name] :
         {std::pair{straight, std::string("straight")}, std::pair{bent, std::string("bent")}}) {
      const InferredCurve curve = inferCurve(project(camera, truth), CurveType::NormalPlane,
                                             std::nullopt, base.scene(camera), {}, {}, false);
      EXPECT_EQ(curve.type, CurveType::NormalPlane) << curve.detail;
      expectWithinOnePercent(curve, truth, base.diagonal,
                             "normal_" + name + "_" + cameraName(camera));
    }
  }
}

// Both ends on the sphere: a handle in the plane of the two attachments and their average
// normal (for a sphere, the great circle plane through them).
TEST(ShellInference, NormalHandleWithBothEndsOnTheSphere) {
  const Base base = sphereBase();
  for (const view::Camera& camera : bothCameras()) {
    const Vec3 a = -camera.forward();
    const Vec3 b = camera.right();
    const Vec3 w = camera.trueUp();
    const Vec3 p1 = (a + 0.5 * b + 0.8 * w).normalized();
    const Vec3 p2 = (a - 0.5 * b + 0.8 * w).normalized();
    const Vec3 e1 = p1;
    const Vec3 e2 = (p2 - p2.dot(e1) * e1).normalized();
    const double end = std::acos(p1.dot(p2));
    Polyline3 truth;
    for (int i = 0; i <= 60; ++i) {
      const double u = i / 60.0;
      const double radius = 1.0 + 0.35 * std::sin(std::numbers::pi * u);
      truth.push_back(radius * (std::cos(u * end) * e1 + std::sin(u * end) * e2));
    }
    const InferredCurve curve = inferCurve(project(camera, truth), CurveType::NormalPlane,
                                           std::nullopt, base.scene(camera), {}, {}, false);
    EXPECT_EQ(curve.type, CurveType::NormalPlane) << curve.detail;
    expectWithinOnePercent(curve, truth, base.diagonal, "normal_handle_" + cameraName(camera));
  }
}

// ---- Fitness ----

// Points on the view axis at given view depths.
InferredCurve atDepths(const view::Camera& camera, const std::vector<double>& depths) {
  InferredCurve curve;
  const Vec2 centre(camera.width / 2.0, camera.height / 2.0);
  for (std::size_t i = 0; i < depths.size(); ++i) {
    curve.points.push_back(
        camera.unproject(centre + Vec2(10.0 * static_cast<double>(i), 0.0), depths[i]));
  }
  return curve;
}

TEST(ShellFitness, DepthVariationAtItsThreshold) {
  const view::Camera camera = perspectiveCamera();
  // z_max = 10: a step of 3.9 is within ν = 0.4, of 4.1 is not.
  EXPECT_TRUE(isFit(atDepths(camera, {10.0, 9.5, 9.0, 5.1, 5.2}), camera));
  EXPECT_FALSE(isFit(atDepths(camera, {10.0, 9.5, 9.0, 4.9, 6.0}), camera));
  InferenceOptions loose;
  loose.depthVariation = 0.5;
  loose.depthRatio = 0.4;
  EXPECT_TRUE(isFit(atDepths(camera, {10.0, 9.5, 9.0, 4.9, 6.0}), camera, loose));
}

TEST(ShellFitness, DepthRatioAtItsThreshold) {
  const view::Camera camera = orthographicCamera();
  // Steps of at most 1 (0.1 of z_max): smooth; z_min / z_max = 0.51 passes μ = 0.5, 0.49 not.
  EXPECT_TRUE(isFit(atDepths(camera, {10, 9, 8, 7, 6, 5.1}), camera));
  EXPECT_FALSE(isFit(atDepths(camera, {10, 9, 8, 7, 6, 5, 4.9}), camera));
  // Behind the camera, or too few points: unfit.
  EXPECT_FALSE(isFit(atDepths(camera, {1.0, -0.5}), camera));
  EXPECT_FALSE(isFit(atDepths(camera, {3.0}), camera));
}

// A normal curve whose normal nearly points at the eye is overly foreshortened: replaced by the
// fittest planar curve, which is fit.
TEST(ShellFitness, ForeshortenedNormalCurveFallsBackToAFitPlanarCurve) {
  const Base base = sphereBase();
  const view::Camera camera = perspectiveCamera();
  // Near the sphere point facing the eye: its normal is a few degrees off the view ray.
  const Vec3 p1 = (camera.eye.normalized() + 0.05 * camera.right()).normalized();
  const Vec2 s1 = camera.project(p1).head<2>();
  Polyline2 pixels;
  for (int i = 0; i <= 40; ++i) {
    pixels.push_back(s1 + Vec2(12.0 * i, -3.0 * i));  // ends off the sphere
  }
  const InferredCurve curve =
      inferCurve(pixels, CurveType::NormalPlane, std::nullopt, base.scene(camera), {}, {}, false);
  EXPECT_EQ(curve.type, CurveType::PlanarFallback) << curve.detail;
  EXPECT_TRUE(curve.fellBack);
  EXPECT_TRUE(isFit(curve, camera));
  ASSERT_EQ(curve.points.size(), pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    EXPECT_LE((camera.project(curve.points[i]).head<2>() - pixels[i]).norm(), 1e-6);
  }
  EXPECT_EQ(curve.heights.size(), pixels.size());
}

// The space modifier with two known ends: the minimum-skew view plane through them.
TEST(ShellInference, ForcedPlanarThroughTwoKnownEnds) {
  const Base base = sphereBase();
  const view::Camera camera = perspectiveCamera();
  const Vec3 a(-1.2, 0.2, 0.8);
  const Vec3 b(1.1, -0.3, 0.6);
  const Vec3 d = (b - a).normalized();
  const Vec3 r = (a - camera.eye).normalized();
  const Vec3 bulge = (r - r.dot(d) * d).normalized().cross(d);
  Polyline3 truth;
  for (int i = 0; i <= 40; ++i) {
    const double u = i / 40.0;
    truth.push_back((1.0 - u) * a + u * b + 0.4 * std::sin(std::numbers::pi * u) * bulge);
  }
  EndConstraint start;
  start.point = a;
  EndConstraint end;
  end.point = b;
  const InferredCurve curve = inferCurve(project(camera, truth), CurveType::ShellProjection,
                                         std::nullopt, base.scene(camera), start, end, true);
  EXPECT_EQ(curve.type, CurveType::PlanarFallback);
  EXPECT_TRUE(curve.fellBack);
  expectWithinOnePercent(curve, truth, base.diagonal, "forced_planar_two_known");
  // Without known ends the space modifier still gives a planar reading.
  const InferredCurve free = inferCurve(project(camera, truth), CurveType::ShellProjection,
                                        std::nullopt, base.scene(camera), {}, {}, true);
  EXPECT_EQ(free.type, CurveType::PlanarFallback);
}

// ---- Bad input ----

TEST(ShellInference, BadInputIsAClearError) {
  const Base base = sphereBase();
  const view::Camera camera = perspectiveCamera();
  const ShellScene scene = base.scene(camera);
  const Polyline2 good{{600, 400}, {700, 420}, {800, 400}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(
      inferCurve({{600, 400}}, CurveType::ShellProjection, std::nullopt, scene, {}, {}, false),
      InputError);
  EXPECT_THROW(inferCurve({{600, 400}, {600, 400}}, CurveType::ShellProjection, std::nullopt, scene,
                          {}, {}, false),
               InputError);
  EXPECT_THROW(inferCurve({{600, 400}, {nan, 400}}, CurveType::ShellProjection, std::nullopt, scene,
                          {}, {}, false),
               InputError);
  EXPECT_THROW(inferCurve(good, CurveType::PlanarFallback, std::nullopt, scene, {}, {}, false),
               InputError);
  ShellScene empty = scene;
  empty.base = nullptr;
  EXPECT_THROW(inferCurve(good, CurveType::ShellProjection, std::nullopt, empty, {}, {}, false),
               InputError);
  const scene::RayScene nothing;
  empty.base = &nothing;
  EXPECT_THROW(inferCurve(good, CurveType::ShellProjection, std::nullopt, empty, {}, {}, false),
               InputError);
  EndConstraint badPoint;
  badPoint.point = Vec3(nan, 0, 0);
  EXPECT_THROW(
      inferCurve(good, CurveType::ShellProjection, std::nullopt, scene, badPoint, {}, false),
      InputError);
  EndConstraint badHeight;
  badHeight.height = -1.0;
  EXPECT_THROW(
      inferCurve(good, CurveType::ShellProjection, std::nullopt, scene, {}, badHeight, false),
      InputError);
  // A normal plane curve with both ends off the sphere.
  const Polyline2 off{{20, 20}, {60, 40}, {100, 20}};
  EXPECT_THROW(inferCurve(off, CurveType::NormalPlane, std::nullopt, scene, {}, {}, false),
               InputError);
  ShellScene badCamera = scene;
  badCamera.camera.eye = badCamera.camera.target;
  EXPECT_THROW(inferCurve(good, CurveType::ShellProjection, std::nullopt, badCamera, {}, {}, false),
               InputError);
  EXPECT_THROW(fittestPlanarCurve(good, Vec3(nan, 0, 0), std::nullopt, scene), InputError);
  // Every other type copes with a stroke off the sphere.
  for (const CurveType type :
       {CurveType::ShellContour, CurveType::ShellProjection, CurveType::TangentPlane}) {
    const InferredCurve curve = inferCurve(off, type, std::nullopt, scene, {}, {}, false);
    EXPECT_EQ(curve.points.size(), off.size());
    for (const Vec3& p : curve.points) {
      EXPECT_TRUE(p.allFinite());
    }
  }
}

}  // namespace
}  // namespace skein::tools::shell
