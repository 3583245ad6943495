#pragma once
// Drying ink (ILoveSketch): a wet curve can still be refined by more strokes until a lapse of
// time after its last stroke, 2 x the time between its last two strokes, finalizes it. Times are
// session milliseconds (events' at_ms); nothing here reads a clock.

#include <optional>
#include <vector>

namespace skein::tools::ink {

struct DryingOptions {
  double lapseFactor = 2.0;       // the paper: dry after 2 x the time between the last two strokes
  double firstLapseMs = 1500.0;   // after a curve's first stroke, when there is no rhythm yet
  double minimumLapseMs = 400.0;  // never dry sooner than this after a stroke
  std::optional<double> fixedTimeoutMs;  // instead of the rhythm: always this lapse
  // Added to the lapse after a curve's first stroke, whatever rule gives it: 0 by default; the
  // ink service sets the automatic paper rotation's pause here while the rotation applies to the
  // curve, so that the first stroke is still wet when the paper has turned (see ink_service.h).
  double firstStrokeHoldMs = 0.0;
};

// When a stroke of a wet curve began and ended, session ms.
struct StrokeSpan {
  double startMs = 0.0;
  double endMs = 0.0;
  bool operator==(const StrokeSpan&) const = default;
};

// When the curve made of these strokes (oldest first, at least one) dries: the last stroke's end
// plus lapseFactor x the time between the starts of the last two strokes (the drawing rhythm),
// or plus firstLapseMs after a single stroke, and never less than minimumLapseMs; a fixed timeout
// replaces the rhythm when set. A single stroke's lapse also gains firstStrokeHoldMs.
double dryAtMs(const std::vector<StrokeSpan>& strokes, const DryingOptions& options = {});

// How wet the curve is at `nowMs`: 1 when its last stroke has just ended, falling linearly to 0
// when it dries (0 afterwards). A time before the last stroke's end counts as just ended.
// `nowMs` absent (an event without a time, long after) gives 0.
double wetness(const std::vector<StrokeSpan>& strokes, std::optional<double> nowMs,
               const DryingOptions& options = {});

}  // namespace skein::tools::ink
