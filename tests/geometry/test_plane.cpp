#include "skein/error.h"
#include "skein/geometry/plane.h"
#include "skein/geometry/plane_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace skein::geometry {
namespace {

TEST(Plane, IntersectionWithARay) {
  const Plane p = Plane::fromPointNormal({0, 1, 0}, {0, 3, 0});
  EXPECT_NEAR(p.normal.norm(), 1.0, 1e-15);
  const auto t = intersect({{0, 5, 0}, Vec3(0, -1, 0)}, p);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 4.0, 1e-15);
  EXPECT_FALSE(intersect({{0, 5, 0}, Vec3(1, 0, 0)}, p).has_value());  // parallel
  EXPECT_FALSE(intersect({{0, 5, 0}, Vec3(0, 1, 0)}, p).has_value());  // behind the origin
  EXPECT_THROW(Plane::fromPointNormal({0, 0, 0}, {0, 0, 0}), InputError);
}

TEST(PlaneGrid, LinesLieOnThePlaneAroundTheProjectedCentre) {
  const Plane p = Plane::fromPointNormal({0, 0, 2}, {1, 1, 1});
  const Vec3 centre(3, -1, 4);
  const std::vector<Polyline3> grid = gridOnPlane(p, centre, 2.0, 4);
  ASSERT_EQ(grid.size(), 10U);
  const Vec3 projected = centre - p.signedDistance(centre) * p.normal;
  double farthest = 0.0;
  for (const Polyline3& line : grid) {
    ASSERT_EQ(line.size(), 2U);
    for (const Vec3& q : line) {
      EXPECT_NEAR(p.signedDistance(q), 0.0, 1e-12);
      farthest = std::max(farthest, (q - projected).norm());
    }
  }
  EXPECT_NEAR(farthest, 2.0 * std::sqrt(2.0), 1e-12);  // the square's corners
  // A principal plane gets an axis-aligned grid.
  const std::vector<Polyline3> xy = gridOnPlane({{0, 0, 0}, Vec3::UnitZ()}, {0, 0, 0}, 1.0, 2);
  for (const Polyline3& line : xy) {
    const Vec3 d = (line[1] - line[0]).normalized();
    EXPECT_NEAR(std::abs(d.x()) + std::abs(d.y()), 1.0, 1e-12);
  }
}

TEST(PlaneGrid, TheSquareIsTheGridsOutlineCounterClockwiseAboutTheNormal) {
  const Plane p = Plane::fromPointNormal({0, 0, 2}, {1, 1, 1});
  const Vec3 centre(3, -1, 4);
  const std::array<Vec3, 4> square = squareOnPlane(p, centre, 2.0);
  const Vec3 projected = centre - p.signedDistance(centre) * p.normal;
  const std::vector<Polyline3> grid = gridOnPlane(p, centre, 2.0, 4);
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3& a = square[i];
    const Vec3& b = square[(i + 1) % 4];
    EXPECT_NEAR(p.signedDistance(a), 0.0, 1e-12);
    EXPECT_NEAR((a - projected).norm(), 2.0 * std::sqrt(2.0), 1e-12);
    EXPECT_NEAR((b - a).norm(), 4.0, 1e-12);
    // Counter-clockwise seen from the normal's side: (a - o) x (b - o) along +n.
    EXPECT_GT((a - projected).cross(b - projected).dot(p.normal), 0.0);
    // Every corner is an end of a grid line.
    double nearest = 1e9;
    for (const Polyline3& line : grid) {
      nearest = std::min({nearest, (line.front() - a).norm(), (line.back() - a).norm()});
    }
    EXPECT_NEAR(nearest, 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace skein::geometry
