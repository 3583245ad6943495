#pragma once
// The 2D gesture recognizer: a pure, deterministic function from a plain stroke (and what the
// phrase allows) to a gesture or None. No session, no document; see docs/gestures.md.

#include "skein/document/stroke.h"
#include "skein/tools/gestures/gesture.h"

namespace skein::tools::gestures {

// What the interaction phrase allows, and how big the viewport is.
struct GestureContext {
  // Span and flick are recognized only right after a lasso (selection-and-action phrase).
  bool afterLasso = false;
  // Viewport size in pixels. Thresholds are in pixels of a 1000-pixel-high (1600x1000) viewport
  // and scale with min(width, height) / 1000, clamped to [0.25, 4]; a non-positive size means 1.
  Vec2 viewportSize = Vec2(1600.0, 1000.0);
};

// Thresholds. Lengths are reference pixels (see GestureContext::viewportSize), times in ms.
struct GestureOptions {
  // Tap (period): a press that barely moves and is short.
  double tapMaxExtent = 12.0;       // bounding-box diagonal, px
  double tapMaxDurationMs = 350.0;  // longer is a press-and-hold, not a tap

  // Cusps: a cusp is a point where the direction over `cuspWindowFraction` x extent of arc before
  // it and after it differs by at least cuspMinAngleDeg, the two stretches of arc leaving out
  // cuspGapFraction x that much on either side of the point (where sparse samples cut the
  // reversal short with a chord); and the turn is sharp: the stretches right next to the point
  // differ by at least cuspMinSharpDeg (a smooth bend, such as a small loop, turns less there).
  double cuspMinAngleDeg = 135.0;
  double cuspWindowFraction = 0.18;  // of the stroke's extent (bounding-box diagonal)
  double cuspGapFraction = 0.5;      // of the window
  double cuspMinSharpDeg = 90.0;

  // Scratch-out: several sharp reversals in a compact region.
  int scratchMinCusps = 3;           // fewer is a design stroke with a corner or two
  double scratchMaxExtent = 520.0;   // px
  double scratchMinPathRatio = 1.8;  // path length / extent

  // Lasso and roll are loops: not straight (chord / path length, ends trimmed, at most this).
  double loopMaxStraightness = 0.6;

  // Small lasso: a closed, roughly convex loop turning once.
  double lassoMaxExtent = 280.0;      // px; larger closed loops are design strokes (ellipses)
  double lassoMinTurningDeg = 280.0;  // |signed turning| in [min, max]
  double lassoMaxTurningDeg = 460.0;
  double lassoMaxGapRatio = 0.3;  // end-to-start gap / loop diameter, when it does not cross
  // When it crosses itself: the length outside the loop / loop diameter at most this, or its
  // ends at most lassoMaxEndGapRatio x extent apart.
  double lassoMaxTailRatio = 0.5;
  double lassoMaxEndGapRatio = 0.2;
  double lassoMinSolidity = 0.75;  // loop area / convex hull area

  // Roll: a small curl turning about once in one direction that does not close like a lasso.
  double rollMaxExtent = 220.0;      // px
  double rollMinTurningDeg = 270.0;  // |signed turning| in [min, max]
  double rollMaxTurningDeg = 540.0;
  double rollMaxAbsTurningRatio = 3.0;  // total |turning| / |signed turning|: curls, not scribbles

  // Span and flick (only after a lasso): short and nearly straight. Straightness is measured on
  // the smoothed stroke without its first and last 8 % of length (where the hooks are).
  double straightMinRatio = 0.92;      // chord / path length
  double straightMaxDeviation = 0.08;  // largest distance from the chord / chord length
  double spanMinLength = 20.0;         // chord, px
  double spanMaxLength = 300.0;        // chord, px; longer straight strokes are design lines
  double flickMinLength = 15.0;        // chord, px
  double flickMaxLength = 300.0;       // chord, px
  // A flick ends in motion: the speed over the last `flickEndWindow` of the duration (at least the
  // last interval) is at least flickMinEndSpeedRatio x the mean speed (a span, drawn to a stop,
  // slows down at its end). A last interval that moved less than flickCutLastRatio x the one
  // before it is left out (the release cut it short); a last interval at rest is kept.
  double flickEndWindow = 0.2;
  double flickCutLastRatio = 0.85;
  double flickMinEndSpeedRatio = 0.85;
  double flickMaxDurationMs = 400.0;  // slower is a span

  // Below this path length (and not a tap) nothing is recognized.
  double minGestureLength = 6.0;  // px
};

// Recognizes the gesture a plain stroke makes, or None (a design stroke), with the reason.
// Pure and deterministic. Any input is accepted and nothing throws: an empty stroke is None, a
// stroke whose samples are all at one place (one point included) is a Tap if it is short enough,
// and a stroke with a non-finite coordinate or time (Stroke::validate rejects those upstream) is
// None. Times are used only through differences; they need not start at 0.
Gesture recognizeGesture(const document::Stroke& stroke, const GestureContext& context,
                         const GestureOptions& options = {});

}  // namespace skein::tools::gestures
