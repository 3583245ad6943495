#include "skein/geometry/stroke_average.h"

#include "skein/geometry/arc_length.h"

#include "skein/error.h"
#include "skein/geometry/smoothstep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace skein::geometry {

namespace {

// A dense polyline of a curve with the arc length at each vertex.
template <int Dim>
struct ArcPolyline {
  PolylineN<Dim> points;
  std::vector<double> arc;

  explicit ArcPolyline(PolylineN<Dim> p) : points(std::move(p)), arc(cumulativeArcLength(points)) {}

  double length() const { return arc.back(); }

  // The point at arc length s (clamped).
  VecN<Dim> at(double s) const { return pointAtArcLength(points, arc, s); }

  // The arc length of the closest point to p (the first one on a tie).
  double project(const VecN<Dim>& p) const {
    double best = std::numeric_limits<double>::infinity();
    double bestArc = 0.0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const VecN<Dim> ab = points[i + 1] - points[i];
      const double len2 = ab.squaredNorm();
      const double f = len2 > 0.0 ? std::clamp((p - points[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const double d = (p - (points[i] + f * ab)).squaredNorm();
      if (d < best) {
        best = d;
        bestArc = arc[i] + f * (arc[i + 1] - arc[i]);
      }
    }
    return bestArc;
  }

  ArcPolyline reversed() const {
    return ArcPolyline(PolylineN<Dim>(points.rbegin(), points.rend()));
  }
};

void checkOptions(const StrokeAverageOptions& o) {
  if (!(o.decay > 0.0 && o.decay <= 1.0)) {
    throw InputError("stroke average: expected decay in (0, 1], found " + std::to_string(o.decay));
  }
  if (!(o.blendLength > 0.0) || !(o.endSnap >= 0.0) || !(o.sampleSpacing > 0.0) ||
      !(o.refitTolerance > 0.0) || !(o.maxDistance > 0.0)) {
    throw InputError(
        "stroke average: expected blendLength, maxDistance, sampleSpacing and refitTolerance > 0 "
        "and endSnap >= 0");
  }
}

template <int Dim>
ArcPolyline<Dim> dense(const BSpline<Dim>& curve, const StrokeAverageOptions& o) {
  return ArcPolyline<Dim>(curve.polyline(0.01 * o.sampleSpacing));
}

// The alignment, with the stroke's polyline turned to run the estimate's way.
template <int Dim>
StrokeAlignment align(const ArcPolyline<Dim>& e, ArcPolyline<Dim>& c,
                      const StrokeAverageOptions& o) {
  StrokeAlignment al;
  constexpr int kProbes = 9;
  double trend = 0.0;
  double previous = e.project(c.at(0.0));
  for (int k = 1; k < kProbes; ++k) {
    const double current = e.project(c.at(c.length() * k / (kProbes - 1)));
    trend += current - previous;
    previous = current;
  }
  if (trend < 0.0) {
    al.reversed = true;
    c = c.reversed();
  }
  al.estimateLength = e.length();
  al.strokeLength = c.length();
  const double a = e.project(c.points.front());
  const double b = e.project(c.points.back());
  const double c0 = c.project(e.points.front());
  const double c1 = c.project(e.points.back());
  if (a <= o.endSnap && c0 <= o.endSnap) {
    al.estimateStart = 0.0;
    al.strokeStart = 0.0;
  } else if (a > c0) {
    al.estimateStart = a;
    al.strokeStart = 0.0;
  } else {
    al.estimateStart = 0.0;
    al.strokeStart = c0;
    al.extendsStart = true;
  }
  const double restE = e.length() - b;
  const double restC = c.length() - c1;
  if (restE <= o.endSnap && restC <= o.endSnap) {
    al.estimateEnd = e.length();
    al.strokeEnd = c.length();
  } else if (restE > restC) {
    al.estimateEnd = b;
    al.strokeEnd = c.length();
  } else {
    al.estimateEnd = e.length();
    al.strokeEnd = c1;
    al.extendsEnd = true;
  }
  if (al.overlaps()) {
    constexpr int kPairs = 32;
    double sum = 0.0;
    for (int k = 0; k <= kPairs; ++k) {
      const double f = static_cast<double>(k) / kPairs;
      sum += (e.at(al.estimateStart + f * (al.estimateEnd - al.estimateStart)) -
              c.at(al.strokeStart + f * (al.strokeEnd - al.strokeStart)))
                 .norm();
    }
    al.meanDistance = sum / (kPairs + 1);
  }
  return al;
}

// The weight profile value at arc length s of a curve of the given length.
double weightAt(const std::vector<double>& weights, double s, double length) {
  const double x = std::clamp(length > 0.0 ? s / length : 0.0, 0.0, 1.0) *
                   static_cast<double>(weights.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), weights.size() - 2);
  const double f = x - static_cast<double>(i);
  return (1.0 - f) * weights[i] + f * weights[i + 1];
}

}  // namespace

template <int Dim>
StrokeAlignment alignStroke(const BSpline<Dim>& estimate, const BSpline<Dim>& stroke,
                            const StrokeAverageOptions& options) {
  checkOptions(options);
  const ArcPolyline<Dim> e = dense(estimate, options);
  ArcPolyline<Dim> c = dense(stroke, options);
  return align(e, c, options);
}

template <int Dim>
StrokeEstimate<Dim> startEstimate(const PolylineN<Dim>& stroke,
                                  const StrokeAverageOptions& options) {
  checkOptions(options);
  StrokeEstimate<Dim> out;
  out.curve = fitCurve(stroke, options.fit).curve;
  out.weights = {1.0, 1.0};
  out.strokeCount = 1;
  return out;
}

template <int Dim>
StrokeEstimate<Dim> refineEstimate(const StrokeEstimate<Dim>& estimate,
                                   const PolylineN<Dim>& stroke,
                                   const StrokeAverageOptions& options) {
  checkOptions(options);
  return refineEstimateWithCurve(estimate, fitCurve(stroke, options.fit).curve, options);
}

template <int Dim>
StrokeEstimate<Dim> refineEstimateWithCurve(const StrokeEstimate<Dim>& estimate,
                                            const BSpline<Dim>& strokeCurve,
                                            const StrokeAverageOptions& options) {
  checkOptions(options);
  estimate.curve.validate();
  if (estimate.weights.size() < 2) {
    throw InputError("stroke average: expected at least 2 estimate weights, found " +
                     std::to_string(estimate.weights.size()));
  }
  strokeCurve.validate();
  const ArcPolyline<Dim> e = dense(estimate.curve, options);
  ArcPolyline<Dim> c = dense(strokeCurve, options);
  const StrokeAlignment al = align(e, c, options);
  if (!al.overlaps()) {
    throw InputError("stroke average: the stroke does not overlap the estimate");
  }
  if (al.meanDistance > options.maxDistance) {
    throw InputError("stroke average: the stroke lies " + std::to_string(al.meanDistance) +
                     " from the estimate on average, more than maxDistance " +
                     std::to_string(options.maxDistance));
  }
  const double le = e.length();
  const double lc = c.length();
  const double blend = std::min({options.blendLength, (al.estimateEnd - al.estimateStart) / 3.0,
                                 (al.strokeEnd - al.strokeStart) / 3.0});
  const bool strokeStartsInside = al.estimateStart > 0.0;
  const bool strokeEndsInside = al.estimateEnd < le;
  const auto taperE = [&](double s) {
    return (al.extendsStart ? smoothstep(s / blend) : 1.0) *
           (al.extendsEnd ? smoothstep((le - s) / blend) : 1.0);
  };
  const auto taperC = [&](double s) {
    return (strokeStartsInside ? smoothstep(s / blend) : 1.0) *
           (strokeEndsInside ? smoothstep((lc - s) / blend) : 1.0);
  };
  const auto oldWeight = [&](double s) {
    return options.decay * weightAt(estimate.weights, s, le);
  };

  PolylineN<Dim> points;
  std::vector<double> weights;
  const double h = options.sampleSpacing;
  // Before the overlap: the stroke's extension, or the estimate where the stroke starts inside.
  const auto steps = [h](double from, double to) {
    return std::max(0, static_cast<int>(std::ceil((to - from) / h)));
  };
  if (al.extendsStart) {
    const int m = steps(0.0, al.strokeStart);
    for (int i = 0; i < m; ++i) {
      points.push_back(c.at(al.strokeStart * i / m));
      weights.push_back(1.0);
    }
  } else if (strokeStartsInside) {
    const int m = steps(0.0, al.estimateStart);
    for (int i = 0; i < m; ++i) {
      const double s = al.estimateStart * i / m;
      points.push_back(e.at(s));
      weights.push_back(oldWeight(s));
    }
  }
  // The overlap, with corresponding points at proportional arc lengths.
  const int m = std::max(2, steps(al.estimateStart, al.estimateEnd) + 1);
  for (int i = 0; i < m; ++i) {
    const double f = static_cast<double>(i) / (m - 1);
    const double s = al.estimateStart + f * (al.estimateEnd - al.estimateStart);
    const double sc = al.strokeStart + f * (al.strokeEnd - al.strokeStart);
    const double we = oldWeight(s) * taperE(s);
    const double wc = taperC(sc);
    const double total = we + wc;
    points.push_back(total > 0.0 ? VecN<Dim>((we * e.at(s) + wc * c.at(sc)) / total) : e.at(s));
    weights.push_back(total);
  }
  // After the overlap.
  if (al.extendsEnd) {
    const int k = steps(al.strokeEnd, lc);
    for (int i = 1; i <= k; ++i) {
      points.push_back(c.at(al.strokeEnd + (lc - al.strokeEnd) * i / k));
      weights.push_back(1.0);
    }
  } else if (strokeEndsInside) {
    const int k = steps(al.estimateEnd, le);
    for (int i = 1; i <= k; ++i) {
      const double s = al.estimateEnd + (le - al.estimateEnd) * i / k;
      points.push_back(e.at(s));
      weights.push_back(oldWeight(s));
    }
  }

  CurveFitOptions refit = options.fit;
  refit.tolerance = options.refitTolerance;
  StrokeEstimate<Dim> out;
  out.curve = fitCurve(points, refit).curve;
  out.strokeCount = estimate.strokeCount + 1;
  // The weights at evenly spaced arc lengths of the averaged points.
  const ArcPolyline<Dim> averaged(points);
  const std::size_t count = std::clamp<std::size_t>(points.size(), 2, 257);
  std::size_t j = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double s = averaged.length() * static_cast<double>(i) / static_cast<double>(count - 1);
    while (j + 2 < averaged.arc.size() && averaged.arc[j + 1] < s) {
      ++j;
    }
    const double span = averaged.arc[j + 1] - averaged.arc[j];
    const double f = span > 0.0 ? std::clamp((s - averaged.arc[j]) / span, 0.0, 1.0) : 0.0;
    out.weights.push_back(std::max(1e-12, (1.0 - f) * weights[j] + f * weights[j + 1]));
  }
  return out;
}

