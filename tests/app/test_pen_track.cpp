// The pen's pressure and tilt by server time (app/pen_track.h): a core event gets the sample of
// its own time, and a mouse's (pressure 1, no tilt) when there is none.
#include "app/pen_track.h"

#include <gtest/gtest.h>

namespace skein::app {
namespace {

PenSample pressed(double pressure) {
  return {pressure, 0.0, 0.0};
}

TEST(PenTrack, AnEventGetsThePressureOfItsOwnTimeOrOne) {
  PenTrack track;
  EXPECT_EQ(track.at(100.0).pressure, 1.0);  // nothing recorded: a mouse
  track.add(100.0, pressed(0.2));
  track.add(108.0, pressed(0.5));
  track.add(108.0, pressed(0.6));  // two raw events at one time (motion and press): the last
  track.add(116.0, pressed(1.7));  // clamped
  track.add(90.0, pressed(0.9));   // older than the last: ignored
  EXPECT_EQ(track.size(), 4U);
  EXPECT_EQ(track.at(100.0).pressure, 0.2);
  EXPECT_EQ(track.at(108.0).pressure, 0.6);
  EXPECT_EQ(track.at(116.0).pressure, 1.0);
  EXPECT_EQ(track.at(-0.5).pressure, 1.0);
  // Between two samples, or after them: no raw event of that time (another device, a mouse).
  EXPECT_EQ(track.at(104.0).pressure, 1.0);
  EXPECT_EQ(track.at(200.0).pressure, 1.0);
  track.add(120.0, pressed(-0.3));
  EXPECT_EQ(track.at(120.0).pressure, 0.0);
}

TEST(PenTrack, TiltComesWithItsSampleClampedAndIsZeroWithout) {
  PenTrack track;
  track.add(10.0, {0.5, 0.25, -0.75});
  track.add(18.0, {0.5, 1.5, -2.0});  // clamped to [-1, 1]
  EXPECT_EQ(track.at(10.0), (PenSample{0.5, 0.25, -0.75}));
  EXPECT_EQ(track.at(18.0), (PenSample{0.5, 1.0, -1.0}));
  EXPECT_EQ(track.at(14.0), PenSample{});  // a mouse between: upright
  EXPECT_EQ(PenSample{}.tiltX, 0.0);
  EXPECT_EQ(PenSample{}.tiltY, 0.0);
}

TEST(PenTrack, KeepsTheLastFourThousandSamples) {
  PenTrack track;
  for (int i = 0; i < 5000; ++i) {
    track.add(i, pressed(0.5));
  }
  EXPECT_EQ(track.size(), 4096U);
  EXPECT_EQ(track.at(4999.0).pressure, 0.5);
  EXPECT_EQ(track.at(5000.0 - 4096.0).pressure, 0.5);
  EXPECT_EQ(track.at(5000.0 - 4097.0).pressure, 1.0);  // forgotten
}

}  // namespace
}  // namespace skein::app
