// The test helpers' grid of segments (support/polyline_distance.h) gives the distances of the
// brute force, exactly, on polylines of every kind a test hands it.
#include "support/polyline_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace skein::testing {
namespace {

template <int Dim>
void expectSameAsBruteForce(const geometry::PolylineN<Dim>& poly, std::mt19937& rng, double spread,
                            const char* what) {
  const PolylineDistance<Dim> grid(poly);
  std::uniform_real_distribution<double> u(-spread, spread);
  for (int q = 0; q < 400; ++q) {
    geometry::VecN<Dim> p;
    for (int a = 0; a < Dim; ++a) {
      p[a] = u(rng);
    }
    // Query points near the polyline too: a vertex moved a little.
    if (q % 2 == 0 && !poly.empty()) {
      p = poly[static_cast<std::size_t>(q) % poly.size()] + 0.01 * p;
    }
    EXPECT_EQ(grid.to(p), distanceToPolyline<Dim>(p, poly)) << what << " query " << q;
  }
}

TEST(PolylineDistance, GivesTheBruteForceDistancesExactly) {
  std::mt19937 rng(7);
  std::normal_distribution<double> step(0.0, 1.0);
  // A dense wave, as the curve tests' truths are.
  geometry::Polyline2 wave;
  for (int i = 0; i <= 2000; ++i) {
    wave.emplace_back(0.5 * i, 40.0 * std::sin(0.02 * i));
  }
  expectSameAsBruteForce<2>(wave, rng, 1200.0, "wave");
  // A random walk in 3D (segments of every direction and length), and one with a segment a
  // thousand times longer than the rest.
  geometry::PolylineN<3> walk = {geometry::VecN<3>::Zero()};
  for (int i = 0; i < 500; ++i) {
    walk.push_back(walk.back() + geometry::VecN<3>(step(rng), step(rng), step(rng)));
  }
  expectSameAsBruteForce<3>(walk, rng, 60.0, "walk");
  walk.push_back(walk.back() + geometry::VecN<3>(900.0, -700.0, 400.0));
  walk.push_back(walk.back() + geometry::VecN<3>(1.0, 0.0, 0.0));
  expectSameAsBruteForce<3>(walk, rng, 1500.0, "walk with a long segment");
  // Flat along an axis, repeated points, a single point, none.
  expectSameAsBruteForce<2>({{0, 5}, {100, 5}, {100, 5}, {300, 5}}, rng, 400.0, "flat");
  expectSameAsBruteForce<3>({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, rng, 10.0, "one point repeated");
  EXPECT_TRUE(std::isinf(PolylineDistance<2>({{1, 2}}).to(geometry::VecN<2>(0, 0))));
  EXPECT_TRUE(std::isinf(PolylineDistance<2>({}).to(geometry::VecN<2>(0, 0))));
}

}  // namespace
}  // namespace skein::testing
