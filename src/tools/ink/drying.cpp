#include "skein/tools/ink/drying.h"

#include <algorithm>
#include <stdexcept>

namespace skein::tools::ink {

double dryAtMs(const std::vector<StrokeSpan>& strokes, const DryingOptions& options) {
  if (strokes.empty()) {
    throw std::logic_error("dryAtMs: a wet curve has at least one stroke");
  }
  const StrokeSpan& last = strokes.back();
  double lapse = options.firstLapseMs;
  if (options.fixedTimeoutMs) {
    lapse = *options.fixedTimeoutMs;
  } else if (strokes.size() >= 2) {
    lapse = options.lapseFactor * (last.startMs - strokes[strokes.size() - 2].startMs);
  }
  lapse = std::max(lapse, options.minimumLapseMs);
  if (strokes.size() == 1) {
    lapse += options.firstStrokeHoldMs;
  }
  return last.endMs + lapse;
}

double wetness(const std::vector<StrokeSpan>& strokes, std::optional<double> nowMs,
               const DryingOptions& options) {
  if (strokes.empty() || !nowMs) {
    return 0.0;
  }
  const double end = strokes.back().endMs;
  const double dry = dryAtMs(strokes, options);
  if (*nowMs <= end) {
    return 1.0;
  }
  return std::clamp((dry - *nowMs) / (dry - end), 0.0, 1.0);
}

}  // namespace skein::tools::ink
