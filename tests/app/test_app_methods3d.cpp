// The real app under Xvfb doing ILoveSketch's 3D methods from synthetic input: a symmetric pair
// with the auto tool's epipolar method (key E), and a stroke on the orthographic extrusion of an
// existing curve that snaps to where another curve crosses the surface. Strokes are known 3D
// curves projected into the app's camera; the test writes screenshots (mid-stroke, with the
// receding lines or the crossing marker, and at the end) and replays the journal.

#include "skein/geometry/surface_crossings.h"
#include "skein/io/session_replay.h"
#include "skein/tools/methods3d/crossing_snap.h"
#include "skein/view/camera.h"
#include "support/polyline_distance.h"
#include "support/test_output.h"
#include "support/xvfb.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>

namespace {

namespace fs = std::filesystem;
using skein::Polyline3;
using skein::Vec2;
using skein::Vec3;
using Curve3 = std::function<Vec3(double)>;

using skein::testing::AppRun;
using skein::testing::runAppIn;

// The camera the app looks through: the session's last camera in the 1600 x 1000 window.
skein::view::Camera appCamera(const Vec3& eye) {
  return skein::view::Camera::lookAt(eye, Vec3::Zero(), Vec3::UnitY(), 40.0, 1600, 1000);
}

nlohmann::json cameraEvent(const Vec3& eye) {
  return {{"type", "camera"},
          {"eye", {eye.x(), eye.y(), eye.z()}},
          {"target", {0, 0, 0}},
          {"up", {0, 1, 0}},
          {"fov_y_deg", 40},
          {"viewport", {1280, 800}},
          {"projection", "perspective"}};
}

std::vector<Vec2> strokeOf(const skein::view::Camera& camera, const Curve3& f, int n,
                           const Vec2& offset = Vec2::Zero()) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    out.emplace_back(camera.project(f(static_cast<double>(i) / (n - 1))).head<2>() + offset);
  }
  return out;
}

// Script events drawing a stroke through the pixels (one frame each).
void addStroke(nlohmann::json& events, const std::vector<Vec2>& px) {
  for (std::size_t i = 0; i < px.size(); ++i) {
    const char* type = i == 0 ? "mouse_down" : i + 1 == px.size() ? "mouse_up" : "mouse_move";
    events.push_back({{"type", type}, {"x", px[i].x()}, {"y", px[i].y()}, {"button", "left"}});
  }
}

void addKey(nlohmann::json& events, const std::string& key) {
  events.push_back({{"type", "key"}, {"key", key}});
}

fs::path writeJson(const fs::path& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(1);
  return path;
}

// RMS distance of the points from the true curve (densely sampled).
double rmsTo(const Polyline3& points, const Curve3& truth) {
  Polyline3 dense;
  for (int i = 0; i <= 3000; ++i) {
    dense.push_back(truth(i / 3000.0));
  }
  return skein::testing::rmsFrom<3>(points, dense);
}

// The saved document and the journal replay to the same model.
void expectSameModel(const fs::path& saved, const fs::path& journal) {
  const auto a = skein::io::replaySessionFile(saved);
  const auto b = skein::io::replaySessionFile(journal);
  EXPECT_EQ(a->document(), b->document());
}

