#include "skein/error.h"
#include "skein/mesh/primitives.h"

#include "mesh/mesh_test_util.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numbers>

namespace skein::mesh {
namespace {

using testing::isClosedManifold;
using testing::signedVolume;

constexpr double kPi = std::numbers::pi;

TEST(Primitives, SphereIsClosedOutwardWithTheRightVolume) {
  const TriangleMesh m = sphere({2.0, {1, 2, 3}, 64});
  EXPECT_NO_THROW(m.validate());
  EXPECT_TRUE(isClosedManifold(m));
  for (const Vec3& v : m.vertices) {
    EXPECT_NEAR((v - Vec3(1, 2, 3)).norm(), 2.0, 1e-12);
  }
  // Inscribed polyhedron: volume slightly below the sphere's, converging as resolution grows.
  const double exact = 4.0 / 3.0 * kPi * 8.0;
  const double v = signedVolume(transformed(m, [] {
    Mat4 t = Mat4::Identity();
    t.block<3, 1>(0, 3) = Vec3(-1, -2, -3);
    return t;
  }()));
  EXPECT_GT(v, 0.97 * exact);
  EXPECT_LT(v, exact);
  EXPECT_EQ(validateMesh(m).degenerateTriangles, 0U);
}

TEST(Primitives, TorusVolumeAndAxis) {
  const TriangleMesh m = torus({1.0, 0.25, {0, 0, 0}, {0, 0, 1}, 96});
  EXPECT_TRUE(isClosedManifold(m));
  const double exact = 2.0 * kPi * kPi * 1.0 * 0.25 * 0.25;
  EXPECT_NEAR(signedVolume(m), exact, 0.02 * exact);
  for (const Vec3& v : m.vertices) {  // axis z: the tube stays within |z| <= minor radius
    EXPECT_LE(std::abs(v.z()), 0.25 + 1e-12);
  }
}

TEST(Primitives, CylinderCapsuleBoxPlane) {
  const TriangleMesh cyl = cylinder({0.5, 2.0, {0, 0, 0}, {1, 0, 0}, 128});
  EXPECT_TRUE(isClosedManifold(cyl));
  EXPECT_NEAR(signedVolume(cyl), kPi * 0.25 * 2.0, 0.01 * kPi * 0.5);
  EXPECT_NEAR(cyl.bounds().max.x(), 1.0, 1e-12);  // axis x, height 2

  const TriangleMesh cap = capsule({0.5, 2.0, {0, 0, 0}, {0, 1, 0}, 128});
  EXPECT_TRUE(isClosedManifold(cap));
  const double capExact = kPi * 0.25 * 1.0 + 4.0 / 3.0 * kPi * 0.125;
  EXPECT_NEAR(signedVolume(cap), capExact, 0.01 * capExact);
  EXPECT_NEAR(cap.bounds().max.y(), 1.0, 1e-12);

  const TriangleMesh b = box({{1, 2, 3}, {0, 0, 0}, 3});
  EXPECT_TRUE(isClosedManifold(b));
  EXPECT_NEAR(signedVolume(b), 6.0, 1e-12);
  EXPECT_EQ(b.triangles.size(), 6U * 9U * 2U);

  const TriangleMesh p = plane({2.0, {0, 1, 0}, {0, 1, 0}, 4});
  EXPECT_EQ(p.triangles.size(), 32U);
  for (const Vec3i& t : p.triangles) {  // counter-clockwise seen from the normal's side
    const Vec3 n = (p.vertices[t[1]] - p.vertices[t[0]]).cross(p.vertices[t[2]] - p.vertices[t[0]]);
    EXPECT_GT(n.y(), 0.0);
  }
}

TEST(Primitives, BadParametersNameTheParameter) {
  auto expectError = [](auto fn, const std::string& fragment) {
    try {
      fn();
      FAIL() << "expected an InputError mentioning " << fragment;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError([] { sphere({-1.0, {0, 0, 0}, 16}); }, "radius");
  expectError([] { sphere({1.0, {0, 0, 0}, 2}); }, "resolution");
  expectError([] { torus({1.0, 2.0, {0, 0, 0}, {0, 1, 0}, 16}); }, "minor_radius");
  expectError([] { torus({1.0, 0.2, {0, 0, 0}, {0, 0, 0}, 16}); }, "axis");
  expectError([] { capsule({1.0, 1.0, {0, 0, 0}, {0, 1, 0}, 16}); }, "height");
  expectError([] { box({{1, 0, 1}, {0, 0, 0}, 1}); }, "size");
  expectError([] { plane({1.0, {0, std::nan(""), 0}, {0, 1, 0}, 1}); }, "center");
}

TEST(TriangleMesh, ValidationReportsProblems) {
  TriangleMesh m;
  EXPECT_THROW(m.validate(), InputError);
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  m.triangles = {{0, 1, 2}, {0, 1, 1}, {0, 1, 3}};
  const MeshReport r = validateMesh(m);
  EXPECT_EQ(r.degenerateTriangles, 1U);
  EXPECT_EQ(r.unreferencedVertices, 0U);
  m.triangles.push_back({0, 1, 7});
  try {
    m.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 3"), std::string::npos) << e.what();
  }
  m.triangles.pop_back();
  m.vertices[2].y() = std::numeric_limits<double>::infinity();
  try {
    m.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 2"), std::string::npos) << e.what();
  }
}

TEST(TriangleMesh, MirroringTransformKeepsFacesOutward) {
  const TriangleMesh m = sphere({1.0, {0, 0, 0}, 16});
  Mat4 mirror = Mat4::Identity();
  mirror(0, 0) = -1.0;
  EXPECT_GT(signedVolume(transformed(m, mirror)), 0.0);
  Mat4 singular = Mat4::Identity();
  singular(1, 1) = 0.0;
  EXPECT_THROW(transformed(m, singular), InputError);
}

}  // namespace
}  // namespace skein::mesh
