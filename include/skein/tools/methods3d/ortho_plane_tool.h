#pragma once
// ILoveSketch's orthographic plane method (Fig. 12): each stroke is inked (fitted, multi-stroke
// refined, oversketched; docs/ink.md) onto the plane through a point orthogonal to a principal
// axis.

#include "skein/geometry/plane.h"
#include "skein/geometry/principal_axis.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/methods3d/crossing_snap.h"
#include "skein/tools/tool.h"

#include <optional>

namespace skein::tools::methods3d {

// Options of "ortho_plane": {"point": [x, y, z], "axis": "x" | "y" | "z"} (the plane's normal).
struct OrthoPlaneOptions final : ToolOptions {
  std::optional<Vec3> point;                // default: the scene centre (the origin when empty)
  geometry::Axis axis = geometry::Axis::Z;  // required in the file
};

// Parses the options (known names only); throws InputError naming the field.
OrthoPlaneOptions parseOrthoPlaneOptions(const json::JsonReader& options);

// The tool's plane for these options in this context.
geometry::Plane orthoPlaneOf(const ToolContext& context, const OrthoPlaneOptions& options);

// Tool "ortho_plane". Presets: the planes orthogonal to x, y and z through the scene centre.
class OrthoPlaneTool final : public Tool {
 public:
  std::string_view name() const override { return "ortho_plane"; }
  // 2: stroke ends snap to the crossings of the other curves with the surface. 3: a new curve
  // connects when it settles (dries), at its start or end or both, no longer at once.
  int version() const override { return 3; }
  std::string label() const override { return "Orthographic plane"; }
  std::vector<std::string> optionNames() const override { return {"point", "axis"}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  std::vector<ToolPreset> presets(const ToolContext& context) const override;
  std::vector<Polyline3> guides(const ToolContext& context,
                                const ToolOptions& options) const override;
  mesh::TriangleMesh surfaceFill(const ToolContext& context,
                                 const ToolOptions& options) const override;
  std::optional<double> sketchability(const ToolContext& context,
                                      const ToolOptions& options) const override;
  // Where the document's curves cross the plane (crossing_snap.h).
  std::vector<Vec3> markers(const ToolContext& context, const ToolOptions& options) const override;
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;

  ink::InkOptions ink;  // inking (paper values)
  SnapOptions snap;     // stroke ends snap to the curves' crossings with the plane
};

}  // namespace skein::tools::methods3d
