#include "skein/geometry/curve_splice.h"

#include "skein/geometry/arc_length.h"

#include "bspline_basis.h"
#include "skein/error.h"
#include "skein/geometry/smoothstep.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

namespace skein::geometry {

namespace {

constexpr int kSplineDegree = 3;

void checkOptions(const CurveSpliceOptions& o) {
  if (!(o.blendLength > 0.0) || !(o.sampleSpacing > 0.0) || !(o.spanLength > 0.0) ||
      !(o.tolerance > 0.0)) {
    throw InputError(
        "curve splice: expected blendLength, sampleSpacing, spanLength and tolerance > 0");
  }
  if (!(o.maxBlendShare > 0.0 && o.maxBlendShare <= 0.5)) {
    throw InputError("curve splice: expected maxBlendShare in (0, 0.5], found " +
                     std::to_string(o.maxBlendShare));
  }
  if (o.maxControlPoints < 4) {
    throw InputError("curve splice: expected maxControlPoints >= 4, found " +
                     std::to_string(o.maxControlPoints));
  }
}

template <int Dim>
void checkKept(const KeptPart<Dim>& kept, const char* which) {
  if (kept.curve == nullptr) {
    throw InputError(std::string("curve splice: the ") + which + " has no curve");
  }
  kept.curve->validate();
  if (kept.curve->degree != kSplineDegree) {
    throw InputError(std::string("curve splice: expected a cubic ") + which + ", found degree " +
                     std::to_string(kept.curve->degree));
  }
  if (!std::isfinite(kept.parameter)) {
    throw InputError(std::string("curve splice: the ") + which + "'s parameter is not finite");
  }
}

// A polyline with the arc length at each vertex; at(s) interpolates.
template <int Dim>
struct ArcPoints {
  PolylineN<Dim> points;
  std::vector<double> arc;

  explicit ArcPoints(const PolylineN<Dim>& input) {
    for (const VecN<Dim>& p : input) {
      if (!p.allFinite()) {
        throw InputError("curve splice: the new part has a non-finite point");
      }
      if (points.empty() || (p - points.back()).norm() > 0.0) {
        arc.push_back(points.empty() ? 0.0 : arc.back() + (p - points.back()).norm());
        points.push_back(p);
      }
    }
    if (points.size() < 2) {
      throw InputError("curve splice: expected a new part of at least 2 distinct points, found " +
                       std::to_string(points.size()));
    }
  }
  double length() const { return arc.back(); }
  VecN<Dim> at(double s) const { return pointAtArcLength(points, arc, s); }
};

// A kept curve continued past its ends along its end tangents, walked at unit speed from the
// junction (s = 0 there; s > 0 away from the kept part for a head, s < 0 for a tail).
template <int Dim>
struct Continuation {
  const BSpline<Dim>* curve = nullptr;
  double junction = 0.0;
  double speed = 1.0;  // |C'(junction)|

