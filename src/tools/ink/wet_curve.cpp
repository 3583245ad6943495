#include "skein/tools/ink/wet_curve.h"

namespace skein::tools::ink {
namespace {

template <int Dim>
nlohmann::json splineJson(const geometry::BSpline<Dim>& s) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : s.controlPoints) {
    nlohmann::json q = nlohmann::json::array();
    for (int k = 0; k < Dim; ++k) {
      q.push_back(p[k]);
    }
    points.push_back(std::move(q));
  }
  return {{"degree", s.degree}, {"knots", s.knots}, {"control_points", points}};
}

}  // namespace

bool WetCurve::operator==(const WetCurve& o) const {
  const bool samePlane =
      plane.has_value() == o.plane.has_value() &&
      (!plane || (plane->point == o.plane->point && plane->normal == o.plane->normal));
  return curve == o.curve && tool == o.tool && surface == o.surface && samePlane &&
         camera == o.camera && spans == o.spans && estimate.curve == o.estimate.curve &&
         estimate.weights == o.estimate.weights && estimate.strokeCount == o.estimate.strokeCount &&
         connectable == o.connectable;
}

nlohmann::json toJson(const WetCurve& wet) {
  nlohmann::json spans = nlohmann::json::array();
  for (const StrokeSpan& s : wet.spans) {
    spans.push_back({s.startMs, s.endMs});
  }
  nlohmann::json out = {{"curve", wet.curve},
                        {"tool", wet.tool},
                        {"stroke_times_ms", spans},
                        {"stroke_count", wet.estimate.strokeCount},
                        {"estimate_px", splineJson(wet.estimate.curve)}};
  if (!wet.connectable.empty()) {
    out["connects_to"] = wet.connectable;
  }
  if (wet.plane) {
    const Vec3& p = wet.plane->point;
    const Vec3& n = wet.plane->normal;
    out["plane"] = {{"point", {p.x(), p.y(), p.z()}}, {"normal", {n.x(), n.y(), n.z()}}};
  }
  return out;
}

std::vector<document::Id> referencesOf(const WetCurve& wet) {
  return {wet.curve};
}

nlohmann::json toJson(const StrokeCurves& curves) {
  nlohmann::json out = nlohmann::json::array();
  for (const Polyline3& c : curves.curves) {
    nlohmann::json line = nlohmann::json::array();
    for (const Vec3& p : c) {
      line.push_back({p.x(), p.y(), p.z()});
    }
    out.push_back(std::move(line));
  }
  return out;
}

nlohmann::json toJson(const WorldSpline& spline) {
  return splineJson(spline.spline);
}

}  // namespace skein::tools::ink
