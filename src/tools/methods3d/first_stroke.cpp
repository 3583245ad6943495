#include "skein/tools/methods3d/first_stroke.h"

#include "skein/error.h"
#include "skein/geometry/curve_fit.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/methods3d/surface_preview.h"
#include "skein/view/symmetric_reconstruction.h"
#include "skein/view/two_view_reconstruction.h"

namespace skein::tools::methods3d {

bool FirstStroke::operator==(const FirstStroke& o) const {
  return drawn == o.drawn && layer == o.layer && fitted.degree == o.fitted.degree &&
         fitted.knots == o.fitted.knots && fitted.controlPoints == o.fitted.controlPoints &&
         later == o.later && built == o.built;
}

std::vector<document::DrawnStroke> strokesOf(const FirstStroke& curve) {
  std::vector<document::DrawnStroke> out{curve.drawn};
  out.insert(out.end(), curve.later.begin(), curve.later.end());
  return out;
}

nlohmann::json toJson(const FirstStroke& first) {
  const view::Camera& c = first.drawn.camera;
  nlohmann::json points = nlohmann::json::array();
  for (const Vec2& p : first.fitted.controlPoints) {
    points.push_back({p.x(), p.y()});
  }
  return {{"camera_eye", {c.eye.x(), c.eye.y(), c.eye.z()}},
          {"camera_target", {c.target.x(), c.target.y(), c.target.z()}},
          {"samples", first.drawn.stroke.points.size()},
          {"strokes", 1 + first.later.size()},
          {"built", first.built},
          {"layer", first.layer},
          {"fitted_control_points_px", points}};
}

geometry::CurveFitOptions twoCurveFitOptions() {
  geometry::CurveFitOptions o = ink::InkOptions{}.average.fit;
  o.tolerance = 0.1;
  o.errorWindow = 4.0;
  return o;
}

geometry::Polyline2 fittedPolyline(const geometry::BSpline2& fitted) {
  return fitted.polyline(0.25);
}

std::string reconstructionDetail(const std::string& what, const view::ReconstructionStats& stats) {
  return what + ": " + std::to_string(stats.matched) + " matched, " +
         std::to_string(stats.interpolated) + " interpolated, " + std::to_string(stats.unmatched) +
         " unmatched, " + std::to_string(stats.dropped) + " dropped";
}

document::Curve reconstructedCurve(Polyline3 points, std::vector<document::DrawnStroke> strokes,
                                   std::string_view tool, const std::string& type) {
  document::Curve c;
  c.points = std::move(points);
  c.closed = false;
  c.tool = std::string(tool);
  c.type = type;
  c.strokes = std::move(strokes);
  return c;
}

namespace {

template <typename Lines>
std::vector<Polyline3> linesInWorld(const view::Camera& camera, const Lines& lines) {
  std::vector<Polyline3> out;
  for (const view::ImageLine& line : lines) {
    Polyline3 world = imageLineInWorld(camera, line, camera.target);
    if (!world.empty()) {
      out.push_back(std::move(world));
    }
  }
  return out;
}

}  // namespace

std::vector<Polyline3> recedingLinesInWorld(const view::Camera& camera, const FirstStroke& first,
                                            const geometry::Plane& plane) {
  return linesInWorld(camera,
                      view::recedingLines(camera, fittedPolyline(first.fitted), plane).lines);
}

std::vector<Polyline3> epipolarLinesInWorld(const view::Camera& camera, const FirstStroke& first) {
  return linesInWorld(
      camera, view::epipolarGuideLines(first.drawn.camera, fittedPolyline(first.fitted), camera));
}

std::vector<Polyline3> pendingPairGuides(const view::Camera& camera, const FirstStroke& first,
                                         const geometry::Plane& plane) {
  const geometry::Polyline2 px = fittedPolyline(first.fitted);
  std::vector<Polyline3> out = {
      pixelsInWorld(first.drawn.camera, {px.begin(), px.end()}, first.drawn.camera.target)};
  try {
    const std::vector<Polyline3> lines = first.drawn.camera == camera
                                             ? recedingLinesInWorld(camera, first, plane)
                                             : epipolarLinesInWorld(camera, first);
    out.insert(out.end(), lines.begin(), lines.end());
  } catch (const InputError&) {
    // A view along the plane normal, or a ray through the eye: no lines to show.
  }
  return out;
}

}  // namespace skein::tools::methods3d
