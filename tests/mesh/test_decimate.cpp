#include "skein/error.h"
#include "skein/mesh/decimate.h"
#include "skein/mesh/primitives.h"

#include "mesh/mesh_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

namespace skein::mesh {
namespace {

using testing::isClosedManifold;
using testing::signedVolume;

// The largest distance of a triangle's centroid or corner from the unit sphere.
double maxSphereDeviation(const TriangleMesh& m) {
  double worst = 0.0;
  for (const Vec3i& t : m.triangles) {
    const Vec3 c = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
    worst = std::max(worst, std::abs(c.norm() - 1.0));
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst, std::abs(m.vertices[t[k]].norm() - 1.0));
    }
  }
  return worst;
}

TEST(Decimate, ReachesTheTargetKeepsAClosedManifoldAndStaysNearTheSurface) {
  const TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 64});
  ASSERT_GT(sphere.triangles.size(), 3000U);
  const DecimateResult r = decimate(sphere, {.targetTriangles = 1000});
  EXPECT_LE(r.mesh.triangles.size(), 1000U);
  EXPECT_GE(r.mesh.triangles.size(), 900U);
  EXPECT_NO_THROW(r.mesh.validate());
  EXPECT_TRUE(isClosedManifold(r.mesh));
  // No flipped triangles: the volume stays positive and close to the sphere's (a 1000-triangle
  // inscribed polyhedron loses about 1 %).
  const double ballVolume = 4.0 / 3.0 * std::numbers::pi;
  EXPECT_GT(signedVolume(r.mesh), 0.96 * ballVolume);
  EXPECT_LT(signedVolume(r.mesh), ballVolume);
  // Triangles of edge ~0.17 on a unit sphere: centroids within a sagitta (~0.005) of it, with
  // slack for uneven collapses.
  EXPECT_LT(maxSphereDeviation(r.mesh), 0.02);
  EXPECT_GT(r.error, 0.0);
  EXPECT_LT(r.error, 0.05);
}

TEST(Decimate, SameInputGivesTheSameOutput) {
  const TriangleMesh torus = mesh::torus({});
  const DecimateResult a = decimate(torus, {.targetTriangles = 300});
  const DecimateResult b = decimate(torus, {.targetTriangles = 300});
  EXPECT_EQ(a.mesh, b.mesh);
  EXPECT_EQ(a.error, b.error);
  EXPECT_LE(a.mesh.triangles.size(), 300U);
  EXPECT_TRUE(isClosedManifold(a.mesh));
}

TEST(Decimate, AMeshAtOrBelowTheTargetComesBackUnchanged) {
  const TriangleMesh box = mesh::box({});
  const DecimateResult r = decimate(box, {.targetTriangles = box.triangles.size()});
  EXPECT_EQ(r.mesh, box);
  EXPECT_EQ(r.error, 0.0);
}

TEST(Decimate, AnErrorLimitStopsAboveTheTarget) {
  const TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 64});
  const DecimateResult r = decimate(sphere, {.targetTriangles = 50, .maxError = 1e-3});
  EXPECT_GT(r.mesh.triangles.size(), 50U);
  EXPECT_LT(r.mesh.triangles.size(), sphere.triangles.size());
  EXPECT_TRUE(isClosedManifold(r.mesh));
}

TEST(Decimate, RejectsBadOptions) {
  const TriangleMesh sphere = mesh::sphere({});
  EXPECT_THROW(decimate(sphere, {.targetTriangles = 3}), InputError);
  EXPECT_THROW(decimate(sphere, {.targetTriangles = 100,
                                 .maxError = std::numeric_limits<double>::quiet_NaN()}),
               InputError);
  EXPECT_THROW(decimate(sphere, {.targetTriangles = 100, .maxError = 0.0}), InputError);
  TriangleMesh broken = sphere;
  broken.triangles.front()[0] = static_cast<int>(broken.vertices.size());
  EXPECT_THROW(decimate(broken, {.targetTriangles = 100}), InputError);
}

}  // namespace
}  // namespace skein::mesh
