#include "skein/tools/shell/shell_scene.h"

#include "skein/cache/derived_cache.h"

#include <array>
#include <cstdio>
#include <functional>
#include <string>

namespace skein::tools::shell {
namespace {

// A key naming the camera exactly (hex floats), so that contour runs of one view never stand
// in for another's.
std::string cameraKey(const view::Camera& c) {
  std::string key;
  const auto add = [&key](double v) {
    std::array<char, 32> buf{};
    std::snprintf(buf.data(), buf.size(), "%a,", v);
    key += buf.data();
  };
  for (int i = 0; i < 3; ++i) {
    add(c.eye[i]);
    add(c.target[i]);
    add(c.up[i]);
  }
  add(c.projection == view::Projection::Perspective ? c.fovYDeg : -c.orthoHeight);
  add(c.width);
  add(c.height);
  return key;
}

// The mean distance of the points to the base geometry (0 when it is empty).
double meanDistance(const Polyline3& points, const scene::RayScene& base) {
  if (points.empty() || base.objectCount() == 0) {
    return 0.0;
  }
  double sum = 0.0;
  for (const Vec3& p : points) {
    if (const auto closest = base.closestPoint(p)) {
      sum += closest->distance;
    }
  }
  return sum / static_cast<double>(points.size());
}

}  // namespace

std::vector<Polyline3> visibleContourRuns(const std::vector<Polyline3>& contours,
                                          const view::Camera& camera, const scene::RayScene& base,
                                          double tolerance) {
  if (!(tolerance > 0.0)) {
    tolerance = 1e-3 * base.bounds().diagonal();
  }
  const auto visible = [&camera, &base, tolerance](const Vec3& p) {
    if (!(camera.viewDepth(p) > 0.0)) {
      return false;
    }
    const geometry::Ray ray = camera.rayThroughPixel(camera.project(p).head<2>());
    const double t = (p - ray.origin).dot(ray.direction);
    return !base.firstHit(ray, t - tolerance).has_value();
  };
  std::vector<Polyline3> runs;
  for (const Polyline3& contour : contours) {
    const std::size_t firstRun = runs.size();
    std::vector<bool> seen;
    seen.reserve(contour.size());
    for (const Vec3& p : contour) {
      seen.push_back(visible(p));
    }
    Polyline3 run;
    const auto flush = [&runs, &run] {
      if (run.size() >= 2) {
        runs.push_back(run);
      }
      run.clear();
    };
    for (std::size_t i = 0; i < contour.size(); ++i) {
      if (seen[i]) {
        run.push_back(contour[i]);
      } else {
        flush();
      }
    }
    // A closed loop hidden somewhere but seen across its seam: the last run continues into the
    // first one.
    const bool closed = contour.size() > 2 && contour.front() == contour.back();
    if (closed && seen.front() && !run.empty() && runs.size() > firstRun) {
      const Polyline3& head = runs[firstRun];
      run.insert(run.end(), head.begin() + 1, head.end());
      runs[firstRun] = std::move(run);
      run.clear();
    }
    flush();
  }
  return runs;
}

ShellScene shellScene(const ToolContext& context, const std::string& baseLayer) {
  const document::Document& doc = context.document;
  const std::vector<std::string> layers = cache::layersUpTo(doc, baseLayer);
  ShellScene out;
  out.camera = context.camera;
  const scene::RayScene& base = context.cache.layerScene(doc, cache::LayerSceneSpec{baseLayer});
  out.base = &base;
  out.above = &context.cache.aboveScene(doc, baseLayer);

  const std::vector<Polyline3>& contours =
      context.cache.occludingContours(doc, baseLayer, context.camera);
  const std::function<std::vector<Polyline3>()> visible = [&contours, &context, &base] {
    return visibleContourRuns(contours, context.camera, base);
  };
  out.contours = context.cache.require<std::vector<Polyline3>>(
      "shell.visible_contours:" + baseLayer + ":" + cameraKey(context.camera),
      cache::Dependencies{layers, true, false, {}}, visible);

  const std::function<std::vector<FeatureCurve>()> features = [&doc, &layers, &base] {
    std::vector<FeatureCurve> list;
    for (const std::string& name : layers) {
      for (const document::Curve& curve : doc.layer(name).curves) {
        FeatureCurve f{curve.id, curve.points, 0.0, curve.closed};
        if (const auto* height = curve.data.get<double>("shell.height")) {
          f.height = *height;
        } else {
          f.height = meanDistance(curve.points, base);
        }
        list.push_back(std::move(f));
      }
    }
    return list;
  };
  out.features = context.cache.require<std::vector<FeatureCurve>>(
      "shell.features:" + baseLayer, cache::Dependencies{layers, false, true, {}}, features);

  // Distance fields exist for scene meshes only: sketched surfaces and volumes keep the march
  // on the exact distance.
  bool sketched = false;
  for (const std::string& name : layers) {
    const document::Layer& layer = doc.layer(name);
    sketched = sketched || !layer.surfaces.empty() || !layer.volumes.empty();
  }
  if (!sketched) {
    for (const std::string& name : layers) {
      for (const document::SceneMesh& m : doc.layer(name).meshes) {
        out.baseFields.push_back(&context.cache.distanceField(doc, m.id));
      }
    }
  }
  return out;
}

}  // namespace skein::tools::shell
