#include "skein/error.h"
#include "skein/mesh/primitives.h"
#include "skein/progress.h"
#include "skein/scene/distance_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

namespace skein::scene {
namespace {

TEST(DistanceField, ASpheresFieldIsTheDistanceToTheSphere) {
  // Ground truth: | |p| - r |, up to the tessellation (a 96-gon is within 0.06 % of r) and the
  // trilinear sampling error of about a voxel.
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 96});
  const DistanceField field(sphere, {0.02, 0.3});
  EXPECT_EQ(field.voxelSize(), 0.02);
  EXPECT_EQ(field.bandWidth(), 0.3);
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> radius(0.75, 1.25);
  for (int i = 0; i < 200; ++i) {
    const Vec3 dir = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const double r = radius(rng);
    const Vec3 p = r * dir;
    EXPECT_NEAR(field.distance(p), std::abs(r - 1.0), 0.02) << p.transpose();
    EXPECT_TRUE(field.inBand(p));
    if (std::abs(r - 1.0) > 0.05) {
      const Vec3 g = field.gradient(p);
      EXPECT_GT(g.normalized().dot(r > 1 ? dir : Vec3(-dir)), 0.95);  // points away from it
    }
  }
  EXPECT_EQ(field.distance({0, 0, 3}), 0.3);  // beyond the band: the band width
  EXPECT_FALSE(field.inBand({0, 0, 3}));
  EXPECT_GT(field.activeVoxels(), 1000U);
  EXPECT_GT(field.memoryBytes(), 0U);
}

TEST(DistanceField, GradientsAreCentralDifferencesOfTheLookupsOverOneVoxel) {
  // The stencil gradient against its definition: six distance lookups at p +- one voxel. Points
  // everywhere: inside and outside the sphere, at leaf borders (any cell), across the band's edge
  // (clamped values), and beyond it (a zero gradient); both levels.
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 48});
  const DistanceField field(
      sphere, {.voxelSize = 0.05, .bandWidth = 0.3, .farVoxelSize = 0.2, .farBandWidth = 1.2});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(-1.6, 1.6);
  // The central differences of a lookup at p over step h.
  const auto differences = [](const auto& lookup, const Vec3& p, double h) {
    Vec3 out;
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = h;
      out[k] = (lookup(p + e) - lookup(p - e)) / (2.0 * h);
    }
    return out;
  };
  const auto fine = [&field](const Vec3& q) { return field.distance(q); };
  const auto coarse = [&field](const Vec3& q) { return field.farDistance(q); };
  int nonZero = 0;
  int farNonZero = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 p(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 g = field.gradient(p);
    EXPECT_LT((g - differences(fine, p, field.voxelSize())).norm(), 1e-4) << p.transpose();
    nonZero += g.norm() > 0.5 ? 1 : 0;
    const Vec3 farG = field.farGradient(p);
    EXPECT_LT((farG - differences(coarse, p, field.farVoxelSize())).norm(), 1e-4) << p.transpose();
    farNonZero += farG.norm() > 0.5 ? 1 : 0;
  }
  EXPECT_GT(nonZero, 600);  // the test met the band (not only constant background)
  EXPECT_GT(farNonZero, 3000);
  EXPECT_EQ(field.gradient({0, 0, 3}), Vec3::Zero());
}

TEST(DistanceField, DefaultsFollowTheMeshSize) {
  const mesh::TriangleMesh box = mesh::box({Vec3(2, 2, 2), Vec3::Zero(), 1});
  const DistanceField field(box);
  EXPECT_NEAR(field.voxelSize(), std::sqrt(12.0) / 128.0, 1e-12);
  EXPECT_NEAR(field.bandWidth(), 16 * field.voxelSize(), 1e-12);
  EXPECT_NEAR(field.distance({0, 0, 1.1}), 0.1, field.voxelSize());
}

TEST(DistanceField, AbsurdResolutionsAreRefusedBeforeAllocating) {
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 16});
  EXPECT_THROW(DistanceField(sphere, {1e-5, 0.5}), InputError);
  EXPECT_THROW(DistanceField(sphere, {std::nan(""), 0.0}), InputError);
  EXPECT_THROW(DistanceField(sphere, {-1.0, 0.0}), InputError);
}

}  // namespace
}  // namespace skein::scene

namespace skein::scene {
namespace {

// A build reports how far it has got, from 0 to 1 and never back, while it runs (watched from
// another thread), and the field it builds is the one built without a progress.
TEST(DistanceFieldProgress, RisesToOneWhileTheBuildRunsAndChangesNothingInTheField) {
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 256});
  Progress progress;
  std::vector<double> seen;
  std::atomic<bool> done{false};
  std::thread watcher([&] {
    while (!done.load()) {
      seen.push_back(progress.fraction());
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  const DistanceField field(sphere, {}, &progress);
  done = true;
  watcher.join();
  EXPECT_EQ(progress.fraction(), 1.0);
  ASSERT_GE(seen.size(), 2U);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  // Some report strictly between the start and the end: the build was seen part-way.
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [](double f) { return f > 0.0 && f < 1.0; }));
  const DistanceField plain(sphere);
  for (const Vec3& p : {Vec3(0.9, 0.1, 0.0), Vec3(0.0, 1.2, 0.3), Vec3(2.0, 2.0, 2.0)}) {
    EXPECT_EQ(field.distance(p), plain.distance(p)) << p.transpose();
    EXPECT_EQ(field.farDistance(p), plain.farDistance(p)) << p.transpose();
  }
}

// A cancelled build stops with Cancelled: at once when cancelled before it starts, and soon when
// cancelled while it runs.
TEST(DistanceFieldProgress, ACancelledBuildThrowsCancelled) {
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 512});
  Progress before;
  before.cancel();
  EXPECT_THROW(DistanceField(sphere, {}, &before), Cancelled);
  Progress during;
  std::thread canceller([&] {
    while (during.fraction() == 0.0) {
      std::this_thread::yield();
    }
    during.cancel();
  });
  EXPECT_THROW(DistanceField(sphere, {}, &during), Cancelled);
  canceller.join();
  EXPECT_LT(during.fraction(), 1.0);
}

}  // namespace
}  // namespace skein::scene
