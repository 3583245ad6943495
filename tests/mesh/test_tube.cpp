#include "skein/error.h"
#include "skein/mesh/tube.h"

#include "mesh/mesh_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::mesh {
namespace {

using testing::signedVolume;

TEST(Tube, StraightTubeIsACappedCylinder) {
  const Polyline3 line = {Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 0, 2)};
  const TriangleMesh m = tube(line, {0.1, 64, false});
  m.validate();
  // A cylinder of radius 0.1, length 2: pi r^2 L (the 64-gon's area is 0.16 % smaller).
  EXPECT_NEAR(signedVolume(m), std::numbers::pi * 0.01 * 2.0, 0.005 * std::numbers::pi * 0.02);
  for (std::size_t i = 0; i + 2 < m.vertices.size(); ++i) {
    EXPECT_NEAR(std::hypot(m.vertices[i].x(), m.vertices[i].y()), 0.1, 1e-12);
  }
}

TEST(Tube, ClosedRingIsATorus) {
  Polyline3 ring;
  for (int i = 0; i < 200; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 200.0;
    ring.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  const TriangleMesh m = tube(ring, {0.2, 48, true});
  m.validate();
  // A torus 2 pi^2 R r^2, to 1 %; every vertex 0.2 from the unit circle.
  EXPECT_NEAR(signedVolume(m), 2.0 * std::numbers::pi * std::numbers::pi * 0.04, 0.01 * 0.79);
  for (const Vec3& p : m.vertices) {
    const double toCircle = std::hypot(std::hypot(p.x(), p.y()) - 1.0, p.z());
    EXPECT_NEAR(toCircle, 0.2, 2e-3);
  }
}

TEST(Tube, BadInput) {
  EXPECT_THROW(tube({Vec3::Zero()}, {}), InputError);
  EXPECT_THROW(tube({Vec3::Zero(), Vec3::Zero()}, {}), InputError);
  EXPECT_THROW(tube({Vec3::Zero(), Vec3::UnitX()}, {0.0, 12, false}), InputError);
  EXPECT_THROW(tube({Vec3::Zero(), Vec3::UnitX()}, {0.1, 2, false}), InputError);
  EXPECT_THROW(tube({Vec3::Zero(), Vec3(std::nan(""), 0, 0)}, {}), InputError);
}

}  // namespace
}  // namespace skein::mesh
