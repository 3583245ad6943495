#include "skein/tools/skip/skip_scene.h"

#include "skein/scene/layered_distance.h"
#include "skein/tools/tool_context.h"

#include <algorithm>

namespace skein::tools::skip {

double SkipScene::unitScale() const {
  if (workspace.empty()) {
    return 1.0;
  }
  const double side = (workspace.max - workspace.min).maxCoeff();
  return side > 0.0 ? side : 1.0;
}

double SkipScene::voxelSize() const {
  double v = 0.0;
  for (const scene::DistanceField* f : fields) {
    v = v == 0.0 ? f->voxelSize() : std::min(v, f->voxelSize());
  }
  return v;
}

double SkipScene::distance(const Vec3& p) const {
  return scene::layeredDistance(fields, rays, p);
}

double SkipScene::distance(const Vec3& p, double maxDistance) const {
  return scene::layeredDistance(fields, rays, p, maxDistance);
}

double SkipScene::farReach() const {
  double r = 0.0;
  for (const scene::DistanceField* f : fields) {
    r = r == 0.0 ? f->farBandWidth() : std::min(r, f->farBandWidth());
  }
  return r;
}

Vec3 SkipScene::gradient(const Vec3& p) const {
  return scene::layeredGradient(fields, rays, p);
}

scene::DistanceAndGradient SkipScene::distanceAndGradient(const Vec3& p, double reach) const {
  return scene::layeredDistanceAndGradient(fields, rays, p, reach);
}

std::function<double(const Vec3&)> SkipScene::distanceFunction() const {
  return [this](const Vec3& p) { return distance(p); };
}

SkipScene skipScene(const ToolContext& context) {
  SkipScene out;
  out.rays = &context.scene;
  for (const document::Layer& layer : context.document.layers) {
    for (const document::SceneMesh& m : layer.meshes) {
      out.fields.push_back(&context.cache.distanceField(context.document, m.id));
    }
  }
  out.workspace = context.scene.bounds();
  return out;
}

}  // namespace skein::tools::skip
