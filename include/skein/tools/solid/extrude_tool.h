#pragma once
// Tool "extrude" (SecondSkin section 4.1.2): a stroke that starts on a sketched surface is a
// normal curve, in the plane through the start point that holds the surface normal there and
// faces the viewer most; the surface is extruded along it into a volume. In the app, Ctrl + a
// left drag that starts on a surface is an extrude stroke. No options.
#include "skein/geometry/plane.h"
#include "skein/tools/solid/surface_pick.h"
#include "skein/tools/tool.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace skein::tools::solid {

// The normal plane of a stroke starting at `hit`, seen by `camera`: through hit.point, holding
// hit.normal, its normal the view direction with its hit.normal component removed (the camera's
// right vector when the view is along the surface normal). World space.
geometry::Plane normalPlane(const SurfaceHit& hit, const view::Camera& camera);

// The stroke's path on the normal plane of its first point's surface hit: that hit point, then
// every later pixel's ray on the plane (pixels whose ray misses the plane are left out).
// nullopt when the first pixel is on no surface.
std::optional<std::pair<SurfaceHit, Polyline3>> extrusionPath(const document::Document& doc,
                                                              const view::Camera& camera,
                                                              const std::vector<Vec2>& pixels);

class ExtrudeTool final : public Tool {
 public:
  std::string_view name() const override { return "extrude"; }
  std::string label() const override { return "Extrude a surface"; }
  std::vector<std::string> optionNames() const override { return {}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  // None: the app reaches the tool by Ctrl + a drag from a surface (SecondSkin's interface).
  std::vector<ToolPreset> presets(const ToolContext& context) const override;
  // Nothing to extrude until the document has a surface.
  std::optional<std::string> poll(const ToolContext& context) const override;
  // The path as a result curve, once the stroke has left its start point on a surface.
  Preview preview(const ToolContext& context, const ToolRequest& request) const override;
  // The normal curve (tool "extrude", type "normal_plane") and the volume the surface sweeps
  // along it (surfaces = the surface), both in the request's layer. Throws InputError when the
  // stroke starts on no surface or its path has no length.
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
};

}  // namespace skein::tools::solid
