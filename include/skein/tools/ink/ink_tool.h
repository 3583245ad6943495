#pragma once
// Tool "ink": pen-and-paper curves with drying ink (ILoveSketch's multi-stroke curve sketching).
// Each stroke is fitted by a fair cubic B-spline; strokes drawn along the wet curve before it
// dries refine it (see ink_service.h). The curve lies on the view plane through a point (the
// scene centre by default), facing the camera the curve's first stroke was drawn in.

#include "skein/tools/ink/ink_service.h"
#include "skein/tools/tool.h"

#include <optional>

namespace skein::tools::ink {

// Options of the "ink" tool: {"point": [x, y, z]} (extended by the auto tool's).
struct InkToolOptions : ToolOptions {
  std::optional<Vec3> point;  // default: the centre of the scene's bounds (camera target if empty)
};

class InkTool final : public Tool {
 public:
  std::string_view name() const override { return "ink"; }
  // 2: strokes oversketch, repair and connect to dry curves. 3: a wet curve is refined from
  // another view of its plane (after the paper turned), and a first stroke in the paper holds
  // through the automatic rotation's pause. 4: a new curve connects when it settles (dries), at
  // its start or end or both, no longer at once.
  int version() const override { return 4; }
  std::string label() const override { return "Ink (view plane)"; }
  std::vector<std::string> optionNames() const override { return {"point"}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  // The raw stroke on the view plane, and the wet curve's faint stroke curves stay as they are.
  Preview preview(const ToolContext& context, const ToolRequest& request) const override;
  // Previews incrementally (each sample projected once); finishes with apply().
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;
  // "ink_dry" {}: dries the wet curve now (what the tap gesture does).
  std::vector<CommandSpec> commands() const override;
  document::Edit command(const ToolContext& context, const std::string& name,
                         const json::JsonReader& args) const override;

  InkOptions ink;  // fitting, averaging and drying (the paper's values)
};

// The ink tool's stroke operation (options InkToolOptions), finishing with `finisher`'s apply():
// the ink tool's own, or the auto tool's. `finisher` must outlive the operation.
std::unique_ptr<StrokeOperation> beginInkStroke(const Tool& finisher, const ToolContext& context,
                                                StrokeStart start);

}  // namespace skein::tools::ink
