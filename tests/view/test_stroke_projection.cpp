// Strokes projected onto orthographic planes and extruded surfaces: known curves on the surface,
// projected by the camera, come back.

#include "methods3d_test_util.h"
#include "skein/error.h"
#include "skein/view/stroke_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace skein::view {
namespace {

using namespace testing;

TEST(StrokeProjection, CurvesOnOrthographicPlanesComeBack) {
  for (const Camera& camera :
       {perspectiveFrom({3.0, 2.5, 4.0}), orthographicFrom({-2.0, 3.0, 4.0})}) {
    for (const geometry::Axis axis : {geometry::Axis::X, geometry::Axis::Y, geometry::Axis::Z}) {
      SCOPED_TRACE(geometry::axisName(axis));
      const Vec3 point(0.2, -0.1, 0.3);
      const int k = static_cast<int>(axis);
      // An S-curve in the plane through point orthogonal to the axis.
      const Curve3 curve = [&](double u) {
        Vec3 p = point;
        p[(k + 1) % 3] += -0.6 + 1.2 * u;
        p[(k + 2) % 3] += 0.3 * std::sin(2.0 * std::numbers::pi * u);
        return p;
      };
      const Polyline3 out =
          projectStroke(camera, strokeOf(camera, curve, 150), orthographicPlane(point, axis));
      ASSERT_EQ(out.size(), 150U);
      const Polyline3 truth = sample3(curve, 150);
      for (std::size_t i = 0; i < out.size(); ++i) {
        EXPECT_LT((out[i] - truth[i]).norm(), 1e-9);
      }
    }
  }
}

TEST(StrokeProjection, CurvesOnExtrudedSurfacesComeBack) {
  // Generator: a quarter-circle-ish arc in the plane y = 0; a curve on the surface rises along
  // the direction. Orthographic (y) and oblique directions, perspective and orthographic views.
  const Curve3 generatorCurve = [](double u) {
    const double a = (20.0 + 120.0 * u) * std::numbers::pi / 180.0;
    return Vec3(std::cos(a), 0.0, std::sin(a));
  };
  const Polyline3 generator = sample3(generatorCurve, 4001);
  for (const Vec3& direction : {Vec3(0, 1, 0), Vec3(0.4, 1.0, -0.3)}) {
    const geometry::ExtrudedSurface surface =
        geometry::ExtrudedSurface::fromCurve(generator, direction);
    const Curve3 onSurface = [&](double u) {
      return Vec3(generatorCurve(0.1 + 0.8 * u) +
                  (0.8 * u - 0.3 + 0.2 * std::sin(5 * u)) * surface.direction);
    };
    for (const Camera& camera :
         {perspectiveFrom({0.5, 1.5, 5.0}), orthographicFrom({1.0, 2.0, 5.0})}) {
      const Polyline3 out = projectStroke(camera, strokeOf(camera, onSurface, 120), surface);
      EXPECT_LT(errorTo(out, onSurface).max, 1e-4) << direction.transpose();
    }
  }
}

TEST(StrokeProjection, MissesNameTheSample) {
  const Camera camera = perspectiveFrom({0.0, 0.0, 5.0});
  // The plane z = 6 is behind the camera for every sample.
  const geometry::Plane behind = geometry::Plane::fromPointNormal({0, 0, 6}, Vec3::UnitZ());
  geometry::Polyline2 stroke{{600, 400}, {700, 420}, {800, 440}};
  try {
    projectStroke(camera, stroke, behind);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stroke sample 0"), std::string::npos) << e.what();
  }
  // A plane through the eye seen edge-on (y = 0): the stroke's rays along it are parallel. The
  // stroke at the image's middle row lies in it; the first sample above the row misses it.
  const geometry::Plane edgeOn = geometry::Plane::fromPointNormal(Vec3::Zero(), Vec3::UnitY());
  try {
    projectStroke(camera, {{500, 400}, {600, 400}}, edgeOn);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stroke sample 0"), std::string::npos) << e.what();
  }
  // An extruded surface beside the stroke: sample 2 leaves it.
  const geometry::ExtrudedSurface strip =
      geometry::ExtrudedSurface::fromCurve({Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0)}, Vec3::UnitY());
  const geometry::Polyline2 leaving{camera.project({0.0, 0.0, 0.0}).head<2>(),
                                    camera.project({0.4, 0.1, 0.0}).head<2>(),
                                    camera.project({0.9, 0.1, 0.0}).head<2>()};
  try {
    projectStroke(camera, leaving, strip);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stroke sample 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(projectStroke(camera, {{1.0, 2.0}}, behind), InputError);
  EXPECT_THROW(projectStroke(camera, {{1.0, 2.0}, {std::nan(""), 1.0}}, behind), InputError);
}

TEST(StrokeProjection, FittedStrokes) {
  const Camera camera = perspectiveFrom({3.0, 2.5, 4.0});
  const Curve3 curve = [](double u) { return Vec3(-0.5 + u, 0.3 * u * u, 0.0); };
  const geometry::BSpline2 spline =
      geometry::clampedUniformBSpline<2>(1, strokeOf(camera, curve, 300));
  const Polyline3 out =
      projectStroke(camera, spline, orthographicPlane(Vec3::Zero(), geometry::Axis::Z), 50);
  ASSERT_EQ(out.size(), 50U);
  EXPECT_LT(errorTo(out, curve).max, 1e-4);
}

}  // namespace
}  // namespace skein::view
