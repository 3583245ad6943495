#include "skein/geometry/local_displacement.h"

#include "skein/error.h"

#include <cmath>
#include <string>
#include <vector>

namespace skein::geometry {

double displacementFalloff(double x) {
  if (!(std::abs(x) < 1.0)) {
    return 0.0;
  }
  const double u = 1.0 - x * x;
  return u * u;
}

std::pair<Polyline3, std::size_t> withVertexAt(const Polyline3& line, const PolylinePoint& at) {
  if (line.size() < 2) {
    return {line, 0};
  }
  if (at.t <= 1e-12) {
    return {line, at.segment};
  }
  if (at.t >= 1.0 - 1e-12) {
    return {line, at.segment + 1};
  }
  Polyline3 out = line;
  const Vec3 p = line[at.segment] + at.t * (line[at.segment + 1] - line[at.segment]);
  out.insert(out.begin() + static_cast<std::ptrdiff_t>(at.segment) + 1, p);
  return {out, at.segment + 1};
}

std::pair<Polyline3, std::size_t> subdividedNear(const Polyline3& line, std::size_t anchor,
                                                 double radius, double maxSegment) {
  if (anchor >= line.size()) {
    throw InputError("subdivision: anchor vertex " + std::to_string(anchor) + " of a polyline of " +
                     std::to_string(line.size()) + " point(s)");
  }
  if (!std::isfinite(maxSegment) || maxSegment <= 0.0) {
    throw InputError("subdivision: the longest segment must be positive and finite, found " +
                     std::to_string(maxSegment));
  }
  // Arc-length distance of each vertex from the anchor.
  std::vector<double> dist(line.size(), 0.0);
  for (std::size_t i = anchor + 1; i < line.size(); ++i) {
    dist[i] = dist[i - 1] + (line[i] - line[i - 1]).norm();
  }
  for (std::size_t i = anchor; i-- > 0;) {
    dist[i] = dist[i + 1] + (line[i + 1] - line[i]).norm();
  }
  Polyline3 out;
  std::size_t newAnchor = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i == anchor) {
      newAnchor = out.size();
    }
    out.push_back(line[i]);
    if (i + 1 < line.size() && std::min(dist[i], dist[i + 1]) < radius) {
      const double length = (line[i + 1] - line[i]).norm();
      const auto pieces = static_cast<std::size_t>(std::ceil(length / maxSegment));
      for (std::size_t k = 1; k < pieces; ++k) {
        const double t = static_cast<double>(k) / static_cast<double>(pieces);
        out.push_back(line[i] + t * (line[i + 1] - line[i]));
      }
    }
  }
  return {out, newAnchor};
}

Polyline3 displaceLocally(const Polyline3& line, std::size_t anchor, const Vec3& offset,
                          double radius) {
  if (anchor >= line.size()) {
    throw InputError("local displacement: anchor vertex " + std::to_string(anchor) +
                     " of a polyline of " + std::to_string(line.size()) + " point(s)");
  }
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw InputError("local displacement: the radius must be positive and finite, found " +
                     std::to_string(radius));
  }
  if (!offset.allFinite()) {
    throw InputError("local displacement: the offset is not finite");
  }
  Polyline3 out = line;
  out[anchor] = line[anchor] + offset;
  // Outwards from the anchor on both sides, until the falloff is zero.
  double d = 0.0;
  for (std::size_t i = anchor + 1; i < line.size(); ++i) {
    d += (line[i] - line[i - 1]).norm();
    if (d >= radius) {
      break;
    }
    out[i] = line[i] + displacementFalloff(d / radius) * offset;
  }
  d = 0.0;
  for (std::size_t i = anchor; i-- > 0;) {
    d += (line[i + 1] - line[i]).norm();
    if (d >= radius) {
      break;
    }
    out[i] = line[i] + displacementFalloff(d / radius) * offset;
  }
  return out;
}

}  // namespace skein::geometry
