#pragma once
// Tool "auto": ILoveSketch's gesture-driven sketching from plain strokes. Every stroke goes
// through the gesture recognizer; gestures act, and every other stroke is an ink stroke:
// - tap: dries the wet curve now;
// - roll counter-clockwise / clockwise: undo / redo;
// - scratch-out: deletes the curves it covers, or trims the part it covers when it covers little
//   of a curve and has few cusps;
// - small lasso: selects the curve nearest it and the point on that curve nearest the lasso's
//   centre (tool state "auto.selection"), where the axis widget appears; over two or more curves
//   whose projections cross inside it, tightens them to one common 3D point first (curve
//   networks) and selects that point;
// - span and flick while a selection is shown (and a span on the global axes at the world
//   origin at any time): choose a 3D method through the axis widget (axis_widget.h), tool state
//   "auto.method"; every other stroke then goes to that methods3d tool ("ortho_plane",
//   "ortho_extrude", "oblique_extrude") with the chosen options, until a scratch-out erases the
//   widget or, after a view change, the method's sketchability falls below 0.2 (ILoveSketch's
//   implicit mode change): then the default method again.
// The model's event entry says which gesture (or "none"), and which method a stroke used.
// With the option "method": "epipolar", every other stroke is instead one of a pair of strokes
// of ILoveSketch's epipolar methods, the choice implicit: the first stroke is kept ("auto.first",
// its fit and camera); a second stroke drawn without a view change gives the symmetric pair
// about x = 0, one drawn after a view change the two-view curve (docs/methods3d.md).

#include "skein/tools/gestures/axis_widget.h"
#include "skein/tools/gestures/gesture_recognizer.h"
#include "skein/tools/ink/ink_tool.h"
#include "skein/tools/tool.h"

namespace skein::tools::gestures {

inline constexpr const char* kSelectionKey = "auto.selection";
// The pending first curve of the epipolar method (a methods3d::FirstStroke), once its ink dried.
inline constexpr const char* kAutoFirstKey = "auto.first";
// The 3D method chosen through the axis widget (a Method).
inline constexpr const char* kMethodKey = "auto.method";

// A small-lasso selection: a curve and the point on it nearest the lasso, or after tightening
// the common point of the tightened curves.
struct Selection {
  document::Id curve;
  std::size_t pointIndex = 0;  // index into the curve's points
  Vec3 point = Vec3::Zero();   // world position of that point
  // The curves tightened to `point` (curve first), empty for a plain selection. The widget of
  // a tightened point offers only orthographic planes.
  std::vector<document::Id> tightened;
  bool operator==(const Selection&) const = default;
};
nlohmann::json toJson(const Selection& s);
std::vector<document::Id> referencesOf(const Selection& s);

// A method chosen through the axis widget: a methods3d tool and its options, as a stroke event
// of that tool would name them, the gesture that chose it and the camera it was chosen in (a
// stroke seen by another camera comes after a view change).
struct Method {
  std::string tool;  // "ortho_plane", "ortho_extrude" or "oblique_extrude"
  nlohmann::json options = nlohmann::json::object();  // e.g. {"point": [x, y, z], "axis": "z"}
  std::string gesture;                                // "span" or "flick"
  view::Camera camera;
  bool operator==(const Method&) const = default;
};
nlohmann::json toJson(const Method& m);
std::vector<document::Id> referencesOf(const Method& m);
// One line for the app's panel and the event entry: "ortho_plane (normal z through (0, 0, 0))",
// "ortho_extrude (curve c1, along z)", "oblique_extrude (curve c1, along (0.6, 0, 0.8))".
std::string describe(const Method& m);

struct AutoToolOptions {
  GestureOptions gestures;
  AxisWidgetOptions widget;
  double lassoPickDistance = 30.0;  // px beyond the lasso's radius that a curve may be picked at
  double deleteCoverage = 0.6;      // a scratch-out covering this share of a curve deletes it
  int trimMaxCusps = 5;             // more cusps than this delete the whole curve
  // After a view change a method less sketchable than this falls back to the default method
  // (the paper's 0.2).
  double minSketchability = 0.2;
  // Tightening: each curve moves within this many times its displacement of arc length around
  // the common point, and at least within tightenMinRadius of its length (geometry::
  // displaceLocally; the stretch is first cut into pieces of a twentieth of that radius).
  double tightenRadiusFactor = 5.0;
  double tightenMinRadius = 0.1;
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
  // through the automatic rotation's pause. 4: the axis widget chooses a 3D method (auto.method)
  // that the design strokes use, with the 0.2 fallback; a lasso over crossing curves tightens
  // them; a scratch-out over the widget erases only the widget. 5: cusps measured across a gap
  // and flicks without a cut-short last interval (mouse-rate strokes); a new curve connects when
  // it settles (dries), at its start or end or both, no longer at once.
  // 6: "method": "epipolar" inks each curve of a pair with several strokes (timed sessions refine
  // and dry; a tap dries).
  int version() const override { return 6; }
  std::string label() const override { return "Auto (gestures + ink)"; }
  std::size_t minStrokePositions() const override { return 1; }  // a click is a tap
  std::vector<std::string> optionNames() const override { return {"point", "method"}; }
  OptionsPtr parseOptions(const json::JsonReader& reader) const override;
  // The method the axis widget chose (auto.method): its tool's guides; else, with "method":
  // "epipolar" and a first stroke pending: the first stroke, and the receding lines (same view)
  // or epipolar lines (another view) the second is drawn along.
  std::vector<Polyline3> guides(const ToolContext& context,
                                const ToolOptions& stroke) const override;
  // The chosen method's (auto.method) fill, markers and sketchability; none without one.
  mesh::TriangleMesh surfaceFill(const ToolContext& context,
                                 const ToolOptions& stroke) const override;
  std::vector<Vec3> markers(const ToolContext& context, const ToolOptions& stroke) const override;
  std::optional<double> sketchability(const ToolContext& context,
                                      const ToolOptions& stroke) const override;
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  Preview preview(const ToolContext& context, const ToolRequest& request) const override {
    return ink_.preview(context, request);
  }
  // The incremental preview of the method the stroke would use (the chosen methods3d tool's,
  // else the ink tool's); finishes with this tool's apply().
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;

  AutoToolOptions options;

 private:
  ink::InkTool ink_;
};

}  // namespace skein::tools::gestures
