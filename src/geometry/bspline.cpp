#include "skein/geometry/bspline.h"

#include "bspline_basis.h"

#include "skein/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace skein::geometry {

namespace detail {

int findSpan(int degree, const std::vector<double>& knots, int count, double t) {
  const auto n = static_cast<std::size_t>(count);
  const auto p = static_cast<std::size_t>(degree);
  if (!(t < knots[n])) {
    return count - 1;
  }
  if (t <= knots[p]) {
    return degree;
  }
  const auto it = std::upper_bound(knots.begin() + static_cast<std::ptrdiff_t>(p) + 1,
                                   knots.begin() + static_cast<std::ptrdiff_t>(n) + 1, t);
  return static_cast<int>(it - knots.begin()) - 1;
}

void basisDerivatives(int span, double t, int degree, const std::vector<double>& knots, int order,
                      BasisRows& ders) {
  constexpr int kSize = kMaxBSplineDegree + 1;
  const int p = degree;
  // Not zeroed (this runs for every sample of every fit): only entries written first are read.
  std::array<std::array<double, kSize>, kSize> ndu;
  std::array<double, kSize> left;
  std::array<double, kSize> right;
  const auto knot = [&knots](int i) { return knots[static_cast<std::size_t>(i)]; };
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knot(span + 1 - j);
    right[j] = knot(span + j) - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) {
    ders[0][j] = ndu[j][p];
  }
  const int n = std::min(order, p);
  std::array<std::array<double, kSize>, 2> a;
  for (int r = 0; r <= p; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= n; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= n; ++k) {
    for (int j = 0; j <= p; ++j) {
      ders[k][j] *= factor;
    }
    factor *= (p - k);
  }
  for (int k = n + 1; k <= order; ++k) {
    for (int j = 0; j <= p; ++j) {
      ders[k][j] = 0.0;
    }
  }
}

}  // namespace detail

namespace {

std::string num(double v) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.17g", v);
  return buffer.data();
}

}  // namespace

template <int Dim>
void BSpline<Dim>::validate() const {
  if (degree < 1 || degree > kMaxBSplineDegree) {
    throw InputError("B-spline: expected a degree from 1 to " + std::to_string(kMaxBSplineDegree) +
                     ", found " + std::to_string(degree));
  }
  const auto p = static_cast<std::size_t>(degree);
  if (controlPoints.size() < p + 1) {
    throw InputError("B-spline: expected at least degree + 1 = " + std::to_string(p + 1) +
                     " control points, found " + std::to_string(controlPoints.size()));
  }
  if (knots.size() != controlPoints.size() + p + 1) {
    throw InputError("B-spline: expected control points + degree + 1 = " +
                     std::to_string(controlPoints.size() + p + 1) + " knots, found " +
                     std::to_string(knots.size()));
  }
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) {
      throw InputError("B-spline: knot " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && knots[i] < knots[i - 1]) {
      throw InputError("B-spline: knots must be non-decreasing, found knot " + std::to_string(i) +
                       " = " + num(knots[i]) + " after " + num(knots[i - 1]));
    }
  }
  for (std::size_t i = 1; i <= p; ++i) {
    if (knots[i] != knots[0] || knots[knots.size() - 1 - i] != knots.back()) {
      throw InputError("B-spline: expected clamped ends (the first and the last degree + 1 = " +
                       std::to_string(p + 1) + " knots equal), found knots " + num(knots[0]) +
                       ".." + num(knots[p]) + " and " + num(knots[knots.size() - 1 - p]) + ".." +
                       num(knots.back()));
    }
  }
  if (!(knots.back() > knots.front())) {
    throw InputError("B-spline: expected a non-empty parameter range, found [" +
                     num(knots.front()) + ", " + num(knots.back()) + "]");
  }
  std::size_t run = 1;
  for (std::size_t i = p + 2; i + p + 1 < knots.size(); ++i) {
    run = knots[i] == knots[i - 1] ? run + 1 : 1;
    if (run > p) {
      throw InputError("B-spline: interior knot " + num(knots[i]) + " repeated more than degree " +
                       std::to_string(p) + " times");
    }
  }
  if (knots[p + 1] == knots[p] || knots[knots.size() - p - 2] == knots.back()) {
    throw InputError("B-spline: an end knot is repeated more than degree + 1 times");
  }
  for (std::size_t i = 0; i < controlPoints.size(); ++i) {
    if (!controlPoints[i].allFinite()) {
      throw InputError("B-spline: control point " + std::to_string(i) + " is not finite");
    }
  }
}

