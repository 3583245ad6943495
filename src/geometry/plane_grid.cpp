#include "skein/geometry/plane_grid.h"

#include <cmath>

namespace skein::geometry {
namespace {

// The grid's frame: its centre on the plane and two unit axes in it, u x v = n.
struct GridFrame {
  Vec3 origin;
  Vec3 u;
  Vec3 v;
};

GridFrame gridFrame(const Plane& plane, const Vec3& centre) {
  const Vec3& n = plane.normal;
  // Axes in the plane: world axes projected when possible, so that principal planes show
  // axis-aligned grids.
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = (helper - helper.dot(n) * n).normalized();
  return {centre - plane.signedDistance(centre) * n, u, n.cross(u)};
}

}  // namespace

std::vector<Polyline3> gridOnPlane(const Plane& plane, const Vec3& centre, double halfSize,
                                   int cells) {
  const auto [origin, u, v] = gridFrame(plane, centre);
  std::vector<Polyline3> lines;
  lines.reserve(2 * (static_cast<std::size_t>(cells) + 1));
  for (int i = 0; i <= cells; ++i) {
    const double s = -halfSize + 2.0 * halfSize * i / cells;
    lines.push_back({origin + s * u - halfSize * v, origin + s * u + halfSize * v});
    lines.push_back({origin - halfSize * u + s * v, origin + halfSize * u + s * v});
  }
  return lines;
}

std::array<Vec3, 4> squareOnPlane(const Plane& plane, const Vec3& centre, double halfSize) {
  const auto [origin, u, v] = gridFrame(plane, centre);
  return {origin - halfSize * u - halfSize * v, origin + halfSize * u - halfSize * v,
          origin + halfSize * u + halfSize * v, origin - halfSize * u + halfSize * v};
}

}  // namespace skein::geometry
