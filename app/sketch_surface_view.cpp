#include "sketch_surface_view.h"

#include <algorithm>

namespace skein::app {

std::optional<float> surfaceOpacity(std::optional<double> sketchability,
                                    const SketchSurfaceViewOptions& options) {
  if (!sketchability) {
    return std::nullopt;
  }
  return std::clamp(static_cast<float>(*sketchability), options.minOpacity, 1.0f);
}

SketchSurfaceView sketchSurfaceView(std::vector<Polyline3> guides, mesh::TriangleMesh fill,
                                    std::optional<double> sketchability,
                                    const SketchSurfaceViewOptions& options) {
  SketchSurfaceView view;
  view.guides = std::move(guides);
  view.sketchability = sketchability;
  view.opacity = surfaceOpacity(sketchability, options);
  // Without a sketchability the fill has no opacity to show: it is left out.
  if (view.opacity) {
    view.fill = std::move(fill);
    view.fillColor = options.fillColor;
    view.fillColor[3] = options.fillAlpha * *view.opacity;
  }
  return view;
}

}  // namespace skein::app
