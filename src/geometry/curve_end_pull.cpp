#include "skein/geometry/curve_end_pull.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace skein::geometry {
namespace {

// Arc-length samples of a spline: this many evenly spaced parameters (its arc length to a
// fraction of a percent for the fair curves that are pulled; the weight needs no more).
constexpr int kArcSamples = 256;

template <int Dim>
void checkTarget(const VecN<Dim>& target, double falloff) {
  if (!allFinite(target)) {
    throw InputError("curve end pull: expected a finite target point; found a non-finite one");
  }
  if (!(falloff > 0.0) || !std::isfinite(falloff)) {
    throw InputError("curve end pull: expected a falloff length > 0; found " +
                     std::to_string(falloff));
  }
}

}  // namespace

double endPullWeight(double s, double falloff) {
  if (!(s < falloff)) {
    return 0.0;
  }
  const double x = std::max(0.0, s) / falloff;
  return 1.0 - x * x * (3.0 - 2.0 * x);
}

template <int Dim>
PolylineN<Dim> pullPolylineEnd(const PolylineN<Dim>& points, CurveEnd end, const VecN<Dim>& target,
                               double falloff) {
  checkTarget<Dim>(target, falloff);
  if (points.size() < 2) {
    throw InputError("curve end pull: expected a polyline of at least 2 points; found " +
                     std::to_string(points.size()));
  }
  for (const VecN<Dim>& p : points) {
    if (!allFinite(p)) {
      throw InputError("curve end pull: expected finite polyline points; found a non-finite one");
    }
  }
  const std::vector<double> arc = cumulativeArcLength<Dim>(points);
  const double length = arc.back();
  const std::size_t last = points.size() - 1;
  const std::size_t pulled = end == CurveEnd::Start ? 0 : last;
  const VecN<Dim> delta = target - points[pulled];
  PolylineN<Dim> out = points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double s = end == CurveEnd::Start ? arc[i] : length - arc[i];
    const double w = endPullWeight(s, falloff);
    if (w > 0.0) {
      out[i] = points[i] + w * delta;
    }
  }
  out[pulled] = target;  // exactly, not to rounding
  return out;
}

template <int Dim>
BSpline<Dim> pullSplineEnd(const BSpline<Dim>& curve, CurveEnd end, const VecN<Dim>& target,
                           double falloff) {
  checkTarget<Dim>(target, falloff);
  curve.validate();
  const double t0 = curve.startParameter();
  const double t1 = curve.endParameter();
  // Cumulative arc length at evenly spaced parameters.
  const PolylineN<Dim> samples = curve.sample(kArcSamples + 1);
  const std::vector<double> arc = cumulativeArcLength<Dim>(samples);
  const double length = arc.back();
  const auto arcAt = [&](double t) {
    const double x = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) * kArcSamples : 0.0;
    const auto i = std::min(static_cast<std::size_t>(x), static_cast<std::size_t>(kArcSamples - 1));
    const double f = x - static_cast<double>(i);
    return (1.0 - f) * arc[i] + f * arc[i + 1];
  };
  const std::size_t n = curve.controlPoints.size();
  const std::size_t pulled = end == CurveEnd::Start ? 0 : n - 1;
  const VecN<Dim> delta = target - curve.controlPoints[pulled];
  BSpline<Dim> out = curve;
  const auto p = static_cast<std::size_t>(curve.degree);
  for (std::size_t i = 0; i < n; ++i) {
    double greville = 0.0;
    for (std::size_t k = 1; k <= p; ++k) {
      greville += curve.knots[i + k];
    }
    greville /= static_cast<double>(p);
    const double s = end == CurveEnd::Start ? arcAt(greville) : length - arcAt(greville);
    const double w = endPullWeight(s, falloff);
    if (w > 0.0) {
      out.controlPoints[i] = curve.controlPoints[i] + w * delta;
    }
  }
  out.controlPoints[pulled] = target;  // clamped: the curve's end, exactly
  return out;
}

template PolylineN<2> pullPolylineEnd(const PolylineN<2>&, CurveEnd, const VecN<2>&, double);
template PolylineN<3> pullPolylineEnd(const PolylineN<3>&, CurveEnd, const VecN<3>&, double);
template BSpline<2> pullSplineEnd(const BSpline<2>&, CurveEnd, const VecN<2>&, double);
template BSpline<3> pullSplineEnd(const BSpline<3>&, CurveEnd, const VecN<3>&, double);

}  // namespace skein::geometry
