#pragma once
// Sketching on a plane: each stroke sample's viewing ray is intersected with a plane, giving a
// planar 3D curve (ILoveSketch's orthographic plane method when the plane is a principal one).
// The stroke is inked (tools/ink/ink_service.h): fitted by a fair cubic B-spline, and a stroke
// along the wet curve on the same plane refines it in place.

#include "skein/geometry/plane.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/methods3d/crossing_snap.h"
#include "skein/tools/tool.h"

#include <optional>

namespace skein::tools::plane {

// Options of the "plane" tool: {"plane": {"point": [x, y, z], "normal": [x, y, z]}}.
struct PlaneToolOptions final : ToolOptions {
  geometry::Plane plane;  // required; the normal need not be unit length in the file
};

// Options of the "view_plane" tool: {"point": [x, y, z]}; the plane faces the camera.
struct ViewPlaneToolOptions final : ToolOptions {
  std::optional<Vec3> point;  // default: the centre of the scene's bounds (camera target if empty)
};

// Parses options as written in a stroke event (known names only); throws InputError naming the
// field.
PlaneToolOptions parsePlaneToolOptions(const json::JsonReader& options);
ViewPlaneToolOptions parseViewPlaneToolOptions(const json::JsonReader& options);

// Where sketch planes pass by default: the centre of the scene's bounds, or the camera's target
// when the scene is empty.
Vec3 defaultPlanePoint(const scene::RayScene& scene, const view::Camera& camera);

// The plane through `point` facing the camera (normal = -camera.forward()).
geometry::Plane viewPlane(const view::Camera& camera, const Vec3& point);

// Intersects the viewing ray of each pixel with the plane. Throws InputError when the plane
// passes through a perspective camera's eye (every ray would meet it there), or naming the first
// stroke point whose ray is parallel to the plane or meets it behind the camera.
Polyline3 projectOntoPlane(const view::Camera& camera, const std::vector<Vec2>& pixels,
                           const geometry::Plane& plane);

// The point where one pixel's viewing ray meets the plane, or nullopt (see projectOntoPlane).
std::optional<Vec3> projectPixel(const view::Camera& camera, const Vec2& pixel,
                                 const geometry::Plane& plane);

// An incremental stroke operation for any tool that draws on a plane: its preview is the stroke's
// samples projected onto `plane` (each new sample once), and finish() is `tool`'s apply() on the
// whole stroke. `tool` must outlive the operation.
std::unique_ptr<StrokeOperation> planePreviewOperation(const Tool& tool, const ToolContext& context,
                                                       StrokeStart start,
                                                       const geometry::Plane& plane);

// Tool "plane": inks the stroke on the plane given in the options. Its presets are the
// principal planes (XY, YZ, ZX) through the scene centre (the origin when the scene is empty).
class PlaneTool final : public Tool {
 public:
  std::string_view name() const override { return "plane"; }
  // 2: strokes are inked (fitted, multi-stroke) instead of projected sample by sample. 3: a wet
  // curve is refined from another camera that sees the same plane well, and a first stroke in
  // the paper camera holds through the automatic rotation's pause. 4: stroke ends snap to the
  // crossings of the other curves with the plane (methods3d/crossing_snap.h); a new curve
  // connects when it settles (dries), at its start or end or both, no longer at once.
  int version() const override { return 4; }
  std::string label() const override { return "Plane"; }
  std::vector<std::string> optionNames() const override { return {"plane"}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  std::vector<ToolPreset> presets(const ToolContext& context) const override;
  std::vector<Polyline3> guides(const ToolContext& context,
                                const ToolOptions& options) const override;
  // Where the document's curves cross the plane.
  std::vector<Vec3> markers(const ToolContext& context, const ToolOptions& options) const override;
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  // Previews the raw stroke on the plane, each sample projected once; finishes with apply().
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;

  ink::InkOptions ink;          // fitting, averaging and drying (the paper's values)
  methods3d::SnapOptions snap;  // stroke ends snap to the other curves' crossings with the plane
};

// Tool "view_plane": inks the stroke on the plane facing the camera through a point.
class ViewPlaneTool final : public Tool {
 public:
  std::string_view name() const override { return "view_plane"; }
  // 2: strokes are inked (fitted, multi-stroke) instead of projected sample by sample. 3: a wet
  // curve is refined from another camera that sees the same plane well, and a first stroke in
  // the paper camera holds through the automatic rotation's pause. 4: a new curve connects when
  // it settles (dries), at its start or end or both, no longer at once.
  int version() const override { return 4; }
  std::string label() const override { return "View plane"; }
  std::vector<std::string> optionNames() const override { return {"point"}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  // Previews the raw stroke on the plane, each sample projected once; finishes with apply().
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;

  ink::InkOptions ink;  // fitting, averaging and drying (the paper's values)
};

}  // namespace skein::tools::plane
