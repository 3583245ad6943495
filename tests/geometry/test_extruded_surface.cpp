// Extruded surfaces: ray hits against analytic cylinders and prisms, crossings of curves with
// planes and extruded surfaces against analytic intersections, ray triangulation, axes.

#include "curve_test_util.h"
#include "skein/error.h"
#include "skein/geometry/extruded_surface.h"
#include "skein/geometry/principal_axis.h"
#include "skein/geometry/ray_triangulation.h"
#include "skein/geometry/surface_crossings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::geometry {
namespace {

// The unit circle about the y axis (x^2 + z^2 = 1), n points, as a closed-ish polyline over
// the angle range [a0, a1].
Polyline3 circleXZ(int n, double a0 = 0.0, double a1 = 2.0 * std::numbers::pi) {
  Polyline3 out;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    out.emplace_back(std::cos(a), 0.3, std::sin(a));
  }
  return out;
}

TEST(ExtrudedSurface, RayHitsTheCylinderNearestTheOrigin) {
  const ExtrudedSurface cylinder = ExtrudedSurface::fromCurve(circleXZ(2001), Vec3(0, 2, 0));
  EXPECT_NEAR(cylinder.direction.norm(), 1.0, 1e-15);
  // From (0, 0.5, 5) towards -z: enters at z = 1.
  const Ray ray{{0.0, 0.5, 5.0}, {0.0, 0.0, -1.0}};
  const auto hit = intersect(ray, cylinder);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.0, 1e-5);
  EXPECT_NEAR(hit->point.z(), 1.0, 1e-5);
  EXPECT_NEAR(hit->height, 0.2, 1e-9);  // 0.5 above the generator at y = 0.3
  // An oblique ray: analytic entry of the line (x0 + t dx, z0 + t dz) into the unit circle.
  const Vec3 d = Vec3(-0.6, 0.3, -0.74).normalized();
  const Ray oblique{{2.0, 0.0, 2.5}, d};
  const double dx = d.x();
  const double dz = d.z();
  const double a = dx * dx + dz * dz;
  const double b = 2.0 * (2.0 * dx + 2.5 * dz);
  const double c = 4.0 + 6.25 - 1.0;
  const double t = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  const auto h2 = intersect(oblique, cylinder);
  ASSERT_TRUE(h2);
  EXPECT_NEAR(h2->t, t, 1e-5);
}

TEST(ExtrudedSurface, RaysThatMissParallelOrBehind) {
  const ExtrudedSurface cylinder = ExtrudedSurface::fromCurve(circleXZ(200), Vec3::UnitY());
  EXPECT_FALSE(intersect(Ray{{0.0, 0.0, 0.0}, Vec3::UnitY()}, cylinder));   // along the axis
  EXPECT_FALSE(intersect(Ray{{0.0, 0.0, 5.0}, Vec3::UnitZ()}, cylinder));   // behind
  EXPECT_FALSE(intersect(Ray{{3.0, 0.0, 5.0}, -Vec3::UnitZ()}, cylinder));  // beside
  // From inside: the far wall.
  const auto inside = intersect(Ray{{0.0, 0.0, 0.0}, Vec3::UnitX()}, cylinder);
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->t, 1.0, 1e-3);
}

TEST(ExtrudedSurface, ValidationNamesTheProblem) {
  EXPECT_THROW(ExtrudedSurface::fromCurve({Vec3::Zero()}, Vec3::UnitY()), InputError);
  EXPECT_THROW(ExtrudedSurface::fromCurve(circleXZ(10), Vec3::Zero()), InputError);
  // A generator along the direction has no width.
  try {
    ExtrudedSurface::fromCurve({Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(0, 3, 0)}, Vec3::UnitY());
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parallel"), std::string::npos);
  }
  Polyline3 bad = circleXZ(10);
  bad[4].x() = std::nan("");
  EXPECT_THROW(ExtrudedSurface::fromCurve(bad, Vec3::UnitY()), InputError);
}

