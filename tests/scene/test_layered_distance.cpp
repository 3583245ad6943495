#include "skein/mesh/primitives.h"
#include "skein/scene/distance_field.h"
#include "skein/scene/layered_distance.h"
#include "skein/scene/ray_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace skein::scene {
namespace {

// Ground truth: the distance to a sphere of radius r about c is | |p - c| - r | (a 96-gon is
// within 0.06 % of r).
double sphereDistance(const Vec3& p, const Vec3& c, double r) {
  return std::abs((p - c).norm() - r);
}

TEST(DistanceField, TheFarLevelIsTheDistanceBeyondTheBand) {
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 96});
  DistanceFieldOptions options;
  options.voxelSize = 0.02;
  options.bandWidth = 0.2;
  options.farVoxelSize = 0.1;
  options.farBandWidth = 1.5;
  const DistanceField field(sphere, options);
  EXPECT_EQ(field.farVoxelSize(), 0.1);
  EXPECT_EQ(field.farBandWidth(), 1.5);
  EXPECT_EQ(field.farProxyCell(), 0.02);  // min(voxel, farVoxel / 4)
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> radius(1.25, 2.4);
  for (int i = 0; i < 200; ++i) {
    const Vec3 dir = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const double r = radius(rng);
    const Vec3 p = r * dir;
    EXPECT_FALSE(field.inBand(p));
    // Trilinear on coarse voxels: the error of a distance of curvature 1 / d is about
    // 3 farVoxel^2 / (8 d), under 0.01 here; and it is one voxel of float rounding more.
    EXPECT_NEAR(field.farDistance(p), r - 1.0, 0.01) << p.transpose();
    EXPECT_GT(field.farGradient(p).normalized().dot(dir), 0.99);
  }
  EXPECT_EQ(field.farDistance({0, 0, 3}), 1.5);  // beyond the far band: its width
  // Off, the far level is the fine band.
  options.farBandWidth = 0.1;
  const DistanceField fineOnly(sphere, options);
  EXPECT_EQ(fineOnly.farBandWidth(), fineOnly.bandWidth());
  EXPECT_EQ(fineOnly.farProxyCell(), 0.0);
  EXPECT_EQ(fineOnly.farDistance({0, 0, 1.5}), 0.2);
  EXPECT_LT(fineOnly.memoryBytes(), field.memoryBytes());
}

TEST(LayeredDistance, FineThenFarThenExactAgreeWithTwoSpheres) {
  // Two unit spheres 3 apart; fine bands of 0.2, far bands of 1.0 (p beyond both at |p| > 3).
  const Vec3 c0(-1.5, 0, 0);
  const Vec3 c1(1.5, 0, 0);
  RayScene rays;
  std::vector<std::unique_ptr<DistanceField>> owned;
  DistanceFieldOptions options;
  options.voxelSize = 0.02;
  options.bandWidth = 0.2;
  options.farVoxelSize = 0.08;
  options.farBandWidth = 1.0;
  for (const Vec3& c : {c0, c1}) {
    auto m = std::make_shared<mesh::TriangleMesh>(mesh::sphere({1.0, c, 96}));
    rays.add(m);
    owned.push_back(std::make_unique<DistanceField>(*m, options));
  }
  const std::vector<const DistanceField*> fields{owned[0].get(), owned[1].get()};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-5.0, 5.0);
  int far = 0;
  int exact = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 p(coord(rng), coord(rng), coord(rng));
    const double truth = std::min(sphereDistance(p, c0, 1.0), sphereDistance(p, c1, 1.0));
    const double d = layeredDistance(fields, &rays, p);
    // Fine: about a voxel; far: 3 farVoxel^2 / (8 d) with d >= 0.2 (0.012); exact: tessellation.
    EXPECT_NEAR(d, truth, truth < 0.2 ? 0.02 : 0.015) << p.transpose();
    far += truth >= 0.2 && truth < 1.0 ? 1 : 0;
    exact += truth >= 1.0 ? 1 : 0;
    if (truth > 0.3) {
      const Vec3 c = sphereDistance(p, c0, 1.0) < sphereDistance(p, c1, 1.0) ? c0 : c1;
      const Vec3 away = ((p - c).norm() > 1.0 ? 1.0 : -1.0) * (p - c).normalized();
      EXPECT_GT(layeredGradient(fields, &rays, p).dot(away), 0.98) << p.transpose();
    }
    // The fused query answers the same two values, with and without the exact scene.
    for (const RayScene* scene :
         {static_cast<const RayScene*>(&rays), static_cast<const RayScene*>(nullptr)}) {
      const DistanceAndGradient both = layeredDistanceAndGradient(fields, scene, p);
      EXPECT_EQ(both.distance, layeredDistance(fields, scene, p)) << p.transpose();
      EXPECT_EQ(both.gradient, layeredGradient(fields, scene, p)) << p.transpose();
      // An exact query's closest point comes along: on a sphere, at p - distance * gradient.
      EXPECT_EQ(both.closest.has_value(), scene != nullptr && truth >= 1.0) << p.transpose();
      if (both.closest) {
        const double onSphere = std::min(sphereDistance(*both.closest, c0, 1.0),
                                         sphereDistance(*both.closest, c1, 1.0));
        EXPECT_LT(onSphere, 1e-3) << p.transpose();
        EXPECT_LT((p - both.distance * both.gradient - *both.closest).norm(), 1e-9);
        // The distance from a nearby point to it bounds that point's distance (the reach guess).
        const Vec3 q = p + Vec3(0.05, -0.03, 0.02);
        EXPECT_GE((q - *both.closest).norm(), layeredDistance(fields, scene, q) - 1e-9);
      }
      // A guessed reach (right, or far too small) changes nothing but the search.
      for (const double reach : {1.5 * truth + 0.01, 1e-3}) {
        const DistanceAndGradient guessed = layeredDistanceAndGradient(fields, scene, p, reach);
        EXPECT_EQ(guessed.distance, both.distance) << p.transpose() << " " << reach;
        EXPECT_EQ(guessed.gradient, both.gradient) << p.transpose() << " " << reach;
      }
    }
  }
  EXPECT_GT(far, 20);  // each level was exercised
  EXPECT_GT(exact, 20);
  // Without an exact scene, beyond every far band the smallest band is a lower bound.
  EXPECT_EQ(layeredDistance(fields, nullptr, {0, 0, 4.5}), 1.0);
  EXPECT_EQ(layeredDistance({}, nullptr, {0, 0, 0}), std::numeric_limits<double>::max());
}

}  // namespace
}  // namespace skein::scene
