#pragma once
// ILoveSketch's single-view symmetric epipolar method (Fig. 10): a stroke, then its mirror image
// drawn in the same view, give the mirrored pair of 3D curves (view::reconstructSymmetric). The
// first curve is tool state ("symmetric.first") from when its ink dries until the pair is done;
// each curve is multi-stroke inked (two_curve_ink.h); each stroke is its own undo step.

#include "skein/geometry/plane.h"
#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/methods3d/two_curve_ink.h"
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

// The mirrored pair from the inked first curve and its mirror image drawn in the same view
// (first.drawn.camera), about `plane`: curves of `tool`, type "symmetric", the first curve's then
// the mirror's, each with its curve's strokes; the outcome's detail (when given) counts the
// sample fates. Throws InputError like view::reconstructSymmetric.
std::vector<document::Curve> symmetricPairCurves(const FirstStroke& first,
                                                 const FirstStroke& second,
                                                 const geometry::Plane& plane,
                                                 std::string_view tool,
                                                 const view::EpipolarOptions& epipolar, int samples,
                                                 StrokeOutcome* outcome);

// The symmetric method for two_curve_ink.h: 2D curves of `inkTool`, pending first curve under
// `key`, the pair of `tool` about `plane`; a second curve from another view is refused.
TwoCurveMethod symmetricMethod(const geometry::Plane& plane, const std::string& inkTool,
                               const std::string& key, std::string_view tool,
                               const view::EpipolarOptions& epipolar, int samples);

// Tool "symmetric". The strokes of the first curve ink it (refining it while wet); once it dries
// it is the pending first curve; the first stroke of its mirror image, drawn with the same
// camera, adds the two curves (types "symmetric": the first curve, then its mirror) and each
// stroke refining the mirror while wet rebuilds them in place; when the mirror dries the state
// is cleared. Its preview shows the first curve and the receding lines (the epipolar lines
// towards the vanishing point of the plane normal) as guide curves. Command "symmetric_dry" dries
// the wet curve now (a tap).
class SymmetricTool final : public Tool {
 public:
  std::string_view name() const override { return "symmetric"; }
  std::string label() const override { return "Symmetric pair"; }
  // 2: each curve of the pair is multi-stroke inked (timed sessions refine and dry).
  // 3: a click (a tap) dries the wet curve of the pair.
  int version() const override { return 3; }
  std::vector<std::string> optionNames() const override { return {"plane"}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  std::vector<ToolPreset> presets(const ToolContext& context) const override;
  // Refuses a second stroke after the view changed (the pair needs one view).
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