  VecN<Dim> at(double s) const {
    const double t = junction + s / speed;
    const double lo = curve->startParameter();
    const double hi = curve->endParameter();
    if (t > hi) {
      return curve->evaluate(hi) + (t - hi) * curve->derivative(hi);
    }
    if (t < lo) {
      return curve->evaluate(lo) + (t - lo) * curve->derivative(lo);
    }
    return curve->evaluate(t);
  }
};

// The fixed end of the fitted part at a junction: its point and its derivative there.
template <int Dim>
struct JunctionEnd {
  VecN<Dim> point;
  VecN<Dim> derivative;
};

// The cubic B-spline over [0, length] with `spans` uniform spans through `points` at parameters
// `u` (least squares), its first (last) two control points fixed by `start` (`end`) when given.
template <int Dim>
BSpline<Dim> fitPart(const PolylineN<Dim>& points, const std::vector<double>& u, double length,
                     int spans, const std::optional<JunctionEnd<Dim>>& start,
                     const std::optional<JunctionEnd<Dim>>& end) {
  BSpline<Dim> out;
  out.degree = kSplineDegree;
  const int count = spans + kSplineDegree;
  for (int i = 0; i <= kSplineDegree; ++i) {
    out.knots.push_back(0.0);
  }
  for (int i = 1; i < spans; ++i) {
    out.knots.push_back(length * i / spans);
  }
  for (int i = 0; i <= kSplineDegree; ++i) {
    out.knots.push_back(length);
  }
  const double h = length / spans;
  std::vector<bool> fixed(static_cast<std::size_t>(count), false);
  out.controlPoints.assign(static_cast<std::size_t>(count), VecN<Dim>::Zero());
  if (start) {
    out.controlPoints[0] = start->point;
    out.controlPoints[1] = start->point + (h / kSplineDegree) * start->derivative;
    fixed[0] = fixed[1] = true;
  }
  if (end) {
    const auto last = static_cast<std::size_t>(count - 1);
    out.controlPoints[last] = end->point;
    out.controlPoints[last - 1] = end->point - (h / kSplineDegree) * end->derivative;
    fixed[last] = fixed[last - 1] = true;
  }
  std::vector<int> unknown(static_cast<std::size_t>(count), -1);
  int free = 0;
  for (int i = 0; i < count; ++i) {
    if (!fixed[static_cast<std::size_t>(i)]) {
      unknown[static_cast<std::size_t>(i)] = free++;
    }
  }
  if (free == 0) {
    return out;
  }
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(free, free);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(free, Dim);
  detail::BasisRows rows{};
  for (std::size_t j = 0; j < points.size(); ++j) {
    const int span = detail::findSpan(kSplineDegree, out.knots, count, u[j]);
    detail::basisDerivatives(span, u[j], kSplineDegree, out.knots, 0, rows);
    VecN<Dim> target = points[j];
    for (int a = 0; a <= kSplineDegree; ++a) {
      const int i = span - kSplineDegree + a;
      if (fixed[static_cast<std::size_t>(i)]) {
        target -=
            rows[0][static_cast<std::size_t>(a)] * out.controlPoints[static_cast<std::size_t>(i)];
      }
    }
    for (int a = 0; a <= kSplineDegree; ++a) {
      const auto first = static_cast<std::size_t>(span - kSplineDegree);
      const int ia = unknown[first + static_cast<std::size_t>(a)];
      if (ia < 0) {
        continue;
      }
      const double na = rows[0][static_cast<std::size_t>(a)];
      rhs.row(ia) += na * target.transpose();
      for (int b = 0; b <= kSplineDegree; ++b) {
        const int ib = unknown[first + static_cast<std::size_t>(b)];
        if (ib >= 0) {
          normal(ia, ib) += na * rows[0][static_cast<std::size_t>(b)];
        }
      }
    }
  }
  // A faint second-difference energy on the control polygon keeps spans without samples defined.
  const double lambda = 1e-8 * static_cast<double>(points.size());
  for (int i = 1; i + 1 < count; ++i) {
    const std::array<int, 3> idx = {i - 1, i, i + 1};
    const std::array<double, 3> c = {1.0, -2.0, 1.0};
    for (std::size_t a = 0; a < 3; ++a) {
      const int ia = unknown[static_cast<std::size_t>(idx[a])];
      if (ia < 0) {
        continue;
      }
      for (std::size_t b = 0; b < 3; ++b) {
        const int ib = unknown[static_cast<std::size_t>(idx[b])];
        const double w = lambda * c[a] * c[b];
        if (ib >= 0) {
          normal(ia, ib) += w;
        } else {
          rhs.row(ia) -= w * out.controlPoints[static_cast<std::size_t>(idx[b])].transpose();
        }
      }
    }
  }
  const Eigen::MatrixXd x = normal.ldlt().solve(rhs);
  for (int i = 0; i < count; ++i) {
    const int k = unknown[static_cast<std::size_t>(i)];
    if (k >= 0) {
      out.controlPoints[static_cast<std::size_t>(i)] = x.row(k).transpose();
    }
  }
  return out;
}

// a followed by b, where b starts at a's end parameter and first control point (knot there of
// multiplicity 3).
template <int Dim>
BSpline<Dim> join(const BSpline<Dim>& a, const BSpline<Dim>& b) {
  BSpline<Dim> out = a;
  out.knots.pop_back();
  out.knots.insert(out.knots.end(), b.knots.begin() + kSplineDegree + 1, b.knots.end());
  out.controlPoints.insert(out.controlPoints.end(), b.controlPoints.begin() + 1,
                           b.controlPoints.end());
  return out;
}

template <int Dim>
BSpline<Dim> shifted(BSpline<Dim> c, double by) {
  for (double& k : c.knots) {
    k += by;
  }
  return c;
}

}  // namespace

template <int Dim>
BSpline<Dim> splitHead(const BSpline<Dim>& curve, double t) {
  const auto m = std::count(curve.knots.begin(), curve.knots.end(), t);
  const BSpline<Dim> c =
      m < kSplineDegree ? insertKnot(curve, t, kSplineDegree - static_cast<int>(m)) : curve;
  const auto first =
      static_cast<std::size_t>(std::find(c.knots.begin(), c.knots.end(), t) - c.knots.begin());
  BSpline<Dim> out;
  out.degree = kSplineDegree;
  out.knots.assign(c.knots.begin(), c.knots.begin() + static_cast<std::ptrdiff_t>(first));
  out.knots.insert(out.knots.end(), kSplineDegree + 1, t);
  out.controlPoints.assign(c.controlPoints.begin(),
                           c.controlPoints.begin() + static_cast<std::ptrdiff_t>(first));
  return out;
}

template <int Dim>
BSpline<Dim> splitTail(const BSpline<Dim>& curve, double t) {
  const auto m = std::count(curve.knots.begin(), curve.knots.end(), t);
  const BSpline<Dim> c =
      m < kSplineDegree ? insertKnot(curve, t, kSplineDegree - static_cast<int>(m)) : curve;
  const auto first =
      static_cast<std::size_t>(std::find(c.knots.begin(), c.knots.end(), t) - c.knots.begin());
  BSpline<Dim> out;
  out.degree = kSplineDegree;
  out.knots.assign(kSplineDegree + 1, t);
  out.knots.insert(out.knots.end(),
                   c.knots.begin() + static_cast<std::ptrdiff_t>(first + kSplineDegree),
                   c.knots.end());
  out.controlPoints.assign(c.controlPoints.begin() + static_cast<std::ptrdiff_t>(first - 1),
                           c.controlPoints.end());
  return out;
}

template <int Dim>
BSpline<Dim> reversed(const BSpline<Dim>& curve) {
  BSpline<Dim> out;
  out.degree = curve.degree;
  const double sum = curve.startParameter() + curve.endParameter();
  for (auto it = curve.knots.rbegin(); it != curve.knots.rend(); ++it) {
    out.knots.push_back(sum - *it);
  }
  out.controlPoints.assign(curve.controlPoints.rbegin(), curve.controlPoints.rend());
  return out;
}

namespace {

// The kept piece of a head (the curve up to its parameter) or a tail (from it), and the junction
// there: its point and derivative. Throws InputError when the curve has no tangent there.
template <int Dim>
struct KeptJunction {
  std::optional<BSpline<Dim>> piece;  // none when nothing of the curve is kept
  JunctionEnd<Dim> end;
  double parameter = 0.0;  // the junction's parameter on the kept curve, clamped to its range
};

template <int Dim>
KeptJunction<Dim> keptJunction(const KeptPart<Dim>& kept, bool isHead) {
  const char* name = isHead ? "head" : "tail";
  checkKept(kept, name);
  const BSpline<Dim>& c = *kept.curve;
  KeptJunction<Dim> k;
  k.parameter = std::clamp(kept.parameter, c.startParameter(), c.endParameter());
  const double a = k.parameter;
  if (a > c.startParameter() && a < c.endParameter()) {
    k.piece = isHead ? splitHead(c, a) : splitTail(c, a);
  } else if (a == (isHead ? c.endParameter() : c.startParameter())) {
    k.piece = c;
  }
  if (k.piece) {
    k.end.point = isHead ? k.piece->controlPoints.back() : k.piece->controlPoints.front();
    k.end.derivative = k.piece->derivative(a);
  } else {
    k.end.point = c.evaluate(a);
    k.end.derivative = c.derivative(a);
  }
  if (!(k.end.derivative.norm() > 0.0)) {
    throw InputError(std::string("curve splice: the ") + name + " has no tangent at the junction");
  }
  return k;
}

}  // namespace

template <int Dim>
BSpline<Dim> spliceCurves(const std::optional<KeptPart<Dim>>& head, const PolylineN<Dim>& part,
                          const std::optional<KeptPart<Dim>>& tail,
                          const CurveSpliceOptions& options) {
  checkOptions(options);
  const ArcPoints<Dim> p(part);
  std::optional<BSpline<Dim>> headPiece;
  std::optional<BSpline<Dim>> tailPiece;
  std::optional<JunctionEnd<Dim>> start;
  std::optional<JunctionEnd<Dim>> end;
  Continuation<Dim> h;
  Continuation<Dim> t;
  double startParameter = 0.0;
  if (head) {
    const KeptJunction<Dim> k = keptJunction(*head, true);
    headPiece = k.piece;
    start = k.end;
    h = {head->curve, k.parameter, k.end.derivative.norm()};
    startParameter = k.parameter;
  }
  if (tail) {
    const KeptJunction<Dim> k = keptJunction(*tail, false);
    tailPiece = k.piece;
    end = k.end;
    t = {tail->curve, k.parameter, k.end.derivative.norm()};
  }

  // The blended points: the part fading in from the head and out into the tail.
  const double length = p.length();
  const double blend = std::min(options.blendLength, options.maxBlendShare * length);
  const double spacing = std::max(options.sampleSpacing, length / 20000.0);
  const int steps = std::max(8, static_cast<int>(std::ceil(length / spacing)));
  PolylineN<Dim> blended;
  blended.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k) {
    const double s = length * k / steps;
    const double wh = head ? 1.0 - smoothstep(s / blend) : 0.0;
    const double wt = tail ? 1.0 - smoothstep((length - s) / blend) : 0.0;
    VecN<Dim> q = (1.0 - wh - wt) * p.at(s);
    if (wh > 0.0) {
      q += wh * h.at(s);
    }
    if (wt > 0.0) {
      q += wt * t.at(s - length);
    }
    blended.push_back(q);
  }
  if (start) {
    blended.front() = start->point;
  }
  if (end) {
    blended.back() = end->point;
  }
  // Parameters by arc length over a speed that goes from the head's to the tail's, so that the
  // result's speed is continuous at the junctions too (a free end takes the other end's speed).
  const double v0 = start ? h.speed : (end ? t.speed : 1.0);
  const double v1 = end ? t.speed : v0;
  std::vector<double> u(blended.size(), 0.0);
  for (std::size_t k = 1; k < blended.size(); ++k) {
    const double x = (static_cast<double>(k) - 0.5) / static_cast<double>(blended.size() - 1);
    u[k] = u[k - 1] + (blended[k] - blended[k - 1]).norm() / ((1.0 - x) * v0 + x * v1);
  }
  const double partLength = u.back();
  if (!(partLength > 0.0)) {
    throw InputError("curve splice: the blended part has no length");
  }
  // Fit the blend, halving the spans while it is not within tolerance.
  int spans = std::clamp(static_cast<int>(std::ceil(length / options.spanLength)), 1,
                         options.maxControlPoints - kSplineDegree);
  BSpline<Dim> middle;
  for (int pass = 0;; ++pass) {
    middle = fitPart<Dim>(blended, u, partLength, spans, start, end);
    double worst = 0.0;
    for (std::size_t k = 0; k < blended.size(); ++k) {
      worst = std::max(worst, (middle.evaluate(u[k]) - blended[k]).norm());
    }
    if (worst <= options.tolerance || pass == 2 ||
        2 * spans + kSplineDegree > options.maxControlPoints) {
      break;
    }
    spans *= 2;
  }
  BSpline<Dim> out = shifted(middle, startParameter);
  if (headPiece) {
    out = join(*headPiece, out);
  }
  if (tailPiece) {
    out = join(out, shifted(*tailPiece, out.endParameter() - tailPiece->startParameter()));
  }
  out.validate();
  return out;
}

template BSpline<2> spliceCurves(const std::optional<KeptPart<2>>&, const PolylineN<2>&,
                                 const std::optional<KeptPart<2>>&, const CurveSpliceOptions&);
template BSpline<3> spliceCurves(const std::optional<KeptPart<3>>&, const PolylineN<3>&,
                                 const std::optional<KeptPart<3>>&, const CurveSpliceOptions&);
template BSpline<2> splitHead(const BSpline<2>&, double);
template BSpline<3> splitHead(const BSpline<3>&, double);
template BSpline<2> splitTail(const BSpline<2>&, double);
template BSpline<3> splitTail(const BSpline<3>&, double);
template BSpline<2> reversed(const BSpline<2>&);
template BSpline<3> reversed(const BSpline<3>&);

}  // namespace skein::geometry
