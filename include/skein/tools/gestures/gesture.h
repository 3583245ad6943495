#pragma once
// A recognized pen gesture (ILoveSketch's gesture set): its kind, the data the action needs, and
// what the recognizer saw. Positions are viewport pixels, x right and y down (view::Camera).

#include "skein/types.h"

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace skein::tools::gestures {

// The gesture set; None is a design stroke (anything that is not a gesture).
enum class GestureKind {
  None,
  Tap,                   // period: commits an action
  ScratchOut,            // deletes or trims what it covers
  RollClockwise,         // redo (clockwise as seen on screen)
  RollCounterClockwise,  // undo
  Lasso,                 // small lasso: selects a curve and a point on it
  Span,                  // after a lasso: picks the plane of two axes it crosses
  Flick,                 // after a lasso: picks an extrusion direction
};

// The stable snake_case name of a kind ("none", "tap", "scratch_out", "roll_clockwise",
// "roll_counter_clockwise", "lasso", "span", "flick"), as the corpus and the model write it.
std::string_view gestureKindName(GestureKind kind);

// The kind named `name` (as gestureKindName writes it), or nothing for an unknown name.
std::optional<GestureKind> gestureKindFromName(std::string_view name);

// Tap: where the pen came down (mean of the samples).
struct TapData {
  Vec2 position = Vec2::Zero();
};

// Scratch-out: how much was scratched (cusps) and where.
struct ScratchOutData {
  int cusps = 0;                  // sharp reversals of direction
  std::vector<Vec2> cuspPoints;   // where they are, in stroke order
  Vec2 boundsMin = Vec2::Zero();  // bounding box of the stroke
  Vec2 boundsMax = Vec2::Zero();
  double extent = 0.0;            // bounding-box diagonal, px
  double pathLength = 0.0;        // length of the stroke, px
  Vec2 axisStart = Vec2::Zero();  // the covered segment: the stroke's extent along its
  Vec2 axisEnd = Vec2::Zero();    // principal axis (the direction it advanced or swung in)
  std::vector<Vec2> region;       // the scratched region: the stroke's convex hull
};

// Roll: the curl's centre and size, and its signed turning (positive = clockwise on screen).
struct RollData {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  double turningDeg = 0.0;
};

// Small lasso: the closed loop, its area centroid and mean radius.
struct LassoData {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  std::vector<Vec2> polygon;  // closed implicitly (last point joins the first)
};

// Span: the stroke's two end points, in drawing order.
struct SpanData {
  Vec2 start = Vec2::Zero();
  Vec2 end = Vec2::Zero();
};

// Flick: where it started, its unit direction (first to last sample) and its length.
struct FlickData {
  Vec2 start = Vec2::Zero();
  Vec2 direction = Vec2::UnitX();
  double length = 0.0;
  double durationMs = 0.0;
};

// What the recognizer measured on the stroke (for the reason string, the model and tuning).
struct StrokeFeatures {
  int samples = 0;             // samples kept after thinning to a minimum spacing
  double extent = 0.0;         // bounding-box diagonal, px
  double pathLength = 0.0;     // px
  double durationMs = 0.0;     // last time minus first time
  double turningDeg = 0.0;     // signed turning without the ends; positive = clockwise on screen
  int cusps = 0;               // sharp reversals (turn over a short window >= cuspMinAngleDeg)
  double straightness = 0.0;   // chord / path length (smoothed, ends trimmed); 1 when straight
  double endSpeedRatio = 0.0;  // speed over the last part of the duration / mean speed
  bool selfCrossing = false;   // the loop analysis found a self-intersection
  double loopGapRatio = 0.0;   // loop closure gap / loop diameter (0 when it crosses itself)
  double loopTailRatio = 0.0;  // length outside the loop / loop diameter
  double endGapRatio = 0.0;    // |last - first sample| / extent
  double loopSolidity = 0.0;   // loop polygon area / its convex hull area
};

// The result of recognizeGesture: a kind, its data (monostate for None), and why.
struct Gesture {
  GestureKind kind = GestureKind::None;
  std::variant<std::monostate, TapData, ScratchOutData, RollData, LassoData, SpanData, FlickData>
      data;
  std::string reason;  // human-readable: what was seen and which rule decided
  StrokeFeatures features;

  // The data as T, or nullptr when the gesture carries another kind of data.
  template <typename T>
  const T* dataAs() const {
    return std::get_if<T>(&data);
  }
};

}  // namespace skein::tools::gestures
