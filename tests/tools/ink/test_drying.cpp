#include "skein/tools/ink/drying.h"

#include <gtest/gtest.h>

namespace skein::tools::ink {
namespace {

TEST(Drying, ACurveDriesAfterTwiceTheTimeBetweenItsLastTwoStrokes) {
  // Strokes starting at 0 and 700 ms (rhythm 700 ms); the second ends at 1000 ms.
  const std::vector<StrokeSpan> strokes = {{0, 300}, {700, 1000}};
  EXPECT_DOUBLE_EQ(dryAtMs(strokes), 1000 + 2 * 700);
  EXPECT_DOUBLE_EQ(wetness(strokes, 1000.0), 1.0);
  EXPECT_DOUBLE_EQ(wetness(strokes, 1700.0), 0.5);  // half way through the 1400 ms lapse
  EXPECT_DOUBLE_EQ(wetness(strokes, 2400.0), 0.0);
  EXPECT_DOUBLE_EQ(wetness(strokes, 5000.0), 0.0);
  EXPECT_DOUBLE_EQ(wetness(strokes, 900.0), 1.0);         // still drawing
  EXPECT_DOUBLE_EQ(wetness(strokes, std::nullopt), 0.0);  // no time: long after
}

TEST(Drying, OneStrokeUsesTheFirstLapseAndAFixedTimeoutReplacesTheRhythm) {
  const std::vector<StrokeSpan> one = {{100, 400}};
  EXPECT_DOUBLE_EQ(dryAtMs(one), 400 + 1500);
  DryingOptions fixed;
  fixed.fixedTimeoutMs = 800.0;
  const std::vector<StrokeSpan> three = {{0, 100}, {200, 300}, {5000, 5100}};
  EXPECT_DOUBLE_EQ(dryAtMs(three, fixed), 5100 + 800);
  EXPECT_DOUBLE_EQ(dryAtMs(three), 5100 + 2 * 4800);
  // Two strokes in quick succession still leave the minimum lapse.
  const std::vector<StrokeSpan> quick = {{0, 50}, {60, 120}};
  EXPECT_DOUBLE_EQ(dryAtMs(quick), 120 + 400);
  EXPECT_THROW(dryAtMs({}), std::logic_error);
}

TEST(Drying, TheFirstStrokeHoldLengthensOnlyASingleStrokesLapse) {
  // The automatic rotation's hold (3 s) comes on top of the first lapse, with a fixed timeout
  // too, and not once a second stroke has set the rhythm.
  DryingOptions held;
  held.firstStrokeHoldMs = 3000.0;
  const std::vector<StrokeSpan> one = {{100, 400}};
  EXPECT_DOUBLE_EQ(dryAtMs(one, held), 400 + 1500 + 3000);
  EXPECT_DOUBLE_EQ(wetness(one, 400.0 + 4500.0 / 2, held), 0.5);
  const std::vector<StrokeSpan> two = {{0, 300}, {700, 1000}};
  EXPECT_DOUBLE_EQ(dryAtMs(two, held), 1000 + 2 * 700);
  held.fixedTimeoutMs = 800.0;
  EXPECT_DOUBLE_EQ(dryAtMs(one, held), 400 + 800 + 3000);
  EXPECT_DOUBLE_EQ(dryAtMs(two, held), 1000 + 800);
}

}  // namespace
}  // namespace skein::tools::ink
