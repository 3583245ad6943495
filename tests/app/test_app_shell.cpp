// The real app under Xvfb sketching SecondSkin's layered curves from synthetic input: a new layer
// (key L, which makes it the drawing layer) over a sphere, then with the shell tool a shell
// contour (half a circle just outside the silhouette), a shell projection (a gentle arc across
// the sphere, read as a tangent plane curve and swapped by shift) and a normal plane curve (from
// inside the silhouette outward along the projected normal). The test writes the screenshot and
// replays the journal.

#include "skein/io/model_json.h"
#include "skein/io/session_replay.h"
#include "skein/tools/shell/shell_tool.h"
#include "support/test_output.h"
#include "support/xvfb.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace {
// A namespace of its own: a unity batch (cmake/unity.cmake) compiles this file with other
// tests whose helpers have the same names.
namespace app_shell {

namespace fs = std::filesystem;
using skein::Vec2;

// Runs the real app in `dir` on an Xvfb server of its own; its output goes to dir/log.txt.
int runApp(const fs::path& dir, const std::string& args) {
  return skein::testing::runAppIn(dir, args).exitCode;
}

std::string logOf(const fs::path& dir) {
  std::ifstream f(dir / "log.txt");
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Selects the shell tool's "Auto" choice: the first choice, then five back (the shell tool's five
// presets are the last choices, whatever presets the tools before it offer now).
void selectShell(nlohmann::json& events) {
  events.push_back({{"type", "key"}, {"key", "1"}});
  for (int i = 0; i < 5; ++i) {
    events.push_back({{"type", "key"}, {"key", "["}});
  }
}

void addStroke(nlohmann::json& events, const std::vector<Vec2>& px,
               const std::vector<std::string>& mods = {}) {
  selectShell(events);
  for (std::size_t i = 0; i < px.size(); ++i) {
    const char* type = i == 0 ? "mouse_down" : i + 1 == px.size() ? "mouse_up" : "mouse_move";
    nlohmann::json e = {{"type", type}, {"x", px[i].x()}, {"y", px[i].y()}, {"button", "left"}};
    if (!mods.empty()) {
      e["mods"] = mods;
    }
    events.push_back(std::move(e));
  }
  events.push_back({{"type", "wait"}, {"frames", 2}});
}

TEST(AppShell, AShellContourAShellProjectionAndANormalCurveOverASphereOnANewLayer) {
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
  std::ofstream(dir / "shell.json") << session.dump(1);
  const Vec2 centre(800, 500);
  const double pi = std::numbers::pi;
  nlohmann::json events = nlohmann::json::array();
  events.push_back({{"type", "key"}, {"key", "l"}});  // a new layer, drawn into
  std::vector<Vec2> contour;
  for (int i = 0; i <= 60; ++i) {
    const double a = -pi * (0.92 - 0.84 * i / 60.0);
    contour.push_back(centre + 348.0 * Vec2(std::cos(a), std::sin(a)));
  }
  addStroke(events, contour);
  std::vector<Vec2> across;
  for (int i = 0; i <= 60; ++i) {
    const double a = -pi / 2 - 0.36 + 0.72 * i / 60.0;
    across.push_back(centre + Vec2(0, 1020) + 900.0 * Vec2(std::cos(a), std::sin(a)));
  }
  addStroke(events, across, {"shift"});
  std::vector<Vec2> normal;
  const double a = 20.0 * pi / 180;
  for (int i = 0; i <= 40; ++i) {
    normal.push_back(centre + (150.0 + 300.0 * i / 40) * Vec2(std::cos(a), std::sin(a)));
  }
  addStroke(events, normal);
  events.push_back({{"type", "wait"}, {"frames", 3}});
  events.push_back({{"type", "key"}, {"key", "s"}, {"mods", {"ctrl"}}});
  std::ofstream(dir / "script.json") << nlohmann::json{{"skein_input", 1}, {"events", events}};

  ASSERT_EQ(runApp(dir,
                   "shell.json --input-script script.json --journal shell.journal.jsonl "
                   "--screenshot " +
                       (dir / "shell_layers.png").string()),
            0)
      << logOf(dir);
  EXPECT_GT(fs::file_size(dir / "shell_layers.png"), 10000U);
  const auto replayed = skein::io::replaySessionFile(dir / "shell.journal.jsonl");
  const skein::document::Document& doc = replayed->document();
  ASSERT_EQ(doc.layers.size(), 2U);
  EXPECT_EQ(replayed->drawingLayer(), "layer 2");
  EXPECT_EQ(replayed->baseLayer(), "body");
  const auto& curves = doc.layer("layer 2").curves;
  ASSERT_EQ(curves.size(), 3U) << logOf(dir);
  EXPECT_EQ(curves[0].type, "shell_contour");
  EXPECT_TRUE(curves[0].data.get<skein::tools::shell::ShellInfo>("shell.info")->matched);
  EXPECT_EQ(curves[1].type, "shell_projection");
  EXPECT_TRUE(curves[1].data.get<skein::tools::shell::ShellInfo>("shell.info")->swapped);
  EXPECT_EQ(curves[2].type, "normal_plane");
  for (const auto& c : curves) {
    EXPECT_EQ(c.tool, "shell");
  }
  // The saved document replays to the same model as the journal.
  EXPECT_EQ(skein::io::replaySessionFile(dir / "shell.json")->document(), doc);
  std::ofstream(dir / "model.json") << skein::io::modelToJson(*replayed).dump(1);
}

}  // namespace app_shell
}  // namespace
