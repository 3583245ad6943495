#include "skein/error.h"
#include "skein/mesh/mesh_import.h"

#include "mesh/mesh_test_util.h"

#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace skein::mesh {
namespace {

using testing::signedVolume;

const std::filesystem::path kMeshes =
    std::filesystem::path(skein::testing::testDataDir()) / "meshes";

// The test pyramid: base 2 x 2 at y = 0, apex at y = 1, so its volume is 4/3.
void expectPyramid(const TriangleMesh& m, const Vec3& offset) {
  EXPECT_EQ(m.vertices.size(), 5U);
  EXPECT_EQ(m.triangles.size(), 6U);
  EXPECT_NEAR(signedVolume(m), 4.0 / 3.0, 1e-6);
  const geometry::BoundingBox b = m.bounds();
  EXPECT_LE((b.min - (Vec3(-1, 0, -1) + offset)).norm(), 1e-6);
  EXPECT_LE((b.max - (Vec3(1, 1, 1) + offset)).norm(), 1e-6);
}

// A read reports its progress up to the whole, and a cancelled one stops with Cancelled (not an
// InputError: nothing is wrong with the file).
TEST(MeshImport, ReportsProgressAndStopsWhenCancelled) {
  for (const char* name : {"pyramid.obj", "pyramid.off", "pyramid.ply", "pyramid.glb"}) {
    SCOPED_TRACE(name);
    Progress progress;
    const Vec3 offset = std::string(name) == "pyramid.glb" ? Vec3(2, 0, 0) : Vec3::Zero();
    expectPyramid(importMesh(kMeshes / name, nullptr, {&progress, 0.25, 0.75}), offset);
    EXPECT_EQ(progress.fraction(), 0.75);  // the end of its span
  }
  Progress cancelled;
  cancelled.cancel();
  EXPECT_THROW(importMesh(kMeshes / "pyramid.ply", nullptr, {&cancelled}), Cancelled);
  EXPECT_THROW(importMesh(kMeshes / "pyramid.obj", nullptr, {&cancelled}), Cancelled);
}

TEST(MeshImport, ReadsEverySupportedFormat) {
  for (const char* name : {"pyramid.obj", "pyramid.off", "pyramid.ply", "pyramid.stl"}) {
    SCOPED_TRACE(name);
    expectPyramid(importMesh(kMeshes / name), Vec3::Zero());
  }
  // The glTF files place the mesh with a node translation of +2 in x.
  for (const char* name : {"pyramid.gltf", "pyramid.glb"}) {
    SCOPED_TRACE(name);
    expectPyramid(importMesh(kMeshes / name), Vec3(2, 0, 0));
  }
}

TEST(MeshImport, BrokenFilesGiveErrorsNamingTheFile) {
  for (const char* name : {"garbage.obj", "empty.obj", "bad_index.obj", "nan.off", "truncated.ply",
                           "unsupported.xyz", "does_not_exist.obj"}) {
    SCOPED_TRACE(name);
    try {
      importMesh(kMeshes / name);
      FAIL() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(MeshImport, DegenerateFacesAreCountedNotRejected) {
  const TriangleMesh m = importMesh(kMeshes / "degenerate.obj");
  const MeshReport r = validateMesh(m);
  EXPECT_EQ(r.triangleCount, 2U);
  EXPECT_EQ(r.degenerateTriangles, 1U);  // (0,0,0) (1,0,0) (2,0,0) are collinear
}

}  // namespace
}  // namespace skein::mesh
