#pragma once
// How the app shows the active tool's sketch surface (ILoveSketch, "Sketchability": the surface
// drawn with opacity = sketchability, persistent feedback for finding a good view): the tool's
// guides and its translucent fill, both with an opacity that follows the sketchability of the
// view camera, kept above a visible minimum so that the surface never vanishes. No GL here.

#include "skein/mesh/triangle_mesh.h"
#include "skein/render/render_style.h"
#include "skein/types.h"

#include <optional>
#include <vector>

namespace skein::app {

struct SketchSurfaceViewOptions {
  float minOpacity = 0.1f;  // the opacity of a surface seen edge-on (sketchability 0)
  float fillAlpha = 0.4f;   // the fill's alpha at opacity 1: meshes behind stay visible
  render::Color fillColor{0.30f, 0.50f, 0.90f, 1.0f};  // the guides' blue, opaque
};

// The opacity of a surface of sketchability s: s clamped to [minOpacity, 1]; nullopt (a tool
// without sketchability) when s is.
std::optional<float> surfaceOpacity(std::optional<double> sketchability,
                                    const SketchSurfaceViewOptions& options = {});

// What the app draws for the active tool's sketch surface.
struct SketchSurfaceView {
  std::vector<Polyline3> guides;        // Tool::guides
  mesh::TriangleMesh fill;              // Tool::surfaceFill (may be empty)
  std::optional<double> sketchability;  // Tool::sketchability in the view camera
  std::optional<float> opacity;         // surfaceOpacity(sketchability): the guides' alpha
  render::Color fillColor{0, 0, 0, 0};  // fillColor with alpha fillAlpha * opacity
};

// The view of a surface from its parts (opacity and fill colour from the sketchability).
SketchSurfaceView sketchSurfaceView(std::vector<Polyline3> guides, mesh::TriangleMesh fill,
                                    std::optional<double> sketchability,
                                    const SketchSurfaceViewOptions& options = {});

}  // namespace skein::app
