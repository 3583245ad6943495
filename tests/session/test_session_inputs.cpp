// Scenes over the triangle budget are refused before anything is built; file warnings reach the
// session.
#include "skein/error.h"
#include "skein/session/mesh_source.h"
#include "skein/session/session.h"
#include "support/test_output.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

namespace skein::session {
namespace {

const std::filesystem::path kMeshes =
    std::filesystem::path(skein::testing::testDataDir()) / "meshes";

MeshSpec sphereSpec(int resolution) {
  return {"builtin:sphere", {{"resolution", resolution}}, Mat4::Identity()};
}

TEST(SceneBudget, SixMaximumResolutionSpheresAreRefusedBeforeBuildingAny) {
  SceneSpec scene;
  scene.layers.push_back({"base", std::vector<MeshSpec>(6, sphereSpec(4096))});
  const auto start = std::chrono::steady_clock::now();
  try {
    Session s(scene);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    // The second sphere takes the total past the budget.
    EXPECT_EQ(what,
              "layers[0].meshes[1] (builtin:sphere): the scene's meshes would have 33538048 "
              "triangles so far, more than the budget of 20000000 triangles for a whole scene");
  }
  // Building even one such sphere takes seconds; refusing must not.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(SceneBudget, PrimitivesAndDeclaredFileCountsAddUp) {
  SceneSpec scene;
  scene.layers.push_back({"a", {sphereSpec(4096)}});
  scene.layers.push_back({"b", {{"builtin:box", {{"resolution", 1024}}, Mat4::Identity()}}});
  EXPECT_THROW(requireSceneWithinTriangleBudget(scene, {}), InputError);
  // A file counts what its header declares.
  EXPECT_EQ(estimateTriangleCount({(kMeshes / "pyramid.off").string(), {}, Mat4::Identity()}, {}),
            6U);
  EXPECT_EQ(estimateTriangleCount({"pyramid.ply", {}, Mat4::Identity()}, kMeshes), 6U);
  EXPECT_EQ(estimateTriangleCount(sphereSpec(32), {}), 960U);
  EXPECT_NO_THROW(requireWithinTriangleBudget(kSceneTriangleBudget));
  EXPECT_THROW(requireWithinTriangleBudget(kSceneTriangleBudget + 1), InputError);
  // A bad parameter is reported as loading would report it, before anything is built.
  SceneSpec bad;
  bad.layers.push_back({"base", {sphereSpec(32), sphereSpec(5000)}});
  try {
    Session s(bad);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "layers[0].meshes[1] (builtin:sphere): resolution: expected an integer in [3, "
              "4096], found 5000");
  }
}

TEST(SceneBudget, ADeclaredCountOverTheBudgetIsRefusedUnread) {
  const auto dir = skein::testing::freshOutputDir("budget");
  // A binary STL whose size matches 30 million triangles: sparse, so it costs no disk.
  const auto path = dir / "big.stl";
  std::string header(80, ' ');
  const std::uint32_t count = 30'000'000;
  header.append(reinterpret_cast<const char*>(&count), 4);
  skein::testing::writeBytes(path, header);
  std::filesystem::resize_file(path, 84 + 50ULL * count);
  SceneSpec scene;
  scene.layers.push_back({"base", {{path.string(), {}, Mat4::Identity()}}});
  try {
    Session s(scene);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("30000000 triangles so far, more than the budget of "
                                         "20000000"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(SessionInputs, WarningsAboutATruncatedFileReachTheSession) {
  SceneSpec scene;
  scene.layers.push_back({"base", {{"truncated.obj", {}, Mat4::Identity()}}});
  const Session s(scene, kMeshes);
  ASSERT_EQ(s.warnings().size(), 1U);
  EXPECT_NE(s.warnings()[0].find("layers[0].meshes[0] (truncated.obj): "), std::string::npos);
  EXPECT_NE(s.warnings()[0].find("line 7 does not end with a newline"), std::string::npos)
      << s.warnings()[0];
}

}  // namespace
}  // namespace skein::session
