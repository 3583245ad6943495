// Closed, manifold, oriented checks and signed volume on known meshes.
#include "skein/mesh/mesh_topology.h"
#include "skein/mesh/primitives.h"

#include <gtest/gtest.h>

namespace skein::mesh {
namespace {

TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(MeshTopology, OutwardTetrahedronIsASolidOfVolumeOneSixth) {
  const MeshTopology t = meshTopology(tetrahedron());
  EXPECT_TRUE(t.solidOutward());
  EXPECT_NEAR(t.signedVolume, 1.0 / 6.0, 1e-15);
}

TEST(MeshTopology, InwardTetrahedronHasNegativeVolume) {
  TriangleMesh m = tetrahedron();
  for (Vec3i& f : m.triangles) {
    std::swap(f[1], f[2]);
  }
  const MeshTopology t = meshTopology(m);
  EXPECT_TRUE(t.closedManifoldOriented());
  EXPECT_FALSE(t.solidOutward());
  EXPECT_NEAR(t.signedVolume, -1.0 / 6.0, 1e-15);
}

TEST(MeshTopology, OneFlippedFaceIsMisoriented) {
  TriangleMesh m = tetrahedron();
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  const MeshTopology t = meshTopology(m);
  EXPECT_EQ(t.misorientedEdges, 3u);
  EXPECT_FALSE(t.closedManifoldOriented());
}

TEST(MeshTopology, MissingFaceLeavesBoundaryEdges) {
  TriangleMesh m = tetrahedron();
  m.triangles.pop_back();
  EXPECT_EQ(meshTopology(m).boundaryEdges, 3u);
}

TEST(MeshTopology, TwoTetrahedraSharingAVertexAreNotManifold) {
  TriangleMesh m = tetrahedron();
  const TriangleMesh other = tetrahedron();
  for (const Vec3& v : other.vertices) {
    m.vertices.emplace_back(-v);
  }
  for (const Vec3i& f : other.triangles) {
    // Mirrored, so the winding flips back to outward; vertex 0 (the origin) is shared.
    Vec3i g(f[0] == 0 ? 0 : f[0] + 4, f[2] == 0 ? 0 : f[2] + 4, f[1] == 0 ? 0 : f[1] + 4);
    m.triangles.push_back(g);
  }
  const MeshTopology t = meshTopology(m);
  EXPECT_EQ(t.boundaryEdges, 0u);
  EXPECT_EQ(t.nonManifoldVertices, 1u);
  EXPECT_FALSE(t.closedManifoldOriented());
  EXPECT_NEAR(t.signedVolume, 2.0 / 6.0, 1e-15);
}

TEST(MeshTopology, ThreeTrianglesOnOneEdgeAreNotManifold) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  EXPECT_EQ(meshTopology(m).nonManifoldEdges, 1u);
}

TEST(MeshTopology, BuiltinSphereIsAnOutwardSolid) {
  const MeshTopology t = meshTopology(sphere({}));
  EXPECT_TRUE(t.solidOutward()) << t.boundaryEdges << " " << t.misorientedEdges;
}

}  // namespace
}  // namespace skein::mesh
