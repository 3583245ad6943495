// Similarity alignment of equally sampled 2D polylines (similarity_fit.h): a known rotation,
// scale and translation is recovered exactly; residuals of a non-similar pair are computed by
// hand; reflections are not fitted; bad input throws.

#include "skein/error.h"
#include "skein/geometry/similarity_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::geometry {
namespace {

TEST(SimilarityFit, RecoversAKnownTransform) {
  const Polyline2 source = {Vec2(0, 0), Vec2(1, 0), Vec2(2, 1), Vec2(0.5, 3)};
  const double angle = 0.4;
  const double scale = 1.7;
  const Vec2 shift(5, -2);
  Polyline2 target;
  for (const Vec2& p : source) {
    const Vec2 r(std::cos(angle) * p.x() - std::sin(angle) * p.y(),
                 std::sin(angle) * p.x() + std::cos(angle) * p.y());
    target.push_back(scale * r + shift);
  }
  const SimilarityFit fit = fitSimilarity(source, target);
  EXPECT_NEAR(fit.transform.angle, angle, 1e-12);
  EXPECT_NEAR(fit.transform.scale, scale, 1e-12);
  EXPECT_NEAR((fit.transform.translation - shift).norm(), 0.0, 1e-12);
  EXPECT_NEAR(fit.meanResidual, 0.0, 1e-12);
  EXPECT_NEAR(
      (fit.transform.apply(Vec2(1, 1)) -
       (scale * Vec2(std::cos(angle) - std::sin(angle), std::sin(angle) + std::cos(angle)) + shift))
          .norm(),
      0.0, 1e-12);
}

TEST(SimilarityFit, ResidualOfANonSimilarPair) {
  // Source: (-1,0), (1,0), (0,0); target: (-1,0), (1,0), (0,1). Centroids (0,0) and (0,1/3).
  // Centred target: (-1,-1/3), (1,-1/3), (0,2/3); dot = 2, cross = 0 -> angle 0, scale 2/2 = 1.
  // Residuals: |(-1,0) - (-1,-1/3)| = 1/3, 1/3, and |(0,0) - (0,2/3)| = 2/3: mean 4/9.
  const SimilarityFit fit =
      fitSimilarity({Vec2(-1, 0), Vec2(1, 0), Vec2(0, 0)}, {Vec2(-1, 0), Vec2(1, 0), Vec2(0, 1)});
  EXPECT_NEAR(fit.transform.angle, 0.0, 1e-12);
  EXPECT_NEAR(fit.transform.scale, 1.0, 1e-12);
  EXPECT_NEAR(fit.meanResidual, 4.0 / 9.0, 1e-12);
  EXPECT_NEAR(fit.rmsResidual, std::sqrt((1.0 / 9 + 1.0 / 9 + 4.0 / 9) / 3.0), 1e-12);
}

TEST(SimilarityFit, DoesNotReflect) {
  // A mirror image: the best rotation + scale of a reflected L leaves a residual.
  const Polyline2 source = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1)};
  const Polyline2 mirrored = {Vec2(0, 0), Vec2(2, 0), Vec2(2, -1)};
  EXPECT_GT(fitSimilarity(source, mirrored).meanResidual, 0.1);
}

TEST(SimilarityFit, OnePointTranslatesAndBadInputThrows) {
  const SimilarityFit one = fitSimilarity({Vec2(1, 2)}, {Vec2(4, 6)});
  EXPECT_EQ(one.transform.scale, 1.0);
  EXPECT_EQ(one.transform.angle, 0.0);
  EXPECT_NEAR((one.transform.translation - Vec2(3, 4)).norm(), 0.0, 1e-12);
  EXPECT_THROW(fitSimilarity({}, {}), InputError);
  EXPECT_THROW(fitSimilarity({Vec2(0, 0)}, {Vec2(0, 0), Vec2(1, 1)}), InputError);
  EXPECT_THROW(fitSimilarity({Vec2(0, std::nan(""))}, {Vec2(0, 0)}), InputError);
}

}  // namespace
}  // namespace skein::geometry