template <int Dim>
StrokeEstimate<Dim> averageStrokes(const std::vector<PolylineN<Dim>>& strokes,
                                   const StrokeAverageOptions& options) {
  if (strokes.empty()) {
    throw InputError("stroke average: expected at least one stroke, found none");
  }
  StrokeEstimate<Dim> estimate = startEstimate(strokes.front(), options);
  for (std::size_t i = 1; i < strokes.size(); ++i) {
    try {
      estimate = refineEstimate(estimate, strokes[i], options);
    } catch (const InputError& error) {
      throw withContext("stroke " + std::to_string(i), error);
    }
  }
  return estimate;
}

template StrokeAlignment alignStroke(const BSpline<2>&, const BSpline<2>&,
                                     const StrokeAverageOptions&);
template StrokeAlignment alignStroke(const BSpline<3>&, const BSpline<3>&,
                                     const StrokeAverageOptions&);
template StrokeEstimate<2> startEstimate(const PolylineN<2>&, const StrokeAverageOptions&);
template StrokeEstimate<3> startEstimate(const PolylineN<3>&, const StrokeAverageOptions&);
template StrokeEstimate<2> refineEstimateWithCurve(const StrokeEstimate<2>&, const BSpline<2>&,
                                                   const StrokeAverageOptions&);
template StrokeEstimate<3> refineEstimateWithCurve(const StrokeEstimate<3>&, const BSpline<3>&,
                                                   const StrokeAverageOptions&);
template StrokeEstimate<2> refineEstimate(const StrokeEstimate<2>&, const PolylineN<2>&,
                                          const StrokeAverageOptions&);
template StrokeEstimate<3> refineEstimate(const StrokeEstimate<3>&, const PolylineN<3>&,
                                          const StrokeAverageOptions&);
template StrokeEstimate<2> averageStrokes(const std::vector<PolylineN<2>>&,
                                          const StrokeAverageOptions&);
template StrokeEstimate<3> averageStrokes(const std::vector<PolylineN<3>>&,
                                          const StrokeAverageOptions&);

}  // namespace skein::geometry
