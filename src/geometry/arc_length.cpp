#include "skein/geometry/arc_length.h"

#include <algorithm>
#include <cassert>
#include <cstddef>

namespace skein::geometry {

template <int Dim>
std::vector<double> cumulativeArcLength(const PolylineN<Dim>& points) {
  std::vector<double> arc(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    arc[i] = arc[i - 1] + (points[i] - points[i - 1]).norm();
  }
  return arc;
}

template <int Dim>
VecN<Dim> pointAtArcLength(const PolylineN<Dim>& points, const std::vector<double>& arc, double s) {
  assert(!points.empty() && arc.size() == points.size());
  if (!(s > arc.front())) {
    return points.front();
  }
  if (!(s < arc.back())) {
    return points.back();
  }
  // The first vertex beyond s: the piece [i - 1, i] holds s and has a length.
  const auto i =
      static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
  const double f = (s - arc[i - 1]) / (arc[i] - arc[i - 1]);
  return (1.0 - f) * points[i - 1] + f * points[i];
}

template <int Dim>
PolylineN<Dim> equispacedSamples(const PolylineN<Dim>& points, std::size_t count) {
  assert(!points.empty() && count >= 2);
  const std::vector<double> arc = cumulativeArcLength(points);
  PolylineN<Dim> out;
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double s = arc.back() * static_cast<double>(k) / static_cast<double>(count - 1);
    out.push_back(k + 1 == count ? points.back() : pointAtArcLength(points, arc, s));
  }
  return out;
}

template std::vector<double> cumulativeArcLength(const PolylineN<2>&);
template std::vector<double> cumulativeArcLength(const PolylineN<3>&);
template VecN<2> pointAtArcLength(const PolylineN<2>&, const std::vector<double>&, double);
template VecN<3> pointAtArcLength(const PolylineN<3>&, const std::vector<double>&, double);
template PolylineN<2> equispacedSamples(const PolylineN<2>&, std::size_t);
template PolylineN<3> equispacedSamples(const PolylineN<3>&, std::size_t);

}  // namespace skein::geometry
