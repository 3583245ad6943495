// The real app in a real window under Xvfb: synthetic mouse input draws strokes, a frame is
// rendered to PNG, and the app exits cleanly leaving a replayable journal.
#include "skein/io/session_replay.h"

#include "support/test_output.h"
#include "support/xvfb.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <variant>

namespace {

namespace fs = std::filesystem;

TEST(AppWindow, DrawsFromSyntheticInputUnderXvfbAndExitsCleanly) {
  ASSERT_EQ(std::system("command -v Xvfb >/dev/null"), 0)
      << "Xvfb is missing: run scripts/install_deps.sh";
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path png = dir / "frame.png";
  const fs::path journal = dir / "session.journal.jsonl";
  // A user's window: 4 samples a pixel (the other window tests draw one, SKEIN_GL_SAMPLES=0).
  const skein::testing::AppRun run = skein::testing::runAppIn(
      dir,
      "--input-script " +
          (fs::path(skein::testing::testDataDir()) / "app_draw_stroke.json").string() +
          " --screenshot " + png.string() + " --journal " + journal.string(),
      "SKEIN_GL_SAMPLES=4");
  ASSERT_NE(run.exitCode, -1) << run.log;
  EXPECT_EQ(run.exitCode, 0) << run.log;
  ASSERT_TRUE(fs::exists(png)) << run.log;
  EXPECT_GT(fs::file_size(png), 10000U);  // a real picture, not an empty frame
  const auto replayed = skein::io::replaySessionFile(journal);
  EXPECT_EQ(replayed->document().curveCount(), 2U);
  if (std::getenv("SKEIN_KEEP_TEST_OUTPUT") == nullptr) {
    fs::remove_all(dir);
  }
}

using skein::testing::AppRun;
using skein::testing::runAppIn;

TEST(AppWindow, ABadSampleCountInTheEnvironmentIsNamedAndOpensNoDocument) {
  const fs::path dir = skein::testing::freshTestDir();
  for (const char* bad : {"lots", "-1", "17", "4x"}) {
    const AppRun run = runAppIn(dir, "sketch.skein.json", std::string("SKEIN_GL_SAMPLES=") + bad);
    EXPECT_EQ(run.exitCode, 2) << bad << ": " << run.log;
    EXPECT_NE(run.log.find("SKEIN_GL_SAMPLES"), std::string::npos) << run.log;
    EXPECT_NE(run.log.find(std::string("'") + bad + "'"), std::string::npos) << run.log;
    EXPECT_FALSE(fs::exists(dir / "sketch.skein.json"));
    EXPECT_FALSE(fs::exists(dir / "sketch.skein.json.journal.jsonl"));
  }
}

// The bundled drawing script with Ctrl+S at the end.
fs::path drawAndSaveScript(const fs::path& dir) {
  std::ifstream in(fs::path(skein::testing::testDataDir()) / "app_draw_stroke.json");
  nlohmann::json script = nlohmann::json::parse(in);
  script["events"].push_back({{"type", "key"}, {"key", "s"}, {"mods", {"ctrl"}}});
  const fs::path path = dir / "draw_and_save.json";
  std::ofstream(path) << script.dump();
  return path;
}

TEST(AppWindow, ARelativeDocumentPathSavesWithCtrlS) {
  const fs::path dir = skein::testing::freshTestDir();
  std::ofstream(dir / "rel.json")
      << R"({"skein_session": 1, "layers": [{"name": "base", "meshes": [{"source": "builtin:sphere"}]}], "events": []})";
  const AppRun r = runAppIn(dir, "rel.json --input-script " + drawAndSaveScript(dir).string());
  ASSERT_EQ(r.exitCode, 0) << r.log;
  EXPECT_EQ(r.log.find("cannot make absolute path"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("saved " + (dir / "rel.json").string()), std::string::npos) << r.log;
  EXPECT_EQ(skein::io::replaySessionFile(dir / "rel.json")->document().curveCount(), 2U);
}

TEST(AppWindow, QuittingAnUntitledDocumentWithOnQuitSaveNeverReplacesAnEarlierSketch) {
  const fs::path dir = skein::testing::freshTestDir();
  std::ofstream(dir / "untitled.skein.json") << "an earlier sketch\n";
  const AppRun r = runAppIn(
      dir, "--on-quit save --input-script " +
               (fs::path(skein::testing::testDataDir()) / "app_draw_stroke.json").string());
  ASSERT_EQ(r.exitCode, 0) << r.log;
  std::ifstream earlier(dir / "untitled.skein.json");
  EXPECT_EQ(
      std::string((std::istreambuf_iterator<char>(earlier)), std::istreambuf_iterator<char>()),
      "an earlier sketch\n");
  ASSERT_TRUE(fs::exists(dir / "untitled-2.skein.json")) << r.log;
  EXPECT_EQ(skein::io::replaySessionFile(dir / "untitled-2.skein.json")->document().curveCount(),
            2U);
}

TEST(AppWindow, UnsavedWorkLeftInTheJournalIsRecoveredOnReopening) {
  const fs::path dir = skein::testing::freshTestDir();
  std::ofstream(dir / "doc.json")
      << R"({"skein_session": 1, "layers": [{"name": "base", "meshes": [{"source": "builtin:sphere"}]}], "events": []})";
  // Quit without saving (the default under a script keeps the journal), as a crash would.
  const AppRun drawn = runAppIn(
      dir, "doc.json --input-script " +
               (fs::path(skein::testing::testDataDir()) / "app_draw_stroke.json").string());
  ASSERT_EQ(drawn.exitCode, 0) << drawn.log;
  EXPECT_EQ(skein::io::replaySessionFile(dir / "doc.json")->document().curveCount(), 0U);
  // Reopened with the prompt answered in advance, then saved on quit.
  const AppRun reopened = runAppIn(dir, "doc.json --recovery recover --on-quit save --frames 3");
  ASSERT_EQ(reopened.exitCode, 0) << reopened.log;
  EXPECT_NE(reopened.log.find("saved " + (dir / "doc.json").string()), std::string::npos)
      << reopened.log;
  EXPECT_EQ(skein::io::replaySessionFile(dir / "doc.json")->document().curveCount(), 2U);
  EXPECT_FALSE(fs::exists(dir / "doc.json.journal.jsonl.bak"));  // recovered, so not kept
}

// Multi-stroke inking in the real app: three strokes along one arc with the auto tool make one
// curve (refined twice, while its ink is wet), and a click (a tap) dries it. The screenshots of
// this script (wet at frame 98, dry at the end) are in docs/ink.md.
TEST(AppWindow, ThreeStrokesAlongOneArcAndATapMakeOneDryCurve) {
  const fs::path dir = skein::testing::freshTestDir();
  const AppRun run = runAppIn(
      dir,
      "--input-script " +
          (fs::path(skein::testing::testDataDir()) / "app_ink_three_strokes_tap.json").string() +
          " --screenshot " + (dir / "dry.png").string() + " --journal " +
          (dir / "ink.journal.jsonl").string());
  ASSERT_EQ(run.exitCode, 0) << run.log;
  EXPECT_GT(fs::file_size(dir / "dry.png"), 10000U);
  const auto replayed = skein::io::replaySessionFile(dir / "ink.journal.jsonl");
  ASSERT_EQ(replayed->document().curveCount(), 1U);
  EXPECT_EQ(replayed->document().layers[0].curves[0].strokes.size(), 3U);
  EXPECT_TRUE(replayed->document().toolState.values().empty());  // dried by the tap
  EXPECT_EQ(replayed->timings().back().outcome.gesture, "tap");
}

TEST(AppWindow, PaperModeTurnsPagesAndTheJournalReplaysThem) {
  // Two curves on page 1, a flip dragged from the bottom-right corner, a curve on page 2, B back
  // to page 1, then a tear dragged from the top-right corner and held (not released).
  const fs::path dir = skein::testing::freshTestDir();
  const AppRun run = runAppIn(
      dir, "--input-script " +
               (fs::path(skein::testing::testDataDir()) / "app_paper_pages.json").string() +
               " --screenshot " + (dir / "paper.png").string() + " --journal " +
               (dir / "paper.journal.jsonl").string());
  ASSERT_EQ(run.exitCode, 0) << run.log;
  EXPECT_GT(fs::file_size(dir / "paper.png"), 10000U);
  const auto replayed = skein::io::replaySessionFile(dir / "paper.journal.jsonl");
  const skein::document::Document& doc = replayed->document();
  ASSERT_EQ(doc.curveCount(), 3U);
  const auto* book = doc.toolState.find("sketchbook.book").get();
  ASSERT_NE(book, nullptr);
  nlohmann::json state = book->toJson();
  EXPECT_EQ(state["views"].size(), 2U) << state;  // both pages were left in the paper view
  state.erase("views");
  EXPECT_EQ(state, nlohmann::json::parse(R"({"pages": [1, 2], "current": 1, "next_number": 3,
                                             "auto_rotate": false})"));
  EXPECT_EQ(replayed->camera().projection, skein::view::Projection::Orthographic);
}

// Auto-tumble in the real app: two spheres seen nearly edge-on to the plane x = 0 between them
// (sketchability 0.15); key 9 picks that orthographic plane, the view tumbles one camera event a
// frame until it exceeds 0.8, and a stroke then lands on the plane. The screenshots of this
// script and of app_sketchability_low.json (auto-tumble off) are in docs/methods3d.md.
TEST(AppWindow, PickingASketchSurfaceTumblesTheViewAndTheJournalHoldsThePath) {
  const fs::path dir = skein::testing::freshTestDir();
  fs::copy_file(fs::path(skein::testing::testDataDir()) / "sessions" / "two_spheres_edge_on.json",
                dir / "spheres.json");
  const AppRun run = runAppIn(
      dir, "spheres.json --input-script " +
               (fs::path(skein::testing::testDataDir()) / "app_auto_tumble.json").string() +
               " --screenshot " + (dir / "tumbled.png").string() + " --journal " +
               (dir / "tumble.journal.jsonl").string());
  ASSERT_EQ(run.exitCode, 0) << run.log;
  EXPECT_GT(fs::file_size(dir / "tumbled.png"), 10000U);
  const auto replayed = skein::io::replaySessionFile(dir / "tumble.journal.jsonl");
  std::size_t cameras = 0;
  for (const skein::session::Event& e : replayed->events()) {
    cameras += std::holds_alternative<skein::session::CameraEvent>(e) ? 1 : 0;
  }
  EXPECT_GE(cameras, 1U + 12U);  // the file's camera, then the path
  // |x . v| from the scene centre (the origin) to the eye: above 0.8 at the end.
  const skein::view::Camera& c = replayed->camera();
  EXPECT_GT(std::abs(c.eye.normalized().x()), 0.8);
  ASSERT_EQ(replayed->document().curveCount(), 1U);
  for (const skein::Vec3& p : replayed->document().layers[0].curves[0].points) {
    EXPECT_NEAR(p.x(), 0.0, 1e-9);
  }
}

// Oversketching in the real app: an arc with the auto tool, a tap to dry it, and a stroke over its
// middle bulging 70 px up replace the middle of the curve in place (the screenshot of this script
// is in docs/ink.md).
TEST(AppWindow, AStrokeOverADryCurveOversketchesIt) {
  const fs::path dir = skein::testing::freshTestDir();
  const AppRun run = runAppIn(
      dir, "--input-script " +
               (fs::path(skein::testing::testDataDir()) / "app_ink_oversketch.json").string() +
               " --screenshot " + (dir / "oversketch.png").string() + " --journal " +
               (dir / "ink.journal.jsonl").string());
  ASSERT_EQ(run.exitCode, 0) << run.log;
  const auto replayed = skein::io::replaySessionFile(dir / "ink.journal.jsonl");
  ASSERT_EQ(replayed->document().curveCount(), 1U);
  EXPECT_EQ(replayed->document().layers[0].curves[0].strokes.size(), 2U);
  EXPECT_NE(replayed->timings().back().outcome.detail.find("oversketched c1"), std::string::npos)
      << replayed->timings().back().outcome.detail;
}

// Automatic connection in the real app: an arc, a tap that dries it, and a stroke from its end on
// along the same circle; the new curve is wet (frame 92: two curves), and when it dries the app
// records its settling (ink_dry) and it is connected: one curve of two strokes. The screenshots
// of this script are in docs/ink.md.
TEST(AppWindow, ACurveStartingAtACurvesEndConnectsWhenItDries) {
  const fs::path dir = skein::testing::freshTestDir();
  const AppRun run = runAppIn(
      dir, "--input-script " +
               (fs::path(skein::testing::testDataDir()) / "app_ink_connect.json").string() +
               " --screenshot " + (dir / "connect.png").string() + " --journal " +
               (dir / "ink.journal.jsonl").string());
  ASSERT_EQ(run.exitCode, 0) << run.log;
  const auto replayed = skein::io::replaySessionFile(dir / "ink.journal.jsonl");
  ASSERT_EQ(replayed->document().curveCount(), 1U);
  EXPECT_EQ(replayed->document().layers[0].curves[0].strokes.size(), 2U);
  const auto* settle = std::get_if<skein::session::CommandEvent>(&replayed->events().back());
  ASSERT_NE(settle, nullptr);
  EXPECT_EQ(settle->name, "ink_dry");
  EXPECT_TRUE(replayed->document().toolState.values().empty());
}

}  // namespace