template <int Dim>
typename BSpline<Dim>::Point BSpline<Dim>::evaluate(double t) const {
  const int count = static_cast<int>(controlPoints.size());
  t = std::clamp(t, startParameter(), endParameter());
  const int k = detail::findSpan(degree, knots, count, t);
  const int p = degree;
  std::array<Point, kMaxBSplineDegree + 1> d;
  for (int j = 0; j <= p; ++j) {
    d[j] = controlPoints[static_cast<std::size_t>(j + k - p)];
  }
  for (int r = 1; r <= p; ++r) {
    for (int j = p; j >= r; --j) {
      const double lo = knots[static_cast<std::size_t>(j + k - p)];
      const double hi = knots[static_cast<std::size_t>(j + 1 + k - r)];
      const double alpha = hi > lo ? (t - lo) / (hi - lo) : 0.0;
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[p];
}

template <int Dim>
std::vector<typename BSpline<Dim>::Point> BSpline<Dim>::derivatives(double t, int upTo) const {
  const int count = static_cast<int>(controlPoints.size());
  t = std::clamp(t, startParameter(), endParameter());
  const int k = detail::findSpan(degree, knots, count, t);
  std::vector<Point> out(static_cast<std::size_t>(upTo) + 1, Point::Zero());
  const int order = std::min(upTo, degree);
  detail::BasisRows ders;
  detail::basisDerivatives(k, t, degree, knots, order, ders);
  for (int r = 0; r <= order; ++r) {
    for (int j = 0; j <= degree; ++j) {
      out[static_cast<std::size_t>(r)] +=
          ders[r][j] *
          controlPoints[static_cast<std::size_t>(k - degree) + static_cast<std::size_t>(j)];
    }
  }
  return out;
}

template <int Dim>
typename BSpline<Dim>::Point BSpline<Dim>::derivative(double t, int order) const {
  return derivatives(t, order).back();
}

template <int Dim>
std::vector<typename BSpline<Dim>::Point> BSpline<Dim>::sample(int n) const {
  std::vector<Point> out;
  out.reserve(static_cast<std::size_t>(n));
  const double t0 = startParameter();
  const double t1 = endParameter();
  for (int i = 0; i < n; ++i) {
    out.push_back(evaluate(i + 1 == n ? t1 : t0 + (t1 - t0) * i / (n - 1)));
  }
  return out;
}

namespace {

// The distance from p to the segment [a, b].
template <typename Point>
double segmentDistance(const Point& p, const Point& a, const Point& b) {
  const Point ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

}  // namespace

template <int Dim>
std::vector<typename BSpline<Dim>::Point> BSpline<Dim>::polyline(double tolerance) const {
  std::vector<Point> out;
  out.push_back(evaluate(startParameter()));
  struct Piece {
    double t0;
    double t1;
    Point a;
    Point b;
    int depth;
  };
  std::vector<Piece> stack;
  const auto p = static_cast<std::size_t>(degree);
  for (std::size_t i = p; i + p + 1 < knots.size(); ++i) {
    if (!(knots[i + 1] > knots[i])) {
      continue;
    }
    // Four starting pieces per span, so that an S within one span is not missed.
    constexpr int kStart = 4;
    for (int q = kStart - 1; q >= 0; --q) {
      const double t0 = knots[i] + (knots[i + 1] - knots[i]) * q / kStart;
      const double t1 =
          q + 1 == kStart ? knots[i + 1] : knots[i] + (knots[i + 1] - knots[i]) * (q + 1) / kStart;
      stack.push_back({t0, t1, evaluate(t0), evaluate(t1), 0});
    }
    while (!stack.empty()) {
      const Piece piece = stack.back();
      stack.pop_back();
      const double tm = 0.5 * (piece.t0 + piece.t1);
      const Point m = evaluate(tm);
      const double error = std::max(
          {segmentDistance(m, piece.a, piece.b),
           segmentDistance(evaluate(0.75 * piece.t0 + 0.25 * piece.t1), piece.a, piece.b),
           segmentDistance(evaluate(0.25 * piece.t0 + 0.75 * piece.t1), piece.a, piece.b)});
      if (error > tolerance && piece.depth < 20) {
        stack.push_back({tm, piece.t1, m, piece.b, piece.depth + 1});
        stack.push_back({piece.t0, tm, piece.a, m, piece.depth + 1});
      } else {
        out.push_back(piece.b);
      }
    }
  }
  return out;
}

template <int Dim>
bool BSpline<Dim>::operator==(const BSpline& other) const {
  if (degree != other.degree || knots != other.knots ||
      controlPoints.size() != other.controlPoints.size()) {
    return false;
  }
  for (std::size_t i = 0; i < controlPoints.size(); ++i) {
    if (controlPoints[i] != other.controlPoints[i]) {
      return false;
    }
  }
  return true;
}

template <int Dim>
BSpline<Dim> clampedUniformBSpline(int degree, std::vector<VecN<Dim>> controlPoints, double t0,
                                   double t1) {
  BSpline<Dim> c;
  c.degree = degree;
  const int n = static_cast<int>(controlPoints.size());
  const int spans = n - degree;
  for (int i = 0; i <= degree; ++i) {
    c.knots.push_back(t0);
  }
  for (int i = 1; i < spans; ++i) {
    c.knots.push_back(t0 + (t1 - t0) * i / spans);
  }
  for (int i = 0; i <= degree; ++i) {
    c.knots.push_back(t1);
  }
  c.controlPoints = std::move(controlPoints);
  return c;
}

template <int Dim>
BSpline<Dim> insertKnot(const BSpline<Dim>& curve, double t, int times) {
  curve.validate();
  if (!(t > curve.startParameter() && t < curve.endParameter())) {
    throw InputError("knot insertion: expected a parameter inside (" + num(curve.startParameter()) +
                     ", " + num(curve.endParameter()) + "), found " + num(t));
  }
  const int p = curve.degree;
  const auto multiplicity = std::count(curve.knots.begin(), curve.knots.end(), t);
  if (multiplicity + times > p) {
    throw InputError("knot insertion: knot " + num(t) + " would be repeated " +
                     std::to_string(multiplicity + times) + " times, more than degree " +
                     std::to_string(p));
  }
  BSpline<Dim> c = curve;
  for (int n = 0; n < times; ++n) {
    const int count = static_cast<int>(c.controlPoints.size());
    const int k = detail::findSpan(p, c.knots, count, t);
    std::vector<VecN<Dim>> q;
    q.reserve(c.controlPoints.size() + 1);
    for (int i = 0; i <= count; ++i) {
      const auto at = [&c](int j) { return c.controlPoints[static_cast<std::size_t>(j)]; };
      if (i <= k - p) {
        q.push_back(at(i));
      } else if (i > k) {
        q.push_back(at(i - 1));
      } else {
        const double lo = c.knots[static_cast<std::size_t>(i)];
        const double hi = c.knots[static_cast<std::size_t>(i) + static_cast<std::size_t>(p)];
        const double alpha = (t - lo) / (hi - lo);
        q.push_back(alpha * at(i) + (1.0 - alpha) * at(i - 1));
      }
    }
    c.knots.insert(c.knots.begin() + k + 1, t);
    c.controlPoints = std::move(q);
  }
  return c;
}

template <int Dim>
std::vector<CubicBezier<Dim>> toCubicBeziers(const BSpline<Dim>& curve) {
  curve.validate();
  const int p = curve.degree;
  if (p > 3) {
    throw InputError("cubic Bézier conversion: expected a degree from 1 to 3, found " +
                     std::to_string(p));
  }
  BSpline<Dim> c = curve;
  std::vector<double> interior;
  for (std::size_t i = static_cast<std::size_t>(p) + 1;
       i + static_cast<std::size_t>(p) + 1 < curve.knots.size(); ++i) {
    if (interior.empty() || interior.back() != curve.knots[i]) {
      interior.push_back(curve.knots[i]);
    }
  }
  for (const double t : interior) {
    const auto m = static_cast<int>(std::count(c.knots.begin(), c.knots.end(), t));
    if (m < p) {
      c = insertKnot(c, t, p - m);
    }
  }
  std::vector<CubicBezier<Dim>> out;
  const std::size_t segments = (c.controlPoints.size() - 1) / static_cast<std::size_t>(p);
  for (std::size_t s = 0; s < segments; ++s) {
    const auto at = [&c, p, s](int j) {
      return c.controlPoints[s * static_cast<std::size_t>(p) + static_cast<std::size_t>(j)];
    };
    CubicBezier<Dim> b;
    if (p == 3) {
      b.points = {at(0), at(1), at(2), at(3)};
    } else if (p == 2) {
      b.points = {at(0), (at(0) + 2.0 * at(1)) / 3.0, (2.0 * at(1) + at(2)) / 3.0, at(2)};
    } else {
      b.points = {at(0), (2.0 * at(0) + at(1)) / 3.0, (at(0) + 2.0 * at(1)) / 3.0, at(1)};
    }
    b.startParameter = s == 0 ? c.startParameter() : interior[s - 1];
    b.endParameter = s + 1 == segments ? c.endParameter() : interior[s];
    out.push_back(b);
  }
  return out;
}

template struct BSpline<2>;
template struct BSpline<3>;
template BSpline<2> clampedUniformBSpline(int, std::vector<VecN<2>>, double, double);
template BSpline<3> clampedUniformBSpline(int, std::vector<VecN<3>>, double, double);
template BSpline<2> insertKnot(const BSpline<2>&, double, int);
template BSpline<3> insertKnot(const BSpline<3>&, double, int);
template std::vector<CubicBezier<2>> toCubicBeziers(const BSpline<2>&);
template std::vector<CubicBezier<3>> toCubicBeziers(const BSpline<3>&);

}  // namespace skein::geometry
