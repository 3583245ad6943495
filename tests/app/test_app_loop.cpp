// The real app under Xvfb closing a loop of shell strokes over a sphere (SecondSkin section 4):
// on a new layer, four shell strokes along the sides of a square over the sphere; while the
// fourth is drawn the app shows the loop about to close (and its patch, shaded); as it ends the
// loop becomes a Coons patch; a Ctrl-click on the patch makes the volume it sandwiches with the
// sphere. The model has the patch (boundary = the four curves) and a closed volume whose size is
// what the patch and the sphere say (measured here from the patch alone: the cone from the
// sphere's centre to the patch less the sphere's sector under it); the journal replays equal.
// Screenshots: loop_preview.png (the fourth stroke held), loop_patch.png, loop_volume.png (after
// a tumble).

#include "skein/io/model_json.h"
#include "skein/io/session_replay.h"
#include "support/test_output.h"
#include "support/xvfb.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace {
// A namespace of its own: a unity batch (cmake/unity.cmake) compiles this file with other
// tests whose helpers have the same names.
namespace app_loop {

namespace fs = std::filesystem;
using skein::Vec2;
using skein::Vec3;

// Runs the real app in `dir` on an Xvfb server of its own; its output goes to dir/log.txt.
int runApp(const fs::path& dir, const std::string& args) {
  return skein::testing::runAppIn(dir, args).exitCode;
}

std::string logOf(const fs::path& dir) {
  std::ifstream f(dir / "log.txt");
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Input script events and the frames they take (one each; a wait its count).
struct Script {
  nlohmann::json events = nlohmann::json::array();
  int frames = 0;

  void add(nlohmann::json e) {
    frames += e.value("type", "") == "wait" ? e.at("frames").get<int>() : 1;
    events.push_back(std::move(e));
  }
  void write(const fs::path& path) const {
    std::ofstream(path) << nlohmann::json{{"skein_input", 1}, {"events", events}};
  }
};

// The shell tool's "Auto" choice: the first choice, then five back (the shell tool's five
// presets are the last choices).
void selectShell(Script& s) {
  s.add({{"type", "key"}, {"key", "1"}});
  for (int i = 0; i < 5; ++i) {
    s.add({{"type", "key"}, {"key", "["}});
  }
}

// A left drag through `px` with shift held (a straight stroke over the sphere reads as a tangent
// plane curve, a straight line touching the shell; shift swaps it to the shell projection, a
// curve on the shell, as an artist closing a loop over the sphere would); without `release` the
// button stays down after the last move.
void addStroke(Script& s, const std::vector<Vec2>& px, bool release = true) {
  selectShell(s);
  for (std::size_t i = 0; i < px.size(); ++i) {
    const bool last = i + 1 == px.size();
    const char* type = i == 0 ? "mouse_down" : last && release ? "mouse_up" : "mouse_move";
    s.add({{"type", type},
           {"x", px[i].x()},
           {"y", px[i].y()},
           {"button", "left"},
           {"mods", {"shift"}}});
  }
  s.add({{"type", "wait"}, {"frames", 2}});
}

std::vector<Vec2> line(const Vec2& a, const Vec2& b, int n = 30) {
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) {
    out.emplace_back(a + (b - a) * i / n);
  }
  return out;
}

// The volume enclosed by a closed triangle mesh (divergence theorem).
double meshVolume(const std::vector<Vec3>& v, const std::vector<skein::Vec3i>& triangles) {
  double sum = 0.0;
  for (const skein::Vec3i& t : triangles) {
    sum += v[t[0]].dot(v[t[1]].cross(v[t[2]])) / 6.0;
  }
  return sum;
}

// The volume between a patch over the unit sphere centred at the origin and the sphere, along
// rays from the centre: the cone from the centre to the patch's triangles less the unit sphere's
// sector over the same solid angle (triangle solid angles by Van Oosterom and Strackee).
double volumeOverUnitSphere(const std::vector<Vec3>& v,
                            const std::vector<skein::Vec3i>& triangles) {
  double cone = 0.0;
  double solidAngle = 0.0;
  for (const skein::Vec3i& t : triangles) {
    const Vec3& a = v[t[0]];
    const Vec3& b = v[t[1]];
    const Vec3& c = v[t[2]];
    const double triple = a.dot(b.cross(c));
    cone += triple / 6.0;
    const double la = a.norm();
    const double lb = b.norm();
    const double lc = c.norm();
    solidAngle +=
        2.0 * std::atan2(triple, la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return std::abs(cone) - std::abs(solidAngle) / 3.0;
}

TEST(AppLoop, FourShellStrokesOverASphereMakeAPatchAndCtrlClickMakesItsVolume) {
  const fs::path dir = skein::testing::freshTestDir();
  // The unit sphere seen from 4.5 units away in the 1600 x 1000 window: its silhouette is a
  // circle of about 313 px around the centre.
  const nlohmann::json session = {
      {"skein_session", 1},
      {"layers",
       {{{"name", "body"},
         {"meshes", {{{"source", "builtin:sphere"}, {"radius", 1.0}, {"resolution", 96}}}}}}},
      {"events",
       {{{"type", "camera"},
         {"eye", {0, 0, 4.5}},
         {"target", {0, 0, 0}},
         {"up", {0, 1, 0}},
         {"fov_y_deg", 40},
         {"viewport", {1600, 1000}},
         {"projection", "perspective"}}}}};
  for (const char* name : {"loop_preview.json", "loop_patch.json", "loop.json"}) {
    std::ofstream(dir / name) << session.dump(1);
  }
  const Vec2 centre(800, 500);
  // A square of 500 px over the sphere, clockwise on screen, its corners just outside the
  // silhouette (in the air: the curves' height above the sphere); a stroke along each side.
  const std::vector<Vec2> corners = {centre + Vec2(-250, -250), centre + Vec2(250, -250),
                                     centre + Vec2(250, 250), centre + Vec2(-250, 250)};
  Script drawn;
  drawn.add({{"type", "key"}, {"key", "l"}});  // a new layer, drawn into
  for (std::size_t k = 0; k < 3; ++k) {
    addStroke(drawn, line(corners[k], corners[k + 1]));
  }
  // The fourth stroke held at its end: the loop about to close.
  Script preview = drawn;
  addStroke(preview, line(corners[3], corners[0]), false);
  preview.write(dir / "preview.json");
  addStroke(drawn, line(corners[3], corners[0]));
  drawn.add({{"type", "wait"}, {"frames", 3}});
  drawn.write(dir / "patch.json");
  // Then a Ctrl-click on the patch, and Ctrl+S.
  Script full = drawn;
  for (const char* type : {"mouse_down", "mouse_up"}) {
    full.add({{"type", type},
              {"x", centre.x() + 20},
              {"y", centre.y() - 10},
              {"button", "left"},
              {"mods", {"ctrl"}}});
  }
  full.add({{"type", "wait"}, {"frames", 3}});
  // A tumble (right drag) to see the volume from above and the side, then Ctrl+S.
  full.add({{"type", "drag"},
            {"button", "right"},
            {"from", {1200, 500}},
            {"to", {1320, 380}},
            {"steps", 20}});
  full.add({{"type", "wait"}, {"frames", 3}});
  full.add({{"type", "key"}, {"key", "s"}, {"mods", {"ctrl"}}});
  full.add({{"type", "wait"}, {"frames", 2}});
  full.write(dir / "full.json");

  ASSERT_EQ(runApp(dir, "loop_preview.json --input-script preview.json --frames " +
                            std::to_string(preview.frames) + " --screenshot " +
                            (dir / "loop_preview.png").string()),
            0)
      << logOf(dir);
  ASSERT_EQ(runApp(dir, "loop_patch.json --input-script patch.json --frames " +
                            std::to_string(drawn.frames) + " --screenshot " +
                            (dir / "loop_patch.png").string()),
            0)
      << logOf(dir);
  ASSERT_EQ(runApp(dir,
                   "loop.json --input-script full.json --journal loop.journal.jsonl "
                   "--screenshot " +
                       (dir / "loop_volume.png").string()),
            0)
      << logOf(dir);
  for (const char* png : {"loop_preview.png", "loop_patch.png", "loop_volume.png"}) {
    EXPECT_GT(fs::file_size(dir / png), 10000U) << png;
  }

  const auto replayed = skein::io::replaySessionFile(dir / "loop.journal.jsonl");
  const skein::document::Document& doc = replayed->document();
  doc.validate();
  ASSERT_EQ(doc.layers.size(), 2U);
  const skein::document::Layer& layer = doc.layer("layer 2");
  ASSERT_EQ(layer.curves.size(), 4U) << logOf(dir);
  std::vector<skein::document::Id> curveIds;
  for (const auto& c : layer.curves) {
    EXPECT_EQ(c.tool, "shell");
    EXPECT_EQ(c.type, "shell_projection") << c.id;
    curveIds.push_back(c.id);
  }
  ASSERT_EQ(layer.surfaces.size(), 1U);
  ASSERT_EQ(layer.volumes.size(), 1U);
  const skein::document::Surface& patch = layer.surfaces[0];
  const skein::document::Volume& volume = layer.volumes[0];
  EXPECT_EQ(volume.surfaces, std::vector<skein::document::Id>{patch.id});

  // The model as the CLI and the app write it.
  const nlohmann::json model = skein::io::modelToJson(*replayed);
  ASSERT_EQ(model.at("surfaces").size(), 1U);
  const nlohmann::json& surface = model.at("surfaces")[0];
  EXPECT_EQ(surface.at("type"), "coons");
  std::vector<std::string> boundary = surface.at("boundary").get<std::vector<std::string>>();
  std::sort(boundary.begin(), boundary.end());
  std::sort(curveIds.begin(), curveIds.end());
  EXPECT_EQ(boundary, curveIds);
  EXPECT_EQ(surface.at("grid"), nlohmann::json({17, 17}));
  ASSERT_EQ(model.at("volumes").size(), 1U);
  EXPECT_EQ(model.at("volumes")[0].at("closed"), true);
  EXPECT_EQ(model.at("volumes")[0].at("surfaces"), nlohmann::json({patch.id}));

  // The patch lies over the sphere, outside it; the volume is what the patch and the sphere
  // enclose. The footprints are the closest points on the tessellated sphere (resolution 96)
  // where the analytic estimate uses the exact sphere, hence a few percent.
  for (const Vec3& v : patch.vertices) {
    EXPECT_GT(v.norm(), 1.05);  // measured: the boundary at 1.107, the middle bulging to 1.557
  }
  const double measured = meshVolume(volume.vertices, volume.triangles);
  const double expected = volumeOverUnitSphere(patch.vertices, patch.triangles);
  EXPECT_GT(expected, 0.01);
  EXPECT_NEAR(measured, expected, 0.03 * expected) << "mesh " << measured << " vs " << expected;
  std::cout << "volume: mesh " << measured << ", patch over the sphere " << expected << " ("
            << 100.0 * (measured - expected) / expected << " %)\n";

  // The saved document replays to the same model as the journal.
  EXPECT_EQ(skein::io::replaySessionFile(dir / "loop.json")->document(), doc);
  std::ofstream(dir / "model.json") << model.dump(1);
}

}  // namespace app_loop
}  // namespace
