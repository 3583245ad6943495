#include "skein/mesh/primitives.h"
#include "skein/scene/silhouette.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skein::scene {
namespace {

TEST(Silhouette, ASphereSeenOrthographicallyOutlinesItsGreatCircle) {
  // Orthographic view along -z: the contour lies near the circle x^2 + y^2 = 1, z = 0.
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 64});
  view::Camera camera = view::Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  camera.projection = view::Projection::Orthographic;
  const std::vector<Polyline3> contours = occludingContours(sphere, camera);
  ASSERT_FALSE(contours.empty());
  std::size_t points = 0;
  for (const Polyline3& line : contours) {
    for (const Vec3& p : line) {
      ++points;
      EXPECT_NEAR(std::hypot(p.x(), p.y()), 1.0, 0.01);
      EXPECT_NEAR(p.z(), 0.0, 0.1);  // within a ring's height of the equator
    }
  }
  EXPECT_GE(points, 64U);  // the whole way round
  // Deterministic.
  EXPECT_EQ(occludingContours(sphere, camera), contours);
}

TEST(Silhouette, PerspectiveContoursOfASphereAreItsTangentCone) {
  // Seen from distance d, the contour is the circle where the tangent cone touches: z = 1/d,
  // radius sqrt(1 - 1/d^2).
  const double d = 3.0;
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 96});
  const view::Camera camera = view::Camera::lookAt({0, 0, d}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  const std::vector<Polyline3> contours = occludingContours(sphere, camera);
  ASSERT_FALSE(contours.empty());
  for (const Polyline3& line : contours) {
    for (const Vec3& p : line) {
      EXPECT_NEAR(p.z(), 1.0 / d, 0.06);
      EXPECT_NEAR(std::hypot(p.x(), p.y()), std::sqrt(1 - 1 / (d * d)), 0.02);
    }
  }
}

TEST(Silhouette, AnOpenPlaneIsOutlinedByItsBoundary) {
  const mesh::TriangleMesh square = mesh::plane({2.0, Vec3::Zero(), Vec3::UnitY(), 4});
  const view::Camera camera =
      view::Camera::lookAt({0.3, 4, 0.2}, {0, 0, 0}, {0, 0, -1}, 40, 640, 480);
  const std::vector<Polyline3> contours = occludingContours(square, camera);
  ASSERT_EQ(contours.size(), 1U);  // one closed loop round the square
  EXPECT_EQ(contours[0].front(), contours[0].back());
  EXPECT_EQ(contours[0].size(), 17U);  // 16 boundary edges
  for (const Vec3& p : contours[0]) {
    EXPECT_NEAR(std::max(std::abs(p.x()), std::abs(p.z())), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace skein::scene
