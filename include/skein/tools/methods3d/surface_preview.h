#pragma once
// What the issue-7 tools share: an incremental stroke operation that previews each new sample on
// the tool's sketch surface (projected once) beside fixed construction and guide curves, and the
// placement of pixel geometry (strokes, image lines) in the world for previews.

#include "skein/tools/tool.h"
#include "skein/view/epipolar_geometry.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace skein::tools::methods3d {

// Maps one pixel of the stroke's camera to its sketch surface, or nullopt when its ray misses.
using PixelProjector = std::function<std::optional<Vec3>(const Vec2&)>;

// An operation whose preview is `fixed` (drawn as given) plus a Result curve of the stroke's
// distinct samples mapped by `project` (each new sample once; misses skipped), with `message`
// and `markers` (Preview::markers); finish() is `tool`'s apply() on the whole stroke, so it
// equals replay. `tool` must outlive it.
std::unique_ptr<StrokeOperation> surfacePreviewOperation(
    const Tool& tool, const ToolContext& context, StrokeStart start, PixelProjector project,
    std::vector<PreviewCurve> fixed, std::string message, std::vector<Vec3> markers = {});

// Where a pixel of `camera` lies on the plane facing it through `depthPoint` (for drawing pixel
// geometry in the world: it images back onto the pixel). Precondition: a valid camera whose
// forward direction is not orthogonal to the ray (always so for pixels in the viewport).
Vec3 pixelInWorld(const view::Camera& camera, const Vec2& pixel, const Vec3& depthPoint);

// The pixels placed by pixelInWorld, in order.
Polyline3 pixelsInWorld(const view::Camera& camera, const std::vector<Vec2>& pixels,
                        const Vec3& depthPoint);

// The visible part of an image line (clipped to the viewport) as a two-point world polyline
// through `depthPoint`'s view plane; empty when it misses the viewport.
Polyline3 imageLineInWorld(const view::Camera& camera, const view::ImageLine& line,
                           const Vec3& depthPoint);

// The centre of the scene's bounds, or the origin in an empty scene (where principal sketch
// surfaces pass by default, as the plane tool's presets).
Vec3 sceneCentreOrOrigin(const ToolContext& context);

}  // namespace skein::tools::methods3d
