#include "skein/tools/solid/envelope.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"
#include "skein/geometry/loop_corners.h"

#include <string>

namespace skein::tools::solid {
namespace {

Vec3 reflectPoint(const geometry::Plane& plane, const Vec3& p) {
  return p - 2.0 * plane.signedDistance(p) * plane.normal;
}

Vec3 reflectVector(const geometry::Plane& plane, const Vec3& v) {
  return v - 2.0 * v.dot(plane.normal) * plane.normal;
}

// The reflection of `side`, offset as its front points are, bent back onto the side's ends.
Polyline3 backSide(const Polyline3& side, const geometry::Plane& plane,
                   const std::optional<Footprint>& closest) {
  constexpr double kTiny = 1e-12;
  Polyline3 out;
  for (const Vec3& p : side) {
    const Vec3 q = reflectPoint(plane, p);
    if (!closest) {
      out.push_back(q);
      continue;
    }
    const Vec3 cp = (*closest)(p);
    const Vec3 cq = (*closest)(q);
    if (!allFinite(cp) || !allFinite(cq)) {
      out.push_back(q);
      continue;
    }
    const double d = (p - cp).norm();
    const Vec3 mirrored = reflectVector(plane, p - cp);
    Vec3 dir = q - cq;
    if (dir.norm() < kTiny || dir.dot(mirrored) <= 0.0) {
      dir = mirrored;
    }
    out.push_back(dir.norm() < kTiny ? q : Vec3(cq + d * dir.normalized()));
  }
  // Back onto the front side's end points, the displacement spread along the arc length.
  const std::vector<double> arc = geometry::cumulativeArcLength<3>(out);
  const double length = arc.back();
  const Vec3 startShift = side.front() - out.front();
  const Vec3 endShift = side.back() - out.back();
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double t = length > 0.0 ? arc[i] / length
                                  : static_cast<double>(i) / static_cast<double>(out.size() - 1);
    out[i] += (1.0 - t) * startShift + t * endShift;
  }
  out.front() = side.front();
  out.back() = side.back();
  return out;
}

}  // namespace

BackLoop backLoop(const std::array<Polyline3, 4>& front, const std::optional<Footprint>& closest) {
  for (std::size_t k = 0; k < 4; ++k) {
    if (front[k].size() < 2) {
      throw InputError("envelope: side " + std::to_string(k) + " has fewer than 2 points");
    }
  }
  const std::vector<Vec3> ends = {front[0].front(), front[0].back(), front[2].front(),
                                  front[2].back()};
  Vec3 mean = Vec3::Zero();
  for (const Vec3& e : ends) {
    if (!allFinite(e)) {
      throw InputError("envelope: a contour end point is not finite");
    }
    mean += 0.25 * e;
  }
  BackLoop out;
  out.plane = geometry::Plane::fromPointNormal(mean, geometry::bestFitNormal(ends));
  out.backA = backSide(front[1], out.plane, closest);
  out.backB = backSide(front[3], out.plane, closest);
  return out;
}

geometry::PatchMesh envelopeBand(const std::array<Polyline3, 4>& front, const BackLoop& back,
                                 const geometry::PatchResolution& resolution) {
  const geometry::PatchMesh f =
      geometry::coonsPatch({front[0], front[1], front[2], front[3]}, resolution);
  const geometry::PatchMesh b =
      geometry::coonsPatch({front[0], back.backA, front[2], back.backB}, resolution);
  geometry::PatchMesh out;
  out.columns = f.columns;
  out.rows = 2 * f.rows - 1;
  out.vertices = f.vertices;
  for (int i = b.rows - 2; i >= 0; --i) {
    for (int j = 0; j < b.columns; ++j) {
      out.vertices.push_back(b.at(i, j));
    }
  }
  out.triangles = geometry::gridTriangles(out.vertices, out.rows, out.columns);
  return out;
}

}  // namespace skein::tools::solid
