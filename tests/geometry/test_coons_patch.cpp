// Coons patches against ground truth built independently: boundary curves sampled by arc length
// here, bilinear patches evaluated from their corners, a planar square on a regular grid.
#include "skein/error.h"
#include "skein/geometry/arc_length.h"
#include "skein/geometry/coons_patch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::geometry {
namespace {

constexpr double kExact = 1e-12;

// A quarter circle arc of radius r in the plane z = z0 from angle a0 to a1, n segments.
Polyline3 arc(double r, double a0, double a1, double z0, int n) {
  Polyline3 out;
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    out.emplace_back(r * std::cos(a), r * std::sin(a), z0 + 0.3 * std::sin(2.0 * a));
  }
  return out;
}

Polyline3 segment(const Vec3& a, const Vec3& b) {
  return {a, b};
}

// The point at fraction t of the arc length of p, from an independent walk along p.
Vec3 atFraction(const Polyline3& p, double t) {
  double total = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    total += (p[i] - p[i - 1]).norm();
  }
  double s = t * total;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double len = (p[i] - p[i - 1]).norm();
    if (s <= len || i + 1 == p.size()) {
      return p[i - 1] + (p[i] - p[i - 1]) * std::min(1.0, s / len);
    }
    s -= len;
  }
  return p.back();
}

TEST(CoonsPatch, ReproducesItsFourBoundaryCurves) {
  const double pi = std::numbers::pi;
  // Four curved sides of a loop around the z axis, head to tail.
  const std::vector<Polyline3> sides = {
      arc(2.0, 0.0, pi / 2, 0.0, 40), arc(2.0, pi / 2, pi, 0.0, 7),
      arc(2.0, pi, 3 * pi / 2, 0.0, 23), arc(2.0, 3 * pi / 2, 2 * pi, 0.0, 11)};
  const PatchMesh m = coonsPatch(sides, {9, 13});
  ASSERT_EQ(m.rows, 9);
  ASSERT_EQ(m.columns, 13);
  ASSERT_EQ(m.vertices.size(), 9u * 13u);
  for (int j = 0; j < 13; ++j) {
    const double u = j / 12.0;
    EXPECT_LT((m.at(0, j) - atFraction(sides[0], u)).norm(), kExact) << j;
    EXPECT_LT((m.at(8, j) - atFraction(sides[2], 1.0 - u)).norm(), kExact) << j;
  }
  for (int i = 0; i < 9; ++i) {
    const double v = i / 8.0;
    EXPECT_LT((m.at(i, 12) - atFraction(sides[1], v)).norm(), kExact) << i;
    EXPECT_LT((m.at(i, 0) - atFraction(sides[3], 1.0 - v)).norm(), kExact) << i;
  }
  EXPECT_EQ(m.triangles.size(), 2u * 8u * 12u);
}

TEST(CoonsPatch, StraightSidesOfATwistedQuadGiveTheBilinearPatch) {
  const Vec3 p00(0, 0, 0);
  const Vec3 p10(3, 0, 1);
  const Vec3 p11(2.5, 2, -1);
  const Vec3 p01(-0.5, 1.5, 0.5);
  // Sides with extra collinear points, unevenly spaced, to exercise the arc-length resampling.
  const std::vector<Polyline3> sides = {{p00, p00 + 0.1 * (p10 - p00), p10},
                                        segment(p10, p11),
                                        {p11, p11 + 0.7 * (p01 - p11), p01},
                                        segment(p01, p00)};
  const PatchMesh m = coonsPatch(sides, {6, 7});
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 7; ++j) {
      const double u = j / 6.0;
      const double v = i / 5.0;
      const Vec3 expected =
          (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01;
      EXPECT_LT((m.at(i, j) - expected).norm(), kExact) << i << "," << j;
    }
  }
}

TEST(CoonsPatch, PlanarSquareIsTheRegularGrid) {
  const Vec3 a(0, 0, 0);
  const Vec3 b(1, 0, 0);
  const Vec3 c(1, 1, 0);
  const Vec3 d(0, 1, 0);
  const PatchMesh m =
      coonsPatch({segment(a, b), segment(b, c), segment(c, d), segment(d, a)}, {5, 5});
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      EXPECT_LT((m.at(i, j) - Vec3(j / 4.0, i / 4.0, 0.0)).norm(), kExact);
    }
  }
  // Counter-clockwise about du x dv = +z.
  for (const Vec3i& t : m.triangles) {
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    EXPECT_GT(n.z(), 0.0);
  }
}

TEST(CoonsPatch, ThreeSidedPatchReproducesItsSidesAndCollapsesTheFourth) {
  const Vec3 a(0, 0, 0);
  const Vec3 b(2, 0, 0);
  const Vec3 c(0, 2, 1);
  const std::vector<Polyline3> sides = {
      {a, Vec3(1, -0.3, 0), b}, {b, Vec3(1.2, 1.2, 0.8), c}, segment(c, a)};
  const PatchMesh m = coonsPatch(sides, {7, 9});
  for (int j = 0; j < 9; ++j) {
    EXPECT_LT((m.at(0, j) - atFraction(sides[0], j / 8.0)).norm(), kExact);
    EXPECT_LT((m.at(6, j) - atFraction(sides[2], 1.0 - j / 8.0)).norm(), kExact);
  }
  for (int i = 0; i < 7; ++i) {
    EXPECT_LT((m.at(i, 8) - atFraction(sides[1], i / 6.0)).norm(), kExact);
    EXPECT_EQ(m.at(i, 0), a);
  }
  // One triangle of each of the 6 cells along the collapsed side is left out.
  EXPECT_EQ(m.triangles.size(), 2u * 6u * 8u - 6u);
}

TEST(CoonsPatch, CornersThatMissAreMetHalfway) {
  const Vec3 a(0, 0, 0);
  const Vec3 b(1, 0, 0);
  const Vec3 c(1, 1, 0);
  const Vec3 d(0, 1, 0);
  const Vec3 gap(0, 0, 0.02);
  const PatchMesh m =
      coonsPatch({segment(a, b), segment(b + gap, c), segment(c, d), segment(d, a)}, {3, 3});
  EXPECT_LT((m.at(0, 2) - (b + 0.5 * gap)).norm(), kExact);
}

TEST(CoonsPatch, RejectsBadInput) {
  const Polyline3 s = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  EXPECT_THROW(coonsPatch({s, s}, {3, 3}), InputError);
  EXPECT_THROW(coonsPatch({s, s, s, s, s}, {3, 3}), InputError);
  EXPECT_THROW(coonsPatch({s, s, {Vec3(1, 0, 0)}, s}, {3, 3}), InputError);
  EXPECT_THROW(coonsPatch({s, s, {Vec3(1, 0, 0), Vec3(1, 0, 0)}, s}, {3, 3}), InputError);
  EXPECT_THROW(coonsPatch({s, s, s, {Vec3(0, 0, 0), Vec3(NAN, 0, 0)}}, {3, 3}), InputError);
  EXPECT_THROW(coonsPatch({s, s, s, s}, {1, 3}), InputError);
}

}  // namespace
}  // namespace skein::geometry
