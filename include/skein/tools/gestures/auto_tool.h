#pragma once
// Tool "auto": ILoveSketch's gesture-driven sketching from plain strokes. Every stroke goes
// through the gesture recognizer; gestures act, and every other stroke is an ink stroke:
// - tap: dries the wet curve now;
// - roll counter-clockwise / clockwise: undo / redo;
// - scratch-out: deletes the curves it covers, or trims the part it covers when it covers little
//   of a curve and has few cusps;
// - small lasso: selects the curve nearest it and the point on that curve nearest the lasso's
//   centre (tool state "auto.selection");
// - span and flick, only right after a lasso: recorded as the sketch-surface choice
//   ("auto.surface_choice") that the 3D sketching methods act on.
// The model's event entry says which gesture (or "none").
// With the option "method": "epipolar", every other stroke is instead one of a pair of strokes
// of ILoveSketch's epipolar methods, the choice implicit: the first stroke is kept ("auto.first",
// its fit and camera); a second stroke drawn without a view change gives the symmetric pair
// about x = 0, one drawn after a view change the two-view curve (docs/methods3d.md).

#include "skein/tools/gestures/gesture_recognizer.h"
#include "skein/tools/ink/ink_tool.h"
#include "skein/tools/tool.h"

namespace skein::tools::gestures {

inline constexpr const char* kSelectionKey = "auto.selection";
// The pending first curve of the epipolar method (a methods3d::FirstStroke), once its ink dried.
inline constexpr const char* kAutoFirstKey = "auto.first";
inline constexpr const char* kSurfaceChoiceKey = "auto.surface_choice";

// A small-lasso selection: a curve and the point on it nearest the lasso.
struct Selection {
  document::Id curve;
  std::size_t pointIndex = 0;  // index into the curve's points
  Vec3 point = Vec3::Zero();   // world position of that point
  bool operator==(const Selection&) const = default;
};
nlohmann::json toJson(const Selection& s);
std::vector<document::Id> referencesOf(const Selection& s);

// A span or flick after a lasso, in the pixels of the camera it was drawn in.
struct SurfaceChoice {
  std::string gesture;  // "span" or "flick"
  Vec2 start = Vec2::Zero();
  Vec2 end = Vec2::Zero();
  document::Id curve;  // the selected curve
  bool operator==(const SurfaceChoice&) const = default;
};
nlohmann::json toJson(const SurfaceChoice& c);
std::vector<document::Id> referencesOf(const SurfaceChoice& c);

struct AutoToolOptions {
  GestureOptions gestures;
  double lassoPickDistance = 30.0;  // px beyond the lasso's radius that a curve may be picked at
  double deleteCoverage = 0.6;      // a scratch-out covering this share of a curve deletes it
  int trimMaxCusps = 5;             // more cusps than this delete the whole curve
};

// The options of a stroke of "auto": the ink tool's ("point"), and "method": "ink" (default) or
// "epipolar" (the two-curve methods for the strokes that are not gestures).
struct AutoStrokeOptions final : ink::InkToolOptions {
  bool epipolar = false;  // "method": "epipolar"
};

class AutoTool final : public Tool {
 public:
  std::string_view name() const override { return "auto"; }
  // 2: ink strokes oversketch, repair and connect to dry curves. 3: a wet curve is refined from
  // another view of its plane (after the paper turned), and a first stroke in the paper holds
  // through the automatic rotation's pause. 4: cusps measured across a gap and flicks without a
  // cut-short last interval (mouse-rate strokes). 5: "method": "epipolar" inks each curve of a
  // pair with several strokes (timed sessions refine and dry; a tap dries).
  int version() const override { return 5; }
  std::string label() const override { return "Auto (gestures + ink)"; }
  std::size_t minStrokePositions() const override { return 1; }  // a click is a tap
  std::vector<std::string> optionNames() const override { return {"point", "method"}; }
  OptionsPtr parseOptions(const json::JsonReader& reader) const override;
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  Preview preview(const ToolContext& context, const ToolRequest& request) const override {
    return ink_.preview(context, request);
  }
  // The ink tool's incremental preview; finishes with this tool's apply().
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override {
    return ink::beginInkStroke(*this, context, std::move(start));
  }

  AutoToolOptions options;

 private:
  ink::InkTool ink_;
};

}  // namespace skein::tools::gestures
