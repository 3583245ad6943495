#include "skein/progress.h"

#include <algorithm>

namespace skein {

void Progress::set(double fraction) {
  const double f = std::clamp(fraction, 0.0, 1.0);  // NaN: std::clamp keeps it; checked below
  if (!(f >= 0.0)) {
    return;
  }
  double seen = fraction_.load(std::memory_order_relaxed);
  while (f > seen && !fraction_.compare_exchange_weak(seen, f, std::memory_order_relaxed)) {
  }
}

}  // namespace skein
