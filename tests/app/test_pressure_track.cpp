// The pen's pressure by server time (app/pressure_track.h): a core event gets the pressure of
// the raw sample of its own time, and 1 (a mouse) when there is none.
#include "app/pressure_track.h"

#include <gtest/gtest.h>

namespace skein::app {
namespace {

TEST(PressureTrack, AnEventGetsThePressureOfItsOwnTimeOrOne) {
  PressureTrack track;
  EXPECT_EQ(track.at(100.0), 1.0);  // nothing recorded: a mouse
  track.add(100.0, 0.2);
  track.add(108.0, 0.5);
  track.add(108.0, 0.6);  // two raw events at one time (motion and press): the last
  track.add(116.0, 1.7);  // clamped
  track.add(90.0, 0.9);   // older than the last: ignored
  EXPECT_EQ(track.size(), 4U);
  EXPECT_EQ(track.at(100.0), 0.2);
  EXPECT_EQ(track.at(108.0), 0.6);
  EXPECT_EQ(track.at(116.0), 1.0);
  EXPECT_EQ(track.at(-0.5), 1.0);
  // Between two samples, or after them: no raw event of that time (another device, a mouse).
  EXPECT_EQ(track.at(104.0), 1.0);
  EXPECT_EQ(track.at(200.0), 1.0);
  track.add(120.0, -0.3);
  EXPECT_EQ(track.at(120.0), 0.0);
}

TEST(PressureTrack, KeepsTheLastFourThousandSamples) {
  PressureTrack track;
  for (int i = 0; i < 5000; ++i) {
    track.add(i, 0.5);
  }
  EXPECT_EQ(track.size(), 4096U);
  EXPECT_EQ(track.at(4999.0), 0.5);
  EXPECT_EQ(track.at(5000.0 - 4096.0), 0.5);
  EXPECT_EQ(track.at(5000.0 - 4097.0), 1.0);  // forgotten
}

}  // namespace
}  // namespace skein::app
