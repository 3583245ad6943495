#pragma once
// The quantiles the benchmarks report.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace skein::bench {

// The value at fraction q (0..1) of the sorted values (nearest rank); 0 for none.
inline double quantile(std::vector<double> values, double q) {
  if (values.empty()) {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

}  // namespace skein::bench
