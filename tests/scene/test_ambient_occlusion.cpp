#include "skein/error.h"
#include "skein/mesh/primitives.h"
#include "skein/scene/ambient_occlusion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

namespace skein::scene {
namespace {

// The cosine-weighted open share of a point on the floor at distance x from the foot of an
// infinitely long vertical wall of height h (Nusselt's analogue: the wall projects onto the unit
// disk as the half disk minus a half ellipse of semi-axis x / sqrt(x^2 + h^2)).
double openShareBesideWall(double x, double h) {
  return 1.0 - 0.5 * (1.0 - x / std::sqrt(x * x + h * h));
}

TEST(AmbientOcclusion, MatchesTheAnalyticShareBesideAWall) {
  // The wall: the face x = 0 of a thin box, 1 high above the floor y = 0, 400 long in z.
  RayScene scene;
  scene.add(std::make_shared<const mesh::TriangleMesh>(
      mesh::box({Vec3(0.1, 2.0, 400.0), Vec3(0.05, 0.0, 0.0), 1})));
  const std::vector<double> distances = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0};
  std::vector<Vec3> points;
  for (const double x : distances) {
    points.emplace_back(-x, 0.0, 0.0);
  }
  const std::vector<Vec3> normals(points.size(), Vec3::UnitY());
  AmbientOcclusionOptions o;
  o.rays = 1024;
  o.maxDistance = 1e4;
  o.offset = 1e-6;
  const std::vector<float> open = ambientOcclusion(points, normals, scene, o);
  ASSERT_EQ(open.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(open[i], openShareBesideWall(distances[i], 1.0), 0.02) << "x = " << distances[i];
  }
}

TEST(AmbientOcclusion, AConvexMeshDoesNotOccludeItself) {
  const mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 32});
  const std::vector<float> open = meshAmbientOcclusion(sphere);
  ASSERT_EQ(open.size(), sphere.vertices.size());
  for (const float a : open) {
    EXPECT_GT(a, 0.97F);  // rays leave tangentially from the faceted surface at most
  }
}

TEST(AmbientOcclusion, ATorusIsDarkerInsideItsRingThanOutside) {
  const mesh::TorusOptions t{1.0, 0.4, Vec3::Zero(), Vec3::UnitY(), 48};
  const mesh::TriangleMesh torus = mesh::torus(t);
  const std::vector<float> open = meshAmbientOcclusion(torus, {.rays = 64, .maxDistance = 10.0});
  double inner = 0.0;
  double outer = 0.0;
  int innerCount = 0;
  int outerCount = 0;
  for (std::size_t v = 0; v < torus.vertices.size(); ++v) {
    const Vec3& p = torus.vertices[v];
    const double radial = std::hypot(p.x(), p.z());
    if (radial < 0.65 && std::abs(p.y()) < 0.1) {  // the inner equator faces the hole
      inner += open[v];
      ++innerCount;
    } else if (radial > 1.35 && std::abs(p.y()) < 0.1) {  // the outer equator faces away
      outer += open[v];
      ++outerCount;
    }
  }
  ASSERT_GT(innerCount, 0);
  ASSERT_GT(outerCount, 0);
  // Outside, the hemisphere is open; inside, the far side of the ring fills a good part of it.
  EXPECT_GT(outer / outerCount, 0.97);
  EXPECT_LT(inner / innerCount, 0.75);
}

TEST(AmbientOcclusion, IsDeterministic) {
  const mesh::TriangleMesh torus = mesh::torus({});
  EXPECT_EQ(meshAmbientOcclusion(torus), meshAmbientOcclusion(torus));
}

TEST(AmbientOcclusion, AZeroNormalIsOpenAndBadOptionsThrow) {
  RayScene scene;
  scene.add(std::make_shared<const mesh::TriangleMesh>(mesh::sphere({})));
  const std::vector<Vec3> points = {Vec3::Zero()};  // inside the sphere: every ray hits
  EXPECT_EQ(ambientOcclusion(points, {Vec3::Zero()}, scene).front(), 1.0F);
  EXPECT_EQ(ambientOcclusion(points, {Vec3::UnitY()}, scene, {.maxDistance = 5.0}).front(), 0.0F);
  EXPECT_THROW(ambientOcclusion(points, {}, scene), InputError);
  EXPECT_THROW(ambientOcclusion(points, {Vec3::UnitY()}, scene, {.rays = 0}), InputError);
  EXPECT_THROW(ambientOcclusion(points, {Vec3::UnitY()}, scene, {.maxDistance = -1.0}), InputError);
  EXPECT_THROW(ambientOcclusion(points, {Vec3::UnitY()}, scene,
                                {.offset = std::numeric_limits<double>::quiet_NaN()}),
               InputError);
}

TEST(AmbientOcclusion, VertexNormalsPointOutOfAClosedMesh) {
  const mesh::TriangleMesh sphere = mesh::sphere({2.0, Vec3(1.0, 0.0, 0.0), 24});
  const std::vector<Vec3> normals = vertexNormals(sphere);
  ASSERT_EQ(normals.size(), sphere.vertices.size());
  for (std::size_t v = 0; v < normals.size(); ++v) {
    const Vec3 radial = (sphere.vertices[v] - Vec3(1.0, 0.0, 0.0)).normalized();
    EXPECT_GT(normals[v].dot(radial), 0.99);
  }
}

}  // namespace
}  // namespace skein::scene
