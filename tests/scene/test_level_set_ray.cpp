#include "skein/error.h"
#include "skein/mesh/primitives.h"
#include "skein/scene/level_set_ray.h"
#include "skein/scene/ray_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace skein::scene {
namespace {

// Ground truth: a ray along x at height y0 through the offset surface |p| = r + h of a sphere of
// radius r crosses it at x = ±sqrt((r + h)^2 - y0^2), entering first.
TEST(LevelSetRay, CrossesTheOffsetOfAnAnalyticSphere) {
  const double r = 1.0;
  const double h = 0.25;
  const double y0 = 0.5;
  const DistanceFunction d = [r](const Vec3& p) { return std::abs(p.norm() - r); };
  const geometry::Ray ray{{-3.0, y0, 0.0}, Vec3::UnitX()};
  const auto crossings = levelCrossings(ray, 6.0, h, d);
  // The ray also crosses the inner offset |p| = r - h twice (y0 < r - h).
  ASSERT_EQ(crossings.size(), 4U);
  const double xo = std::sqrt((r + h) * (r + h) - y0 * y0);
  const double xi = std::sqrt((r - h) * (r - h) - y0 * y0);
  EXPECT_NEAR(crossings[0].point.x(), -xo, 1e-5);
  EXPECT_TRUE(crossings[0].entering);
  EXPECT_NEAR(crossings[1].point.x(), -xi, 1e-5);
  EXPECT_FALSE(crossings[1].entering);
  EXPECT_NEAR(crossings[2].point.x(), xi, 1e-5);
  EXPECT_TRUE(crossings[2].entering);
  EXPECT_NEAR(crossings[3].point.x(), xo, 1e-5);
  EXPECT_FALSE(crossings[3].entering);
  EXPECT_NEAR(crossings[0].t, 3.0 - xo, 1e-5);
}

TEST(LevelSetRay, MissesWhenTheRayPassesAboveTheLevel) {
  const DistanceFunction d = [](const Vec3& p) { return std::abs(p.norm() - 1.0); };
  const geometry::Ray ray{{-3.0, 1.3, 0.0}, Vec3::UnitX()};
  EXPECT_TRUE(levelCrossings(ray, 6.0, 0.25, d).empty());
  EXPECT_EQ(levelCrossings({{-3.0, 1.2, 0.0}, Vec3::UnitX()}, 6.0, 0.25, d).size(), 2U);
}

TEST(LevelSetRay, SceneDistanceMatchesTheMesh) {
  RayScene scene;
  scene.add(std::make_shared<mesh::TriangleMesh>(mesh::sphere({1.0, Vec3::Zero(), 96})));
  const DistanceFunction d = sceneDistance(scene);
  const geometry::Ray ray{{-3.0, 0.0, 0.0}, Vec3::UnitX()};
  const auto crossings = levelCrossings(ray, 6.0, 0.2, d);
  ASSERT_EQ(crossings.size(), 4U);  // the outer offset |p| = 1.2 and the inner one, |p| = 0.8
  EXPECT_NEAR(crossings[0].point.x(), -1.2, 2e-3);  // a 96-gon is within 0.06 % of r
  EXPECT_NEAR(crossings[1].point.x(), -0.8, 2e-3);
  EXPECT_NEAR(crossings[2].point.x(), 0.8, 2e-3);
  EXPECT_NEAR(crossings[3].point.x(), 1.2, 2e-3);
}

TEST(LevelSetRay, FieldDistanceMatchesTheMesh) {
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 96});
  const DistanceField field(sphere, {0.02, 0.5});
  const DistanceFunction d = fieldDistance({&field});
  const auto crossings = levelCrossings({{-3.0, 0.3, 0.0}, Vec3::UnitX()}, 6.0, 0.2, d);
  ASSERT_GE(crossings.size(), 2U);
  const double x = std::sqrt(1.2 * 1.2 - 0.09);
  EXPECT_NEAR(crossings.front().point.x(), -x, 0.03);
  EXPECT_NEAR(crossings.back().point.x(), x, 0.03);
}

// Ground truth |p| - 1 for a unit sphere: inside the band the field decides, beyond it the exact
// distance (within maxDistance), and beyond maxDistance a lower bound stands in.
TEST(LevelSetRay, BandedDistanceFallsBackToTheExactDistanceBeyondTheBand) {
  auto sphere = std::make_shared<mesh::TriangleMesh>(mesh::sphere({1.0, Vec3::Zero(), 96}));
  const DistanceField field(*sphere, {0.02, 0.3});
  RayScene scene;
  scene.add(sphere);
  const std::vector<const DistanceField*> fields{&field};
  const Vec3 near(1.1, 0.0, 0.0);  // 0.1 out: in the band
  const Vec3 far(0.0, 2.0, 0.0);   // 1.0 out: beyond it
  EXPECT_NEAR(bandedDistance(fields, &scene, near), 0.1, 0.01);
  EXPECT_NEAR(bandedDistance(fields, &scene, far), 1.0, 2e-3);
  EXPECT_NEAR(bandedDistanceFunction(fields, &scene)(far), 1.0, 2e-3);
  // Without the exact scene, the band only tells that the point is beyond it.
  EXPECT_LT(bandedDistance(fields, nullptr, far), 1.0);
  EXPECT_GT(bandedDistance(fields, nullptr, far), 0.29);
  // Searched within 0.5: 0.5 stands in (never more than the truth); within 2: exact.
  EXPECT_DOUBLE_EQ(bandedDistance(fields, &scene, far, 0.5), 0.5);
  EXPECT_NEAR(bandedDistance(fields, &scene, far, 2.0), 1.0, 2e-3);
  // A search radius inside the band needs no exact query: the band is a lower bound.
  EXPECT_NEAR(bandedDistance(fields, &scene, far, 0.2), 0.3, 1e-9);
  // Nothing at all: +max.
  EXPECT_EQ(bandedDistance({}, nullptr, far), std::numeric_limits<double>::max());
}

TEST(LevelSetRay, RejectsBadInput) {
  const DistanceFunction d = [](const Vec3& p) { return p.norm(); };
  EXPECT_THROW(levelCrossings({}, std::nan(""), 0.1, d), InputError);
  EXPECT_THROW(levelCrossings({}, 1.0, -0.1, d), InputError);
  EXPECT_THROW(levelCrossings({Vec3::Constant(std::nan("")), Vec3::UnitX()}, 1.0, 0.1, d),
               InputError);
}

}  // namespace
}  // namespace skein::scene
