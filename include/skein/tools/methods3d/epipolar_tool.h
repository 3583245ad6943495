#pragma once
// ILoveSketch's two-view epipolar method (Fig. 11): a curve drawn in one view, then the same
// curve drawn from another view, give the 3D curve where the two stroke surfaces meet
// (view::reconstructTwoView). Each curve is multi-stroke inked in its view (two_curve_ink.h); the
// first curve and its camera are tool state ("epipolar.first") from when its ink dries until the
// second curve dries; each stroke is its own undo step.

#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/methods3d/two_curve_ink.h"
#include "skein/tools/tool.h"
#include "skein/view/epipolar_geometry.h"

namespace skein::tools::methods3d {

// The tool-state key of the pending first stroke (a FirstStroke).
inline constexpr const char* kEpipolarFirstKey = "epipolar.first";

// Options of "epipolar": none.
struct EpipolarToolOptions final : ToolOptions {};

// The two-view curve from the inked first curve and the same curve drawn from another view
// (second.drawn.camera): the curve of `tool`, type "epipolar", with both curves' strokes; the
// outcome's detail (when given) counts the sample fates. Throws InputError like
// view::reconstructTwoView.
document::Curve twoViewCurve(const FirstStroke& first, const FirstStroke& second,
                             std::string_view tool, const view::EpipolarOptions& epipolar,
                             int samples, StrokeOutcome* outcome);

// The two-view method for two_curve_ink.h: 2D curves of `inkTool`, pending first curve under
// `key`, the curve of `tool`; a second curve in the first curve's view is refused.
TwoCurveMethod twoViewMethod(const std::string& inkTool, const std::string& key,
                             std::string_view tool, const view::EpipolarOptions& epipolar,
                             int samples);

// Tool "epipolar". The strokes of the first curve ink it (refining it while wet); once it dries
// it is the pending first curve; the first stroke of the second curve, drawn after a camera
// change, adds the 3D curve (type "epipolar", both curves' strokes) and each stroke refining the
// second curve while wet rebuilds it in place; when it dries the state is cleared. Its preview
// shows the epipolar lines through the first curve's end points and the points where existing
// curves cross the first curve's surface (one-point Construction curves). Command
// "epipolar_dry" dries the wet curve now (a tap).
class EpipolarTool final : public Tool {
 public:
  std::string_view name() const override { return "epipolar"; }
  std::string label() const override { return "Two-view epipolar"; }
  // 2: each of the two curves is multi-stroke inked (timed sessions refine and dry).
  // 3: a click (a tap) dries the wet curve of the pair.
  int version() const override { return 3; }
  std::vector<std::string> optionNames() const override { return {}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  // Refuses a second stroke in the first stroke's view (no baseline: no depth).
  std::optional<std::string> poll(const ToolContext& context) const override;
  std::vector<Polyline3> guides(const ToolContext& context,
                                const ToolOptions& options) const override;
  std::optional<double> sketchability(const ToolContext& context,
                                      const ToolOptions& options) const override;
  // A click (one distinct position) is the tap: it dries the wet curve of the pair, as the
  // tool's dry command does.
  std::size_t minStrokePositions() const override { return 1; }
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;
  std::vector<CommandSpec> commands() const override;
  document::Edit command(const ToolContext& context, const std::string& name,
                         const json::JsonReader& args) const override;

  // Matching and conditioning (docs/methods3d.md), with depths smoothed over 4 px of the stroke
  // (a local regression weighted by conditioning): it halves the error that the fit's 0.5 px
  // deviations cause where the strokes run near their epipolar lines.
  view::EpipolarOptions epipolar = withDepthSmoothing(4.0);
  int samples = 300;                           // fitted strokes are sampled at this many parameters
  ink::InkOptions ink = twoCurveInkOptions();  // each curve's inking (fit, averaging), pixels
};

}  // namespace skein::tools::methods3d
