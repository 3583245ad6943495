#pragma once
// ILoveSketch's two-view epipolar method (Fig. 11): a curve drawn in one view, then the same
// curve drawn from another view, give the 3D curve where the two stroke surfaces meet
// (view::reconstructTwoView). The first stroke and its camera are tool state ("epipolar.first")
// until the second arrives; each stroke is its own undo step.

#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/tool.h"
#include "skein/view/epipolar_geometry.h"

namespace skein::tools::methods3d {

// The tool-state key of the pending first stroke (a FirstStroke).
inline constexpr const char* kEpipolarFirstKey = "epipolar.first";

// Options of "epipolar": none.
struct EpipolarToolOptions final : ToolOptions {};

// The edit of a second stroke drawn with context.camera (another view than the first's) along the
// curve of `first`: the curve of `tool`, type "epipolar", with both strokes, added to the
// request's layer, and the state `key` cleared; the outcome's detail counts the sample fates.
// Throws InputError like view::reconstructTwoView, or when the stroke cannot be fitted.
document::Edit twoViewEdit(const ToolContext& context, const ToolRequest& request,
                           const FirstStroke& first, std::string_view tool, const std::string& key,
                           const view::EpipolarOptions& epipolar, int samples,
                           const geometry::CurveFitOptions& fit);

// Tool "epipolar". The first stroke's edit only sets the state; the second, drawn after a camera
// change, adds the curve (type "epipolar", both strokes) and clears the state. Its preview shows
// the epipolar lines through the first stroke's end points and the points where existing curves
// cross the first stroke's surface (one-point Construction curves).
class EpipolarTool final : public Tool {
 public:
  std::string_view name() const override { return "epipolar"; }
  std::string label() const override { return "Two-view epipolar"; }
  std::vector<std::string> optionNames() const override { return {}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  // Refuses a second stroke in the first stroke's view (no baseline: no depth).
  std::optional<std::string> poll(const ToolContext& context) const override;
  std::vector<Polyline3> guides(const ToolContext& context,
                                const ToolOptions& options) const override;
  std::optional<double> sketchability(const ToolContext& context,
                                      const ToolOptions& options) const override;
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;

  // Matching and conditioning (docs/methods3d.md), with depths smoothed over 4 px of the stroke
  // (a local regression weighted by conditioning): it halves the error that the fit's 0.5 px
  // deviations cause where the strokes run near their epipolar lines.
  view::EpipolarOptions epipolar = withDepthSmoothing(4.0);
  int samples = 300;  // fitted strokes are sampled at this many parameters
  geometry::CurveFitOptions fit = twoCurveFitOptions();  // each stroke's fit, pixels
};

}  // namespace skein::tools::methods3d
