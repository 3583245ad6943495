#include "skein/document/stroke.h"

#include "skein/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace skein::document {

void Stroke::validate(std::size_t minDistinct) const {
  if (points.size() < std::max<std::size_t>(minDistinct, 1)) {
    throw InputError("stroke: expected at least " +
                     std::to_string(std::max<std::size_t>(minDistinct, 1)) + " points, found " +
                     std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const StrokePoint& p = points[i];
    const std::string where = "stroke point " + std::to_string(i);
    if (!allFinite(p.position)) {
      throw InputError(where + ": expected finite pixel coordinates, found NaN or infinity");
    }
    if (!std::isfinite(p.timeMs)) {
      throw InputError(where + ": expected a finite time in ms, found NaN or infinity");
    }
    if (i > 0 && p.timeMs < points[i - 1].timeMs) {
      throw InputError(where + ": time goes backwards (" + std::to_string(p.timeMs) + " ms after " +
                       std::to_string(points[i - 1].timeMs) + " ms)");
    }
    if (!(p.pressure >= 0.0 && p.pressure <= 1.0)) {
      throw InputError(where + ": expected pressure in [0, 1], found " +
                       std::to_string(p.pressure));
    }
    if (!(p.tilt.cwiseAbs().maxCoeff() <= 1.0)) {
      throw InputError(where + ": expected tilt in [-1, 1], found (" + std::to_string(p.tilt.x()) +
                       ", " + std::to_string(p.tilt.y()) + ")");
    }
  }
  if (distinctPositions().size() < minDistinct) {
    throw InputError("stroke: all " + std::to_string(points.size()) +
                     " points are at the same pixel; expected at least 2 distinct positions");
  }
}

std::vector<Vec2> Stroke::distinctPositions() const {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const StrokePoint& p : points) {
    if (out.empty() || (p.position - out.back()).norm() > 1e-9) {
      out.push_back(p.position);
    }
  }
  return out;
}

double Stroke::meanPressure() const {
  if (points.empty()) {
    return 1.0;
  }
  double sum = 0.0;
  for (const StrokePoint& p : points) {
    sum += p.pressure;
  }
  return sum / static_cast<double>(points.size());
}

}  // namespace skein::document
