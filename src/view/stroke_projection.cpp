#include "skein/view/stroke_projection.h"

#include "skein/error.h"

#include <sstream>
#include <string>

namespace skein::view {
namespace {

std::string sampleName(std::size_t i, const Vec2& pixel) {
  std::ostringstream s;
  s << "stroke sample " << i << " at pixel (" << pixel.x() << ", " << pixel.y() << ")";
  return s.str();
}

void checkStroke(const geometry::Polyline2& stroke) {
  if (stroke.size() < 2) {
    throw InputError("sketch surface stroke: expected at least 2 samples, found " +
                     std::to_string(stroke.size()));
  }
  for (std::size_t i = 0; i < stroke.size(); ++i) {
    if (!allFinite(stroke[i])) {
      throw InputError("sketch surface stroke sample " + std::to_string(i) +
                       ": expected finite pixel coordinates, found NaN or infinity");
    }
  }
}

geometry::Polyline2 sampled(const geometry::BSpline2& stroke, int samples) {
  if (samples < 2) {
    throw InputError("sketch surface stroke: expected at least 2 samples, found " +
                     std::to_string(samples));
  }
  stroke.validate();
  return stroke.sample(samples);
}

}  // namespace

geometry::Plane orthographicPlane(const Vec3& point, geometry::Axis normal) {
  return geometry::Plane::fromPointNormal(point, geometry::axisVector(normal));
}

Polyline3 projectStroke(const Camera& camera, const geometry::Polyline2& stroke,
                        const geometry::Plane& planeIn) {
  camera.validate();
  const geometry::Plane plane = geometry::Plane::fromPointNormal(planeIn.point, planeIn.normal);
  checkStroke(stroke);
  Polyline3 out;
  out.reserve(stroke.size());
  for (std::size_t i = 0; i < stroke.size(); ++i) {
    const geometry::Ray ray = camera.rayThroughPixel(stroke[i]);
    const auto t = geometry::intersect(ray, plane);
    if (!t) {
      throw InputError(sampleName(i, stroke[i]) +
                       ": its ray misses the sketch plane (it runs parallel to the plane, or the "
                       "plane lies behind the camera); expected a ray that meets it");
    }
    out.push_back(ray.at(*t));
  }
  return out;
}

Polyline3 projectStroke(const Camera& camera, const geometry::Polyline2& stroke,
                        const geometry::ExtrudedSurface& surface) {
  camera.validate();
  surface.validate();
  checkStroke(stroke);
  Polyline3 out;
  out.reserve(stroke.size());
  for (std::size_t i = 0; i < stroke.size(); ++i) {
    const geometry::Ray ray = camera.rayThroughPixel(stroke[i]);
    const auto hit = geometry::intersect(ray, surface);
    if (!hit) {
      throw InputError(sampleName(i, stroke[i]) +
                       ": its ray misses the extruded surface (it runs parallel to the "
                       "extrusion, passes beside the surface, or the surface lies behind the "
                       "camera); expected a ray that meets it");
    }
    out.push_back(hit->point);
  }
  return out;
}

Polyline3 projectStroke(const Camera& camera, const geometry::BSpline2& stroke,
                        const geometry::Plane& plane, int samples) {
  return projectStroke(camera, sampled(stroke, samples), plane);
}

Polyline3 projectStroke(const Camera& camera, const geometry::BSpline2& stroke,
                        const geometry::ExtrudedSurface& surface, int samples) {
  return projectStroke(camera, sampled(stroke, samples), surface);
}

}  // namespace skein::view
