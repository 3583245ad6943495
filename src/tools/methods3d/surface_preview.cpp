#include "skein/tools/methods3d/surface_preview.h"

#include "skein/geometry/plane.h"

#include <utility>

namespace skein::tools::methods3d {
namespace {

class SurfacePreviewOperation final : public StrokeOperation {
 public:
  SurfacePreviewOperation(const Tool& tool, const ToolContext& context, StrokeStart start,
                          PixelProjector project, std::vector<PreviewCurve> fixed,
                          std::string message, std::vector<Vec3> markers)
      : StrokeOperation(context, std::move(start)), tool_(tool), project_(std::move(project)) {
    preview_.curves = std::move(fixed);
    preview_.markers = std::move(markers);
    resultIndex_ = preview_.curves.size();
    preview_.curves.push_back({{}, PreviewRole::Result});
    preview_.message = std::move(message);
  }

  document::Edit finish(StageTimes& stages) override {
    return tool_.apply(context(), request(), stages);
  }

 private:
  void extended(std::size_t firstNew) override {
    Polyline3& out = preview_.curves[resultIndex_].points;
    const auto& samples = stroke().points;
    for (std::size_t i = firstNew; i < samples.size(); ++i) {
      const Vec2& px = samples[i].position;
      // The rule of Stroke::distinctPositions(): skip repeats of the last distinct pixel.
      if ((hasLast_ && (px - last_).norm() <= 1e-9) || !allFinite(px)) {
        continue;
      }
      last_ = px;
      hasLast_ = true;
      if (const std::optional<Vec3> p = project_(px)) {
        out.push_back(*p);
      }
    }
  }

  const Tool& tool_;
  PixelProjector project_;
  std::size_t resultIndex_ = 0;
  Vec2 last_ = Vec2::Zero();
  bool hasLast_ = false;
};

}  // namespace

std::unique_ptr<StrokeOperation> surfacePreviewOperation(
    const Tool& tool, const ToolContext& context, StrokeStart start, PixelProjector project,
    std::vector<PreviewCurve> fixed, std::string message, std::vector<Vec3> markers) {
  return std::make_unique<SurfacePreviewOperation>(tool, context, std::move(start),
                                                   std::move(project), std::move(fixed),
                                                   std::move(message), std::move(markers));
}

Vec3 pixelInWorld(const view::Camera& camera, const Vec2& pixel, const Vec3& depthPoint) {
  const geometry::Ray ray = camera.rayThroughPixel(pixel);
  const Vec3 f = camera.forward();
  const double along = f.dot(ray.direction);
  const double t = along == 0.0 ? 0.0 : f.dot(depthPoint - ray.origin) / along;
  return ray.at(t);
}

Polyline3 pixelsInWorld(const view::Camera& camera, const std::vector<Vec2>& pixels,
                        const Vec3& depthPoint) {
  Polyline3 out;
  out.reserve(pixels.size());
  for (const Vec2& px : pixels) {
    out.push_back(pixelInWorld(camera, px, depthPoint));
  }
  return out;
}

Polyline3 imageLineInWorld(const view::Camera& camera, const view::ImageLine& line,
                           const Vec3& depthPoint) {
  const std::optional<std::array<Vec2, 2>> seg =
      view::clipToViewport(line, camera.width, camera.height);
  if (!seg) {
    return {};
  }
  return {pixelInWorld(camera, (*seg)[0], depthPoint), pixelInWorld(camera, (*seg)[1], depthPoint)};
}

Vec3 sceneCentreOrOrigin(const ToolContext& context) {
  const geometry::BoundingBox box = context.scene.bounds();
  return box.empty() ? Vec3::Zero() : box.center();
}

}  // namespace skein::tools::methods3d
