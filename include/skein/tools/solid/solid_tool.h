#pragma once
// Tool "solid": patches and volumes from closed loops of curves (SecondSkin section 4), as
// commands on any curves (ILoveSketch curves too). It takes no strokes.
//   make_patch {"curves": [ids], "resolution": N | [rows, columns], "tolerance": d,
//               "envelope": true | false}
//       the Coons patch of the closed loop the curves form (curveOf / loopSides / coonsPatch): a
//       Surface of type "coons" in the first curve's layer, boundary = the ids in loop order,
//       grid = rows x columns (default 17 x 17); `tolerance` (world units, default 1 % of the
//       curves' bounding box diagonal) is how far apart curve ends may be and still connect.
//       A loop with exactly two non-adjacent curves of type "shell_contour" envelops the base
//       geometry (unless "envelope" is false; envelope.h): the edit adds the two back curves
//       (type "envelope_back") and a Surface of type "envelope", the band of the front and back
//       patches, boundary = the loop's ids then the back curves';
//   make_volume {"surface": id, "layers": k}
//       the volume the surface sandwiches with the base geometry: the layers below the
//       surface's layer with their sketched surfaces and volumes (or, on the bottom layer, that
//       layer's meshes), reached by closest points; a Volume in the surface's layer made from
//       the surface, `closed` as checked (mesh_topology.h), with hexahedra for a grid surface
//       (k segments through the thickness, default 4).
#include "skein/tools/tool.h"

namespace skein::tools::solid {

class SolidTool final : public Tool {
 public:
  std::string_view name() const override { return "solid"; }
  std::string label() const override { return "Solid"; }
  std::vector<std::string> optionNames() const override { return {}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  // None: the solid tool is driven by its commands.
  std::vector<ToolPreset> presets(const ToolContext& context) const override;
  // Always throws InputError: the solid tool takes no strokes.
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  std::vector<CommandSpec> commands() const override;
  // Throws InputError for unknown ids, curves that form no closed loop (naming the gap), a
  // surface with no base geometry below it, or bad arguments.
  document::Edit command(const ToolContext& context, const std::string& name,
                         const json::JsonReader& args) const override;
};

}  // namespace skein::tools::solid
