#include "skein/geometry/slab_clip.h"
#include "skein/types.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace skein::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SlabClip, ALineThroughTheUnitCubeEntersAndLeavesWhereItsFacesAre) {
  // From (-1, 0.5, 0.5) along +x: in the cube [0, 1]^3 for t in [1, 2].
  const auto along =
      clipLineToBox<3>(Vec3(-1, 0.5, 0.5), Vec3(1, 0, 0), Vec3::Zero(), Vec3::Ones(), -kInf, kInf);
  ASSERT_TRUE(along.has_value());
  EXPECT_DOUBLE_EQ(along->first, 1.0);
  EXPECT_DOUBLE_EQ(along->second, 2.0);
  // The diagonal from the origin: the cube's far corner at t = sqrt(3); from t = 0 when the
  // interval is [0, ...] (a ray starting inside).
  const Vec3 d = Vec3::Ones().normalized();
  const auto diagonal =
      clipLineToBox<3>(Vec3(0.5, 0.5, 0.5), d, Vec3::Zero(), Vec3::Ones(), 0.0, kInf);
  ASSERT_TRUE(diagonal.has_value());
  EXPECT_DOUBLE_EQ(diagonal->first, 0.0);
  EXPECT_NEAR(diagonal->second, 0.5 * std::sqrt(3.0), 1e-12);
  // The interval asked for bounds the answer: [0, 1.5] of the first line keeps [1, 1.5].
  const auto cut =
      clipLineToBox<3>(Vec3(-1, 0.5, 0.5), Vec3(1, 0, 0), Vec3::Zero(), Vec3::Ones(), 0.0, 1.5);
  ASSERT_TRUE(cut.has_value());
  EXPECT_DOUBLE_EQ(cut->second, 1.5);
}

TEST(SlabClip, MissesAndParallelLines) {
  // Parallel to x, above the cube: none; on its top face (closed box): all of the x extent.
  EXPECT_FALSE(
      clipLineToBox<3>(Vec3(-1, 2, 0.5), Vec3(1, 0, 0), Vec3::Zero(), Vec3::Ones(), -kInf, kInf));
  const auto face =
      clipLineToBox<3>(Vec3(-1, 1, 0.5), Vec3(1, 0, 0), Vec3::Zero(), Vec3::Ones(), -kInf, kInf);
  ASSERT_TRUE(face.has_value());
  EXPECT_DOUBLE_EQ(face->first, 1.0);
  // Past a corner: x in [0, 1] for t in [1, 2], y in [0, 1] for t in [2.5, 3.5]: none.
  EXPECT_FALSE(
      clipLineToBox<2>(Vec2(-1, -2.5), Vec2(1, 1), Vec2::Zero(), Vec2::Ones(), -kInf, kInf));
  // The box behind the interval asked for: none.
  EXPECT_FALSE(
      clipLineToBox<3>(Vec3(-1, 0.5, 0.5), Vec3(1, 0, 0), Vec3::Zero(), Vec3::Ones(), 2.5, kInf));
}

}  // namespace
}  // namespace skein::geometry