TEST(AppMethods3d, ASymmetricPairWithTheAutoToolsEpipolarMethod) {
  const fs::path dir = skein::testing::freshTestDir();
  const Vec3 eye(1.6, 1.1, 3.8);
  writeJson(dir / "pair.json",
            {{"skein_session", 1},
             {"layers", {{{"name", "base"}, {"meshes", nlohmann::json::array()}}}},
             {"events", {cameraEvent(eye)}}});
  // A curve at x > 0 and its mirror image about x = 0 (the auto tool's symmetry plane).
  const Curve3 f = [](double u) {
    return Vec3(0.45 + 0.15 * std::sin(std::numbers::pi * u), -0.5 + u,
                0.25 * std::cos(std::numbers::pi * u));
  };
  const Curve3 mirror = [&f](double u) {
    const Vec3 p = f(u);
    return Vec3(-p.x(), p.y(), p.z());
  };
  const skein::view::Camera camera = appCamera(eye);
  nlohmann::json events = nlohmann::json::array();
  addKey(events, "6");  // the auto tool
  addKey(events, "e");  // its strokes make epipolar pairs
  addStroke(events, strokeOf(camera, f, 60));
  events.push_back({{"type", "wait"}, {"frames", 2}});
  addStroke(events, strokeOf(camera, mirror, 60));
  events.push_back({{"type", "wait"}, {"frames", 2}});
  addStroke(events, {Vec2(1500, 80), Vec2(1500, 80)});  // a tap dries the mirror's 2D curve
  events.push_back({{"type", "wait"}, {"frames", 2}});
  events.push_back({{"type", "key"}, {"key", "s"}, {"mods", {"ctrl"}}});
  const fs::path script = writeJson(dir / "script.json", {{"skein_input", 1}, {"events", events}});

  // Mid-way through the second stroke: the first stroke and the receding lines are shown.
  fs::create_directories(dir / "mid");
  fs::copy_file(dir / "pair.json", dir / "mid" / "pair.json");
  const AppRun mid = runAppIn(dir / "mid", "pair.json --input-script " + script.string() +
                                               " --frames 100 --screenshot " +
                                               (dir / "receding_lines.png").string());
  ASSERT_EQ(mid.exitCode, 0) << mid.log;
  EXPECT_GT(fs::file_size(dir / "receding_lines.png"), 10000U);

  const AppRun r = runAppIn(dir, "pair.json --input-script " + script.string() + " --journal " +
                                     (dir / "pair.journal.jsonl").string() + " --screenshot " +
                                     (dir / "pair.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.log;
  const auto replayed = skein::io::replaySessionFile(dir / "pair.journal.jsonl");
  const skein::document::Document& doc = replayed->document();
  ASSERT_EQ(doc.curveCount(), 2U) << r.log;
  const auto& curves = doc.layers[0].curves;
  EXPECT_EQ(curves[0].tool, "auto");
  EXPECT_EQ(curves[0].type, "symmetric");
  // The strokes were drawn at mouse rate (60 samples): within 1 % of the curve's size (its
  // bounding box's diagonal, 1.13) RMS.
  EXPECT_LT(rmsTo(curves[0].points, f), 0.0113) << rmsTo(curves[0].points, f);
  EXPECT_LT(rmsTo(curves[1].points, mirror), 0.0113) << rmsTo(curves[1].points, mirror);
  expectSameModel(dir / "pair.json", dir / "pair.journal.jsonl");
}

TEST(AppMethods3d, AnExtrusionStrokeSnapsToTheCrossingMarked) {
  const fs::path dir = skein::testing::freshTestDir();
  // The session: a curve crossing the surface (in the plane z = 0.4), then the generator (an arc
  // of radius 0.8 in y = 0), both drawn with the plane tool, then the view.
  const Curve3 crossing = [](double u) {
    return Vec3(0.3 + 0.8 * u, 0.25 + 0.1 * std::sin(std::numbers::pi * u), 0.4);
  };
  const Curve3 arc = [](double u) {
    const double a = 0.2 + 1.8 * u;
    return Vec3(0.8 * std::cos(a), 0.0, 0.8 * std::sin(a));
  };
  const auto planeStroke = [](const Vec3& eye, const Curve3& f, const Vec3& point,
                              const Vec3& normal) {
    const skein::view::Camera c =
        skein::view::Camera::lookAt(eye, Vec3::Zero(), Vec3::UnitY(), 40.0, 1280, 800);
    nlohmann::json points = nlohmann::json::array();
    for (int i = 0; i < 200; ++i) {
      const Vec2 p = c.project(f(i / 199.0)).head<2>();
      points.push_back({p.x(), p.y(), 8.0 * i, 1.0});
    }
    return nlohmann::json{{"type", "stroke"},
                          {"tool", "plane"},
                          {"plane",
                           {{"point", {point.x(), point.y(), point.z()}},
                            {"normal", {normal.x(), normal.y(), normal.z()}}}},
                          {"points", points}};
  };
  const Vec3 eye(2.3, 1.4, 3.3);
  nlohmann::json sessionEvents = {
      cameraEvent({0.5, 0.6, 4.0}), planeStroke({0.5, 0.6, 4.0}, crossing, {0, 0, 0.4}, {0, 0, 1}),
      cameraEvent({1.0, 4.0, 3.0}), planeStroke({1.0, 4.0, 3.0}, arc, {0, 0, 0}, {0, 1, 0}),
      cameraEvent(eye)};
  writeJson(dir / "extrude.json",
            {{"skein_session", 1},
             {"layers", {{{"name", "base"}, {"meshes", nlohmann::json::array()}}}},
             {"events", sessionEvents}});
  const auto before = skein::io::replaySessionFile(dir / "extrude.json");
  ASSERT_EQ(before->document().curveCount(), 2U);
  const skein::document::Curve generator = before->document().layers[0].curves[1];
  const std::vector<skein::tools::methods3d::SurfaceCrossing> found =
      skein::tools::methods3d::surfaceCrossings(
          before->document(),
          skein::geometry::ExtrudedSurface::fromCurve(generator.points, Vec3::UnitY()),
          generator.id);
  ASSERT_EQ(found.size(), 1U);
  const Vec3 x = found[0].point;
  // A curve on the extrusion ending at the crossing, drawn 5 px off its image.
  const double a1 = std::atan2(x.z(), x.x());
  const Curve3 onSurface = [a1, h1 = x.y()](double u) {
    const double a = 1.45 + (a1 - 1.45) * u;
    const double h = 0.75 * (1.0 - u) + h1 * u + 0.05 * std::sin(std::numbers::pi * u);
    return Vec3(0.8 * std::cos(a), h, 0.8 * std::sin(a));
  };
  nlohmann::json events = nlohmann::json::array();
  addKey(events, "a");  // auto-tumble off: the stroke is drawn in the view it was planned for
  addKey(events, "9");  // the orthographic plane normal to x, then on to the extrusions
  for (int i = 0; i < 4; ++i) {
    addKey(events, "]");  // normal y, normal z, extrude along x, extrude along y
  }
  events.push_back({{"type", "wait"}, {"frames", 2}});
  addStroke(events, strokeOf(appCamera(eye), onSurface, 60, {3.0, 4.0}));
  events.push_back({{"type", "wait"}, {"frames", 2}});
  events.push_back({{"type", "key"}, {"key", "s"}, {"mods", {"ctrl"}}});
  const fs::path script = writeJson(dir / "script.json", {{"skein_input", 1}, {"events", events}});

  fs::create_directories(dir / "mid");
  fs::copy_file(dir / "extrude.json", dir / "mid" / "extrude.json");
  const AppRun mid = runAppIn(dir / "mid", "extrude.json --input-script " + script.string() +
                                               " --frames 45 --screenshot " +
                                               (dir / "extrusion_stroke.png").string());
  ASSERT_EQ(mid.exitCode, 0) << mid.log;
  EXPECT_GT(fs::file_size(dir / "extrusion_stroke.png"), 10000U);

  const AppRun r = runAppIn(dir, "extrude.json --input-script " + script.string() + " --journal " +
                                     (dir / "extrude.journal.jsonl").string() + " --screenshot " +
                                     (dir / "extrusion.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.log;
  const auto replayed = skein::io::replaySessionFile(dir / "extrude.journal.jsonl");
  ASSERT_EQ(replayed->document().curveCount(), 3U) << r.log;
  const skein::document::Curve& c = replayed->document().layers[0].curves[2];
  EXPECT_EQ(c.tool, "ortho_extrude");
  EXPECT_LT((c.points.back() - x).norm(), 1e-9);
  EXPECT_NE(replayed->timings().back().outcome.detail.find("snapped end"), std::string::npos)
      << replayed->timings().back().outcome.detail;
  expectSameModel(dir / "extrude.json", dir / "extrude.journal.jsonl");
}

}  // namespace
