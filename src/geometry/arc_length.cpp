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

template std::vector<double> cumulativeArcLength(const PolylineN<2>&);
template std::vector<double> cumulativeArcLength(const PolylineN<3>&);
template VecN<2> pointAtArcLength(const PolylineN<2>&, const std::vector<double>&, double);
template VecN<3> pointAtArcLength(const PolylineN<3>&, const std::vector<double>&, double);

}  // namespace skein::geometry
