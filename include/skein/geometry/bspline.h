#pragma once
// Clamped B-spline curves in 2D and 3D (plain data, evaluated by de Boor), and their conversion
// to cubic Bézier segments (Boehm knot insertion) for exporters.

#include "skein/types.h"

#include <array>
#include <vector>

namespace skein::geometry {

// A point or vector with Dim coordinates, in the caller's units.
template <int Dim>
using VecN = Eigen::Matrix<double, Dim, 1>;

// A polyline with Dim coordinates, in the caller's units (pixels for a 2D pen stroke).
template <int Dim>
using PolylineN = std::vector<VecN<Dim>>;

// A 2D polyline (pixels for a pen stroke).
using Polyline2 = PolylineN<2>;

// The highest degree the evaluators support.
inline constexpr int kMaxBSplineDegree = 9;

// A clamped B-spline curve C(t) = sum_i N_{i,degree}(t) P_i over [knots.front(), knots.back()].
// Valid (see validate()) when 1 <= degree <= kMaxBSplineDegree, knots.size() ==
// controlPoints.size() + degree + 1, knots non-decreasing, the first and the last degree + 1
// knots equal (clamped: the curve starts at the first control point and ends at the last), no
// interior knot repeated more than degree times, and everything finite.
template <int Dim>
struct BSpline {
  using Point = VecN<Dim>;

  int degree = 3;
  std::vector<double> knots;
  std::vector<Point> controlPoints;

  // Throws InputError naming the first broken rule and what was found.
  void validate() const;

  // The parameter range [startParameter(), endParameter()]. Precondition: valid.
  double startParameter() const { return knots[static_cast<std::size_t>(degree)]; }
  double endParameter() const { return knots[knots.size() - 1 - static_cast<std::size_t>(degree)]; }

  // The point at parameter t (clamped to the range). Precondition: valid.
  Point evaluate(double t) const;

  // The order-th derivative dC^order/dt^order at t (clamped to the range; zero when order >
  // degree; at an interior knot, the derivative from the right). Precondition: valid, order >= 0.
  Point derivative(double t, int order = 1) const;

  // C(t) and its derivatives up to `upTo` (element k is the k-th). Precondition: valid, upTo >= 0.
  std::vector<Point> derivatives(double t, int upTo) const;

  // n points at evenly spaced parameters, both ends included. Precondition: valid, n >= 2.
  std::vector<Point> sample(int n) const;

  // A polyline through curve points, both ends and every knot included, whose segments stay
  // within `tolerance` (input units) of the curve: adaptive subdivision of each knot span.
  // Precondition: valid, tolerance > 0.
  std::vector<Point> polyline(double tolerance) const;

  // Exact equality of degree, knots and control points.
  bool operator==(const BSpline& other) const;
};

using BSpline2 = BSpline<2>;
using BSpline3 = BSpline<3>;
extern template struct BSpline<2>;
extern template struct BSpline<3>;

// A clamped B-spline with uniform interior knots over [t0, t1]. Precondition: 1 <= degree,
// controlPoints.size() >= degree + 1, t0 < t1.
template <int Dim>
BSpline<Dim> clampedUniformBSpline(int degree, std::vector<VecN<Dim>> controlPoints,
                                   double t0 = 0.0, double t1 = 1.0);

// The same curve with knot t inserted `times` more times (Boehm). Throws InputError when t is
// outside the open range (startParameter, endParameter) or its multiplicity would exceed degree.
template <int Dim>
BSpline<Dim> insertKnot(const BSpline<Dim>& curve, double t, int times = 1);

// One cubic Bézier segment B(s) = sum_k C(3,k) (1-s)^(3-k) s^k points[k], s in [0, 1], standing
// for the spline over parameters [startParameter, endParameter].
template <int Dim>
struct CubicBezier {
  std::array<VecN<Dim>, 4> points;
  double startParameter = 0.0;
  double endParameter = 1.0;
};

// The spline as consecutive cubic Béziers, one per non-empty knot span (interior knots raised to
// full multiplicity; degrees 1 and 2 elevated exactly). Throws InputError when the spline is
// invalid or its degree is above 3.
template <int Dim>
std::vector<CubicBezier<Dim>> toCubicBeziers(const BSpline<Dim>& curve);

}  // namespace skein::geometry