TEST(SurfaceCrossings, HelixCrossesPlanesWhereItsHeightSaysSo) {
  // Helix (cos t, t / (2 pi), sin t), t in [0, 6 pi]: crosses y = 0.25 + k at t = 2 pi (0.25+k).
  Polyline3 helix;
  for (int i = 0; i <= 3000; ++i) {
    const double t = 6.0 * std::numbers::pi * i / 3000.0;
    helix.emplace_back(std::cos(t), t / (2.0 * std::numbers::pi), std::sin(t));
  }
  const Plane plane = Plane::fromPointNormal({0.0, 0.25, 0.0}, Vec3::UnitY());
  const auto hits = crossings({helix}, plane);
  ASSERT_EQ(hits.size(), 1U);
  EXPECT_NEAR(hits[0].point.y(), 0.25, 1e-12);
  EXPECT_NEAR(hits[0].point.x(), std::cos(0.5 * std::numbers::pi), 1e-5);
  // The plane x = 0 (normal x): crossed at t = pi/2 + k pi, 6 times in [0, 6 pi].
  const auto xs =
      crossings({helix, {Vec3(5, 5, 5)}}, Plane::fromPointNormal(Vec3::Zero(), Vec3::UnitX()));
  ASSERT_EQ(xs.size(), 6U);
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const double t = 0.5 * std::numbers::pi + static_cast<double>(k) * std::numbers::pi;
    EXPECT_NEAR(xs[k].point.y(), t / (2.0 * std::numbers::pi), 1e-6);
    EXPECT_EQ(xs[k].curve, 0);
  }
  // A vertex exactly on the plane counts once.
  const auto v = crossings({{Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)}},
                           Plane::fromPointNormal(Vec3::Zero(), Vec3::UnitX()));
  ASSERT_EQ(v.size(), 1U);
  EXPECT_NEAR(v[0].point.norm(), 0.0, 1e-15);
}

TEST(SurfaceCrossings, LinesThroughACylinderCrossTwice) {
  const ExtrudedSurface cylinder = ExtrudedSurface::fromCurve(circleXZ(4001), Vec3::UnitY());
  // A line from (-2, 1, 0.5) to (2, -1, 0.5): meets x^2 + z^2 = 1 at x = +-sqrt(0.75).
  Polyline3 line;
  for (int i = 0; i <= 40; ++i) {
    const double u = i / 40.0;
    line.emplace_back(-2.0 + 4.0 * u, 1.0 - 2.0 * u, 0.5);
  }
  const auto hits = crossings({line}, cylinder);
  ASSERT_EQ(hits.size(), 2U);
  EXPECT_NEAR(hits[0].point.x(), -std::sqrt(0.75), 1e-6);
  EXPECT_NEAR(hits[1].point.x(), std::sqrt(0.75), 1e-6);
  EXPECT_NEAR(hits[0].point.y(), 1.0 - 2.0 * (hits[0].point.x() + 2.0) / 4.0, 1e-12);
  // A line outside misses.
  EXPECT_TRUE(crossings({{Vec3(-2, 0, 3), Vec3(2, 0, 3)}}, cylinder).empty());
}

TEST(RayTriangulation, MeetingAndSkewRays) {
  const Vec3 x(0.3, -0.2, 1.5);
  const Ray a{{0, 0, 0}, x.normalized()};
  const Ray b{{2, 1, 0}, (x - Vec3(2, 1, 0)).normalized()};
  const auto r = closestPoints(a, b);
  ASSERT_TRUE(r);
  EXPECT_LT((r->midpoint - x).norm(), 1e-12);
  EXPECT_NEAR(r->ta, x.norm(), 1e-12);
  EXPECT_LT(r->gap, 1e-12);
  // Skew: x axis and the line y = 1 along z: closest points (0,0,0) and (0,1,0).
  const auto s = closestPoints({{-1, 0, 0}, Vec3::UnitX()}, {{0, 1, -3}, Vec3::UnitZ()});
  ASSERT_TRUE(s);
  EXPECT_LT((s->midpoint - Vec3(0, 0.5, 0)).norm(), 1e-12);
  EXPECT_NEAR(s->gap, 1.0, 1e-12);
  EXPECT_NEAR(s->sinAngle, 1.0, 1e-12);
  EXPECT_FALSE(closestPoints({{0, 0, 0}, Vec3::UnitX()}, {{0, 1, 0}, -Vec3::UnitX()}));
}

TEST(PrincipalAxis, NamesAndNearest) {
  EXPECT_EQ(axisFromName("y"), Axis::Y);
  EXPECT_EQ(axisName(Axis::Z), "z");
  EXPECT_EQ(axisVector(Axis::X), Vec3::UnitX());
  EXPECT_THROW(axisFromName("w"), InputError);
  EXPECT_EQ(nearestAxis(Vec3(0.2, -0.9, 0.3)), Axis::Y);
  EXPECT_EQ(nearestAxis(Vec3(1, 1, 1)), Axis::X);
}

}  // namespace
}  // namespace skein::geometry
