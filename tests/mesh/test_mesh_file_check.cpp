// Mesh files that used to hang, crash or exhaust memory inside assimp, or were read wrongly.
#include "skein/error.h"
#include "skein/mesh/mesh_file_check.h"
#include "skein/mesh/mesh_import.h"
#include "support/test_output.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <string>

namespace skein::mesh {
namespace {

const std::filesystem::path kMeshes =
    std::filesystem::path(skein::testing::testDataDir()) / "meshes";

// The message of the InputError that importMesh(path) throws, or "" (a test failure).
std::string importError(const std::filesystem::path& path) {
  try {
    importMesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << ": expected an InputError";
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(MeshFileCheck, APlyCutOffInsideItsHeaderIsAnErrorNotAHang) {
  const std::string what = importError(kMeshes / "truncated_header.ply");
  EXPECT_TRUE(contains(what,
                       "truncated_header.ply: PLY header is incomplete: expected a line "
                       "'end_header'"))
      << what;
}

TEST(MeshFileCheck, APlyWhoseDataIsCutShortIsAnError) {
  const std::string what = importError(kMeshes / "truncated.ply");
  EXPECT_TRUE(contains(what, "element 'vertex' declares 3 records")) << what;
}

TEST(MeshFileCheck, AnAbsurdPlyCountSaysSoInsteadOfBadAlloc) {
  const std::string what = importError(kMeshes / "huge_count.ply");
  EXPECT_TRUE(contains(what,
                       "huge_count.ply: PLY header line 3: element 'vertex' declares "
                       "999999999999 records of at least 12 bytes each"))
      << what;
  const auto dir = skein::testing::freshOutputDir("ply");
  const auto overflow = skein::testing::writeBytes(
      dir / "overflow.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999999999999999\n");
  EXPECT_TRUE(contains(importError(overflow),
                       "expected a count (a non-negative integer), found "
                       "'99999999999999999999999'"));
  // An element without properties has no bytes to bound its count by.
  const auto empty = skein::testing::writeBytes(
      dir / "empty_element.ply",
      "ply\nformat ascii 1.0\nelement vertex 999999999999\nend_header\n");
  EXPECT_TRUE(contains(importError(empty),
                       "element 'vertex' declares 999999999999 records, but "
                       "no properties for them"));
}

TEST(MeshFileCheck, ADeeplyNestedGltfIsAnErrorNotACrash) {
  const auto dir = skein::testing::freshOutputDir("gltf");
  // 200,000 levels in a node's extras make assimp's recursive JSON parser overflow its stack.
  const std::size_t levels = 200000;
  const auto path = skein::testing::writeBytes(
      dir / "deep.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], )"
                         R"("nodes": [{"name": "a", "extras": )" +
                             std::string(levels, '[') + std::string(levels, ']') + "}]}");
  const std::string what = importError(path);
  EXPECT_TRUE(contains(what, "deep.gltf: JSON nesting is deeper than the limit of 256")) << what;
}

TEST(MeshFileCheck, AGlbChunkLongerThanTheFileIsAnErrorNotA4GbAllocation) {
  const std::string what = importError(kMeshes / "huge_chunk.glb");
  EXPECT_TRUE(contains(what,
                       "huge_chunk.glb: GLB chunk 0 declares 4294967280 bytes, but only 29 "
                       "bytes of the file follow its header"))
      << what;
  // A header length beyond the file, and a deeply nested JSON chunk.
  const auto dir = skein::testing::freshOutputDir("glb");
  std::string header = "glTF";
  header += std::string("\x02\0\0\0", 4) + std::string("\xf0\xff\xff\xff", 4);
  EXPECT_TRUE(contains(importError(skein::testing::writeBytes(dir / "long.glb", header)),
                       "GLB header declares 4294967280 bytes, but the file has 12"));
  const std::string deep = std::string(1000, '[') + std::string(1000, ']');
  std::string glb = "glTF";
  auto u32 = [](std::size_t v) {
    std::string b(4, '\0');
    for (int k = 0; k < 4; ++k) {
      b[static_cast<std::size_t>(k)] = static_cast<char>((v >> (8 * k)) & 0xFF);
    }
    return b;
  };
  glb += u32(2) + u32(12 + 8 + deep.size()) + u32(deep.size()) + "JSON" + deep;
  EXPECT_TRUE(contains(importError(skein::testing::writeBytes(dir / "deep.glb", glb)),
                       "deep.glb: JSON nesting is deeper than the limit"));
}

TEST(MeshFileCheck, ABinaryStlShorterThanItsTriangleCountIsAnError) {
  const std::string what = importError(kMeshes / "truncated.stl");
  EXPECT_TRUE(contains(what,
                       "truncated.stl: binary STL declares 1000 triangles, which need 84 + "
                       "50 x 1000 = 50084 bytes, but the file has 134 bytes"))
      << what;
  // pyramid.stl is ASCII, which declares no count; a well-formed binary STL does.
  EXPECT_FALSE(checkMeshFile(kMeshes / "pyramid.stl").declaredTriangles.has_value());
  const auto dir = skein::testing::freshOutputDir("stl");
  std::string stl(80, ' ');
  stl += std::string("\x01\0\0\0", 4);
  const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  stl.append(reinterpret_cast<const char*>(tri), sizeof tri);
  stl += std::string(2, '\0');
  const auto path = skein::testing::writeBytes(dir / "one.stl", stl);
  EXPECT_EQ(checkMeshFile(path).declaredTriangles.value_or(0), 1U);
  EXPECT_EQ(importMesh(path).triangles.size(), 1U);
}

TEST(MeshFileCheck, DeclaredCountsAreReported) {
  EXPECT_EQ(checkMeshFile(kMeshes / "pyramid.ply").declaredTriangles.value_or(0), 6U);
  EXPECT_EQ(checkMeshFile(kMeshes / "pyramid.off").declaredTriangles.value_or(0), 6U);
  EXPECT_EQ(checkMeshFile(kMeshes / "pyramid.obj").declaredTriangles.value_or(0), 6U);
  EXPECT_FALSE(checkMeshFile(kMeshes / "pyramid.gltf").declaredTriangles.has_value());
  EXPECT_TRUE(checkMeshFile(kMeshes / "pyramid.obj").warnings.empty());
}

TEST(MeshFileCheck, ATruncatedObjGivesAWarningNotSilence) {
  // The last line, "f 3 4 10" before the cut, still reads as a triangle: only the warning tells.
  std::vector<std::string> warnings;
  const TriangleMesh m = importMesh(kMeshes / "truncated.obj", &warnings);
  EXPECT_EQ(m.triangles.size(), 3U);
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_TRUE(contains(warnings[0], "truncated.obj: line 7 does not end with a newline"))
      << warnings[0];
  // Cut inside a face: assimp refuses it; the error says the file looks truncated.
  const std::string line = importError(kMeshes / "truncated_line.obj");
  EXPECT_TRUE(contains(line, "line 6: the last face has 2 vertices")) << line;
  const MeshFileCheck check = checkMeshFile(kMeshes / "truncated_face.obj");
  ASSERT_EQ(check.warnings.size(), 1U);
  EXPECT_TRUE(contains(check.warnings[0],
                       "line 6: the last face refers to vertex 7, but the file has only 4"))
      << check.warnings[0];
  const std::string face = importError(kMeshes / "truncated_face.obj");
  EXPECT_TRUE(contains(face, "the last face refers to vertex 7")) << face;
}

TEST(MeshFileCheck, OffIndicesOutOfRangeAreErrorsNotClamped) {
  const std::string what = importError(kMeshes / "bad_index.off");
  EXPECT_TRUE(contains(what,
                       "bad_index.off: line 9: face 1: vertex index '9' is out of range "
                       "[0, 5)"))
      << what;
}

TEST(MeshFileCheck, AbsurdOffCountsSaySo) {
  const std::string what = importError(kMeshes / "huge_count.off");
  EXPECT_TRUE(contains(what,
                       "huge_count.off: line 2: the header declares 999999999 vertices and "
                       "999999999 faces"))
      << what;
}

TEST(MeshFileCheck, OffIsReadWithoutAssimp) {
  const auto dir = skein::testing::freshOutputDir("off");
  // Comments, a keyword variant, counts on the keyword line, colours, and a quad.
  const auto path = skein::testing::writeBytes(dir / "quad.off",
                                               "# a quad\nCOFF 4 1 0\n0 0 0 1 0 0 1\n"
                                               "1 0 0 1 0 0 1\n1 1 0 1 0 0 1\n0 1 0 1 0 0 1\n"
                                               "4 0 1 2 3 255 0 0\n");
  const TriangleMesh m = importMesh(path);
  EXPECT_EQ(m.vertices.size(), 4U);
  ASSERT_EQ(m.triangles.size(), 2U);
  EXPECT_EQ(m.triangles[1], Vec3i(0, 2, 3));
  const auto cut =
      skein::testing::writeBytes(dir / "cut.off", "OFF\n3 1 0\n0.25 0.5 0.75\n1.25 0.5 0.75\n");
  EXPECT_TRUE(contains(importError(cut), "cut.off: OFF: expected 3 vertices, found 2"));
  const auto two =
      skein::testing::writeBytes(dir / "two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  EXPECT_TRUE(contains(importError(two), "face 0: expected a vertex count of at least 3"));
}

TEST(MeshFileCheck, PathsThatAreNotRegularFilesAreNamedAsWhatTheyAre) {
  const auto dir = skein::testing::freshOutputDir("kinds");
  std::filesystem::create_directory(dir / "folder.obj");
  EXPECT_TRUE(contains(importError(dir / "folder.obj"), "folder.obj: mesh file is a directory"));
  EXPECT_TRUE(contains(importError("/dev/zero"),
                       "/dev/zero: mesh file is not a regular file (a character device)"));
  ASSERT_EQ(::mkfifo((dir / "pipe.ply").c_str(), 0600), 0);
  EXPECT_TRUE(contains(importError(dir / "pipe.ply"), "pipe.ply: mesh file is a FIFO"));
  std::filesystem::create_symlink(dir / "b.obj", dir / "a.obj");
  std::filesystem::create_symlink(dir / "a.obj", dir / "b.obj");
  EXPECT_TRUE(contains(importError(dir / "a.obj"), "a.obj: mesh file is a symlink loop"));
  EXPECT_TRUE(contains(importError(dir / "none.obj"), "none.obj: mesh file not found"));
}

}  // namespace
}  // namespace skein::mesh
