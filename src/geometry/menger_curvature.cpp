#include "skein/geometry/menger_curvature.h"

#include <cmath>
#include <cstddef>

namespace skein::geometry {

namespace {

// Twice the area of the triangle a, b, c.
template <int Dim>
double doubleArea(const VecN<Dim>& a, const VecN<Dim>& b, const VecN<Dim>& c) {
  const VecN<Dim> u = b - a;
  const VecN<Dim> v = c - a;
  // |u|^2 |v|^2 - (u.v)^2 = |u x v|^2 in any dimension (Lagrange's identity).
  const double uu = u.squaredNorm();
  const double vv = v.squaredNorm();
  const double uv = u.dot(v);
  const double cross2 = uu * vv - uv * uv;
  return cross2 > 0.0 ? std::sqrt(cross2) : 0.0;
}

}  // namespace

template <int Dim>
double mengerCurvature(const VecN<Dim>& a, const VecN<Dim>& b, const VecN<Dim>& c) {
  const double product = (b - a).norm() * (c - b).norm() * (a - c).norm();
  if (!(product > 0.0)) {
    return 0.0;
  }
  return 2.0 * doubleArea<Dim>(a, b, c) / product;
}

double signedMengerCurvature(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double product = (b - a).norm() * (c - b).norm() * (a - c).norm();
  if (!(product > 0.0)) {
    return 0.0;
  }
  const Vec2 u = b - a;
  const Vec2 v = c - a;
  return 2.0 * (u.x() * v.y() - u.y() * v.x()) / product;
}

template <int Dim>
std::vector<double> mengerCurvatures(const PolylineN<Dim>& points) {
  std::vector<double> out;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    out.push_back(mengerCurvature<Dim>(points[i - 1], points[i], points[i + 1]));
  }
  return out;
}

template <int Dim>
double meanMengerCurvature(const PolylineN<Dim>& points) {
  const std::vector<double> values = mengerCurvatures<Dim>(points);
  if (values.empty()) {
    return 0.0;
  }
  double sum = 0.0;
  for (const double v : values) {
    sum += v;
  }
  return sum / static_cast<double>(values.size());
}

template double mengerCurvature<2>(const VecN<2>&, const VecN<2>&, const VecN<2>&);
template double mengerCurvature<3>(const VecN<3>&, const VecN<3>&, const VecN<3>&);
template std::vector<double> mengerCurvatures<2>(const PolylineN<2>&);
template std::vector<double> mengerCurvatures<3>(const PolylineN<3>&);
template double meanMengerCurvature<2>(const PolylineN<2>&);
template double meanMengerCurvature<3>(const PolylineN<3>&);

}  // namespace skein::geometry
