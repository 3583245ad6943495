#include "skein/tools/methods3d/first_stroke.h"

#include "skein/geometry/curve_fit.h"
#include "skein/tools/ink/ink_service.h"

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

}  // namespace skein::tools::methods3d
