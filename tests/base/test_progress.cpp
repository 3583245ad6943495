#include "skein/progress.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>
#include <vector>

namespace skein {
namespace {

TEST(Progress, NeverGoesBackAndStaysWithinZeroAndOne) {
  Progress p;
  EXPECT_EQ(p.fraction(), 0.0);
  p.set(0.4);
  EXPECT_EQ(p.fraction(), 0.4);
  p.set(0.2);  // a late report of an earlier stage
  EXPECT_EQ(p.fraction(), 0.4);
  p.set(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(p.fraction(), 0.4);
  p.set(7.0);
  EXPECT_EQ(p.fraction(), 1.0);
  EXPECT_FALSE(p.cancelled());
  p.cancel();
  EXPECT_TRUE(p.cancelled());
}

// Reports from several threads at once keep the largest.
TEST(Progress, ConcurrentReportsKeepTheLargest) {
  Progress p;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&p, t] {
      for (int i = 0; i <= 1000; ++i) {
        p.set((i * 4 + t) / 4003.0);
      }
    });
  }
  for (std::thread& t : threads) {
    t.join();
  }
  EXPECT_EQ(p.fraction(), (1000 * 4 + 3) / 4003.0);
}

}  // namespace
}  // namespace skein
