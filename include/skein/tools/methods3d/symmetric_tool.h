#pragma once
// ILoveSketch's single-view symmetric epipolar method (Fig. 10): a stroke, then its mirror image
// drawn in the same view, give the mirrored pair of 3D curves (view::reconstructSymmetric). The
// first stroke is tool state ("symmetric.first") until the second arrives; each stroke is its own
// undo step.

#include "skein/geometry/plane.h"
#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/tool.h"
#include "skein/view/epipolar_geometry.h"

namespace skein::tools::methods3d {

// The tool-state key of the pending first stroke (a FirstStroke).
inline constexpr const char* kSymmetricFirstKey = "symmetric.first";

// Options of "symmetric": {"plane": {"point": [x, y, z], "normal": [x, y, z]}}.
struct SymmetricOptions final : ToolOptions {
  geometry::Plane plane = {Vec3::Zero(), Vec3::UnitX()};  // the plane x = 0; normal unit here
};

// Parses the options (known names only); throws InputError naming the field.
SymmetricOptions parseSymmetricOptions(const json::JsonReader& options);

// The edit of a second stroke drawn (with context.camera, the first stroke's) as the mirror image
// of `first` about `plane`: the pair of curves of `tool`, type "symmetric", added to the request's
// layer in one edit, and the state `key` cleared; the outcome's detail counts the sample fates.
// Throws InputError like view::reconstructSymmetric, or when the stroke cannot be fitted.
document::Edit symmetricPairEdit(const ToolContext& context, const ToolRequest& request,
                                 const FirstStroke& first, const geometry::Plane& plane,
                                 std::string_view tool, const std::string& key,
                                 const view::EpipolarOptions& epipolar, int samples,
                                 const geometry::CurveFitOptions& fit);

// Tool "symmetric". The first stroke's edit only sets the state; the second, drawn with the same
// camera, adds the two curves (types "symmetric": the first stroke's curve, then its mirror) in
// one edit and clears the state. Its preview shows the first stroke and the receding lines (the
// epipolar lines towards the vanishing point of the plane normal) as guide curves.
class SymmetricTool final : public Tool {
 public:
  std::string_view name() const override { return "symmetric"; }
  std::string label() const override { return "Symmetric pair"; }
  std::vector<std::string> optionNames() const override { return {"plane"}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  std::vector<ToolPreset> presets(const ToolContext& context) const override;
  // Refuses a second stroke after the view changed (the pair needs one view).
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
