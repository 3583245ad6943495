#pragma once
// ILoveSketch's orthographic extruded surface (Fig. 13): a 3D curve extruded along a principal
// axis; each stroke is inked onto that surface.

#include "skein/geometry/principal_axis.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/methods3d/crossing_snap.h"
#include "skein/tools/tool.h"

#include <optional>

namespace skein::tools::methods3d {

// Options of "ortho_extrude": {"curve": ID, "axis": "x" | "y" | "z"}.
struct OrthoExtrudeOptions final : ToolOptions {
  std::optional<document::Id> curve;        // default: the auto tool's selected curve
  geometry::Axis axis = geometry::Axis::Z;  // required in the file: the extrusion direction
};

// Parses the options (known names only); throws InputError naming the field.
OrthoExtrudeOptions parseOrthoExtrudeOptions(const json::JsonReader& options);

// Tool "ortho_extrude". Presets: the selected (else the newest) curve along x, y and z.
class OrthoExtrudeTool final : public Tool {
 public:
  std::string_view name() const override { return "ortho_extrude"; }
  // 2: stroke ends snap to the crossings of the other curves with the surface. 3: a new curve
  // connects when it settles (dries), at its start or end or both, no longer at once.
  int version() const override { return 3; }
  std::string label() const override { return "Orthographic extrusion"; }
  std::vector<std::string> optionNames() const override { return {"curve", "axis"}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  std::vector<ToolPreset> presets(const ToolContext& context) const override;
  std::optional<std::string> poll(const ToolContext& context) const override;
  std::vector<Polyline3> guides(const ToolContext& context,
                                const ToolOptions& options) const override;
  mesh::TriangleMesh surfaceFill(const ToolContext& context,
                                 const ToolOptions& options) const override;
  std::optional<double> sketchability(const ToolContext& context,
                                      const ToolOptions& options) const override;
  // Where the other curves cross the extruded surface (crossing_snap.h).
  std::vector<Vec3> markers(const ToolContext& context, const ToolOptions& options) const override;
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;

  ink::InkOptions ink;  // inking (paper values)
  SnapOptions snap;     // stroke ends snap to the other curves' crossings with the surface
};

}  // namespace skein::tools::methods3d
