// The skip tool in the app (Skippy, docs/skippy.md "In the app"): the input controller turns the
// wheel while drawing into the stroke's depth_steps, a click on a segment into skip_depth, a
// Ctrl-click into add_transient, the wheel over a transient into scale_transient and a
// Shift-click into remove_transient; and the real app under Xvfb wraps a curve around a torus.

#include "app/document_controller.h"
#include "app/input_controller.h"

#include "skein/io/session_replay.h"
#include "skein/tools/skip/skip_tool.h"
#include "support/test_output.h"
#include "support/xvfb.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>

namespace skein::app {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

nlohmann::json cameraJson(const Vec3& eye, const Vec3& target) {
  return {{"type", "camera"},
          {"eye", {eye.x(), eye.y(), eye.z()}},
          {"target", {target.x(), target.y(), target.z()}},
          {"up", {0, 1, 0}},
          {"fov_y_deg", 40},
          {"viewport", {1600, 1000}},
          {"projection", "perspective"}};
}

view::Camera cameraOf(const Vec3& eye, const Vec3& target) {
  return view::Camera::lookAt(eye, target, Vec3::UnitY(), 40.0, 1600, 1000);
}

// --- The input controller (no window) ---

class SkipAppLogic : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = skein::testing::freshTestDir();
    const nlohmann::json session = {
        {"skein_session", 1},
        {"layers",
         {{{"name", "body"},
           {"meshes", {{{"source", "builtin:sphere"}, {"radius", 1.0}, {"resolution", 96}}}}}}},
        {"events", {cameraJson({0, 0, 4.5}, {0, 0, 0})}}};
    std::ofstream(dir_ / "sphere.json") << session.dump(1);
    doc_ = std::make_unique<DocumentController>(dir_ / "sphere.json", findDefaultScene(),
                                                dir_ / "sphere.journal.jsonl");
    // The sphere's distance field, built in the background from the opening, is ready before the
    // first stroke (as when a user starts drawing a moment later): its live work is reused.
    for (int i = 0; i < 6000 && !doc_->fieldsInProgress().empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    input_ = std::make_unique<InputController>(*doc_);
    input_->setViewport(1600, 1000);
    const std::vector<ToolChoice> choices = input_->toolChoices();
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (choices[i].tool == "skip") {
        input_->setChoice(i, false);
      }
    }
    ASSERT_EQ(input_->choice().tool, "skip");
  }
  void TearDown() override { fs::remove_all(dir_); }

  InputEvent event(InputEvent::Kind kind, const Vec2& p, Modifiers mods = {}) {
    InputEvent e;
    e.kind = kind;
    e.position = p;
    e.modifiers = mods;
    clock_ += 8.0;
    e.timeMs = clock_;
    return e;
  }
  void click(const Vec2& p, Modifiers mods = {}) {
    input_->handle(event(InputEvent::Kind::MouseDown, p, mods));
    input_->handle(event(InputEvent::Kind::MouseUp, p, mods));
  }
  void scroll(const Vec2& at, double steps) {
    input_->handle(event(InputEvent::Kind::MouseMove, at));
    InputEvent e = event(InputEvent::Kind::Scroll, at);
    e.scroll = steps;
    input_->handle(e);
  }
  const session::Session& session() const { return doc_->session(); }

  fs::path dir_;
  std::unique_ptr<DocumentController> doc_;
  std::unique_ptr<InputController> input_;
  double clock_ = 1000.0;
};

// The tilted circle of the skip tests (a great circle of |p| = 1.3 about the unit sphere, tilted
// 60 degrees): its upper pass (theta near 90 degrees) and lower pass (270) cross the sphere.
Vec3 tilted(double theta) {
  return 1.3 * (std::cos(theta) * Vec3::UnitX() +
                std::sin(theta) * Vec3(0.0, std::cos(kPi / 3.0), std::sin(kPi / 3.0)));
}

double upperZ(const Polyline3& points) {
  double z = 0.0;
  for (const Vec3& p : points) {
    z += p.y() > 0.3 ? p.z() : 0.0;
  }
  return z;
}

const document::Curve& lastCurve(const session::Session& s) {
  return s.document().layers.back().curves.back();
}

TEST_F(SkipAppLogic, TheWheelWhileDrawingStepsTheLastSegmentAndReplaysTheSame) {
  const view::Camera camera = session().camera();
  std::vector<Vec2> pixels;
  for (int i = 0; i < 300; ++i) {
    pixels.emplace_back(
        camera.project(tilted((-20.0 + 390.0 * i / 299.0) / 180.0 * kPi)).head<2>());
  }
  // Point 141 (theta 164 degrees) is past the upper pass, off the sphere: the wheel steps it.
  const std::size_t stepAt = 141;
  input_->handle(event(InputEvent::Kind::MouseDown, pixels[0]));
  for (std::size_t i = 1; i <= stepAt; ++i) {
    input_->handle(event(InputEvent::Kind::MouseMove, pixels[i]));
  }
  const Polyline3 before = input_->strokePreview().curvesOf(tools::PreviewRole::Result).at(0);
  const view::Camera viewBefore = input_->viewCamera();
  InputEvent wheel = event(InputEvent::Kind::Scroll, pixels[stepAt]);
  wheel.scroll = 1.0;
  input_->handle(wheel);
  EXPECT_EQ(input_->viewCamera(), viewBefore) << "the wheel does not dolly while drawing";
  // The preview shows it at once: the upper pass is on the other side.
  const Polyline3 after = input_->strokePreview().curvesOf(tools::PreviewRole::Result).at(0);
  EXPECT_LT(upperZ(after) * upperZ(before), 0.0);
  for (std::size_t i = stepAt + 1; i < pixels.size(); ++i) {
    input_->handle(event(InputEvent::Kind::MouseMove, pixels[i]));
  }
  input_->handle(event(InputEvent::Kind::MouseUp, pixels.back()));
  ASSERT_EQ(session().document().curveCount(), 1U);
  const auto& stroke = std::get<session::StrokeEvent>(session().events().back());
  EXPECT_EQ(stroke.options, (nlohmann::json{{"depth_steps", {{stepAt, 1}}}}));
  EXPECT_TRUE(session().timings().back().reusedLiveStroke);
  EXPECT_GT(upperZ(lastCurve(session()).points) * upperZ(after), 0.0);
  // The journal replays to the same document.
  EXPECT_EQ(io::replaySessionFile(dir_ / "sphere.journal.jsonl")->document(), session().document());
}

// The space bar held while drawing a skip stroke: the event carries "no_intersect" and the curve
// ignores the sphere (every ray off), unlike the same stroke without the key.
TEST_F(SkipAppLogic, TheSpaceBarHeldWhileDrawingMakesTheStrokeIgnoreTheGeometry) {
  const view::Camera camera = session().camera();
  std::vector<Vec2> pixels;
  for (int i = 0; i < 120; ++i) {
    pixels.emplace_back(camera.project(tilted((30.0 + 120.0 * i / 119.0) / 180.0 * kPi)).head<2>());
  }
  const auto draw = [&](Modifiers mods) {
    input_->handle(event(InputEvent::Kind::MouseDown, pixels[0], mods));
    for (std::size_t i = 1; i < pixels.size(); ++i) {
      input_->handle(event(InputEvent::Kind::MouseMove, pixels[i], mods));
    }
    input_->handle(event(InputEvent::Kind::MouseUp, pixels.back(), mods));
  };
  Modifiers space;
  space.space = true;
  draw(space);
  ASSERT_EQ(session().document().curveCount(), 1U) << doc_->status();
  const auto& ignoring = std::get<session::StrokeEvent>(session().events().back());
  EXPECT_EQ(ignoring.stroke.modifiers, (std::vector<std::string>{"no_intersect"}));
  const auto* record =
      lastCurve(session()).data.get<tools::skip::SkipCurveRecord>("skip.inference");
  ASSERT_NE(record, nullptr);
  EXPECT_TRUE(record->noIntersect);
  const Polyline3 flat = lastCurve(session()).points;

  draw({});
  ASSERT_EQ(session().document().curveCount(), 2U);
  const auto& plain = std::get<session::StrokeEvent>(session().events().back());
  EXPECT_TRUE(plain.stroke.modifiers.empty());
  // With the key every ray is off: no vertex belongs to an on segment (-1), and no on segment
  // has depth alternatives; without it the stroke's middle crosses the sphere (on vertices).
  const auto onVertices = [](const document::Curve& c) {
    const auto* r = c.data.get<tools::skip::SkipCurveRecord>("skip.inference");
    return r == nullptr ? 0L
                        : std::count_if(r->vertexSegment.begin(), r->vertexSegment.end(),
                                        [](int s) { return s >= 0; });
  };
  EXPECT_EQ(onVertices(session().document().layers.back().curves.front()), 0);
  EXPECT_GT(onVertices(lastCurve(session())), 10);
  EXPECT_NE(flat, lastCurve(session()).points);
  EXPECT_EQ(io::replaySessionFile(dir_ / "sphere.journal.jsonl")->document(), session().document());
}

TEST_F(SkipAppLogic, ClicksCycleASegmentAndPlaceScaleAndRemoveTransients) {
  const view::Camera camera = session().camera();
  std::vector<Vec2> pixels;
  for (int i = 0; i < 300; ++i) {
    pixels.emplace_back(
        camera.project(tilted((-20.0 + 390.0 * i / 299.0) / 180.0 * kPi)).head<2>());
  }
  input_->handle(event(InputEvent::Kind::MouseDown, pixels[0]));
  for (std::size_t i = 1; i < pixels.size(); ++i) {
    input_->handle(event(InputEvent::Kind::MouseMove, pixels[i]));
  }
  input_->handle(event(InputEvent::Kind::MouseUp, pixels.back()));
  ASSERT_EQ(session().document().curveCount(), 1U);
  const double upper = upperZ(lastCurve(session()).points);
  EXPECT_GT(upper, 0.0) << "the first on segment starts in front (Sec. 4.2.1)";
  // A click on the upper pass (no drag): skip_depth moves it behind the sphere.
  const std::size_t events = session().events().size();
  click(camera.project(tilted(kPi / 2.0)).head<2>() + Vec2(2.0, 1.0));
  ASSERT_EQ(session().events().size(), events + 1) << doc_->status();
  const auto& cycle = std::get<session::CommandEvent>(session().events().back());
  EXPECT_EQ(cycle.name, "skip_depth");
  EXPECT_EQ(cycle.args["segment"], 0);
  EXPECT_LT(upperZ(lastCurve(session()).points), 0.0);
  // A click on the sphere over the (now hidden) pass cycles it back.
  click(camera.project(tilted(kPi / 2.0)).head<2>());
  EXPECT_GT(upperZ(lastCurve(session()).points), 0.0);
  // A click far from any curve adds nothing (a click is no stroke).
  const std::size_t quiet = session().events().size();
  click({60.0, 60.0});
  EXPECT_EQ(session().events().size(), quiet);

  // Ctrl-click on the sphere places a transient there.
  const Vec2 centre = camera.project(Vec3(0.0, 0.0, 1.0)).head<2>();
  click(centre, Modifiers{false, true, false, false});
  ASSERT_EQ(session().document().layers.back().volumes.size(), 1U);
  EXPECT_EQ(std::get<session::CommandEvent>(session().events().back()).name, "add_transient");
  const document::Volume placed = session().document().layers.back().volumes.back();
  // The wheel over it scales it (not the view).
  const view::Camera view = input_->viewCamera();
  scroll(centre, 1.0);
  EXPECT_EQ(input_->viewCamera(), view);
  EXPECT_EQ(std::get<session::CommandEvent>(session().events().back()).name, "scale_transient");
  const document::Volume& scaled = session().document().layers.back().volumes.back();
  const auto extent = [](const document::Volume& v) {
    double zMax = -1e9;
    for (const Vec3& p : v.vertices) {
      zMax = std::max(zMax, p.z());
    }
    return zMax;
  };
  EXPECT_NEAR(extent(scaled) - 1.0, 1.1 * (extent(placed) - 1.0), 0.01);
  // The wheel beside it still dollies.
  scroll({100.0, 900.0}, 1.0);
  EXPECT_FALSE(input_->viewCamera() == view);
  // Shift-click on it removes it (the view changed: the transient's pixel in the new view).
  click(input_->viewCamera().project(Vec3(0.0, 0.0, 1.05)).head<2>(),
        Modifiers{true, false, false, false});
  EXPECT_TRUE(session().document().layers.back().volumes.empty());
  EXPECT_EQ(std::get<session::CommandEvent>(session().events().back()).name, "remove_transient");
  EXPECT_EQ(io::replaySessionFile(dir_ / "sphere.journal.jsonl")->document(), session().document());
}

// The panel's scaffold list: a transient (Ctrl-click) and a tube made by "Tube from curve" are
// listed, each remove button sends remove_transient by id, and every click is a command event.
TEST_F(SkipAppLogic, ThePanelListsScaffoldsRemovesThemAndMakesATubeFromACurve) {
  const view::Camera camera = session().camera();
  click(camera.project(Vec3(0.0, 0.0, 1.0)).head<2>(), Modifiers{false, true, false, false});
  ASSERT_EQ(input_->scaffolds().size(), 1U) << doc_->status();
  const InputController::ScaffoldItem transient = input_->scaffolds().at(0);
  EXPECT_EQ(transient.type, "transient");
  EXPECT_NE(transient.label.find("builtin:sphere"), std::string::npos) << transient.label;

  std::vector<Vec2> pixels;
  for (int i = 0; i < 60; ++i) {
    pixels.emplace_back(camera.project(tilted((150.0 + 60.0 * i / 59.0) / 180.0 * kPi)).head<2>());
  }
  input_->handle(event(InputEvent::Kind::MouseDown, pixels[0]));
  for (std::size_t i = 1; i < pixels.size(); ++i) {
    input_->handle(event(InputEvent::Kind::MouseMove, pixels[i]));
  }
  input_->handle(event(InputEvent::Kind::MouseUp, pixels.back()));
  ASSERT_EQ(session().document().curveCount(), 1U);
  const document::Curve curve = lastCurve(session());
  // The panel's list of curves to pick from: this one, named with its tool.
  const std::vector<InputController::CurveItem> curves = input_->curves();
  ASSERT_EQ(curves.size(), 1U);
  EXPECT_EQ(curves[0].id, curve.id);
  EXPECT_EQ(curves[0].label, curve.id + "  skip");

  const double radius = 0.05;
  ASSERT_TRUE(input_->tubeFromCurve(curve.id, radius, clock_ += 8.0)) << doc_->status();
  const auto& made = std::get<session::CommandEvent>(session().events().back());
  EXPECT_EQ(made.name, "curve_to_geometry");
  EXPECT_EQ(made.args, (nlohmann::json{{"curve", curve.id}, {"radius", radius}}));
  const std::vector<InputController::ScaffoldItem> both = input_->scaffolds();
  ASSERT_EQ(both.size(), 2U);
  const auto tubeIt =
      std::find_if(both.begin(), both.end(), [](const auto& item) { return item.type == "tube"; });
  ASSERT_NE(tubeIt, both.end());
  EXPECT_NE(tubeIt->label.find("of " + curve.id), std::string::npos) << tubeIt->label;
  // The tube lies `radius` from the curve (its ends' caps aside): the median vertex distance.
  const document::Volume* tube = session().document().findVolume(tubeIt->id);
  ASSERT_NE(tube, nullptr);
  std::vector<double> distances;
  for (const Vec3& p : tube->vertices) {
    double d = 1e9;
    for (std::size_t i = 0; i + 1 < curve.points.size(); ++i) {
      const Vec3 a = curve.points[i];
      const Vec3 ab = curve.points[i + 1] - a;
      const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-30), 0.0, 1.0);
      d = std::min(d, (p - (a + t * ab)).norm());
    }
    distances.push_back(d);
  }
  const auto middle = static_cast<std::ptrdiff_t>(distances.size() / 2);
  std::nth_element(distances.begin(), distances.begin() + middle, distances.end());
  EXPECT_NEAR(distances[distances.size() / 2], radius, 0.1 * radius);

  // The transient's remove button.
  ASSERT_TRUE(input_->removeScaffold(transient.id, clock_ += 8.0)) << doc_->status();
  const auto& removed = std::get<session::CommandEvent>(session().events().back());
  EXPECT_EQ(removed.name, "remove_transient");
  EXPECT_EQ(removed.args, (nlohmann::json{{"id", transient.id}}));
  ASSERT_EQ(input_->scaffolds().size(), 1U);
  EXPECT_EQ(input_->scaffolds().at(0).type, "tube");
  // Bad ids are refused and add no event.
  const std::size_t events = session().events().size();
  EXPECT_FALSE(input_->removeScaffold("v999", clock_ += 8.0));
  EXPECT_FALSE(input_->tubeFromCurve("c999", radius, clock_ += 8.0));
  EXPECT_EQ(session().events().size(), events);
  // The tube's remove button.
  ASSERT_TRUE(input_->removeScaffold(tubeIt->id, clock_ += 8.0)) << doc_->status();
  EXPECT_TRUE(input_->scaffolds().empty());
  EXPECT_EQ(session().document().curveCount(), 1U) << "removing the tube keeps its curve";
  EXPECT_EQ(io::replaySessionFile(dir_ / "sphere.journal.jsonl")->document(), session().document());
}

// --- The real app under Xvfb: a curve wrapped around a torus ---

// Runs the real app in `dir` on an Xvfb server of its own; its output goes to dir/log.txt.
int runApp(const fs::path& dir, const std::string& args) {
  return skein::testing::runAppIn(dir, args).exitCode;
}

std::string logOf(const fs::path& dir) {
  std::ifstream f(dir / "log.txt");
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A torus of major radius 1 and tube radius 0.3 about +y, seen from above and in front. The
// ground truth is a coil wound 2.5 times round the tube at 0.45 from its centre line, over the
// ring's right part (phi from -40 to 40 degrees): it starts on the outer side, passes over the
// tube (in front, y > 0), down the hole side, under it (behind, y < 0), and so on.
constexpr double kMajor = 1.0;
constexpr double kMinor = 0.3;
constexpr double kCoil = 0.45;
constexpr double kTurns = 2.5;

Vec3 coil(double u) {  // u in [0, 1]
  const double phi = (-40.0 + 80.0 * u) / 180.0 * kPi;
  const double theta = 2.0 * kPi * kTurns * u;
  const Vec3 radial(std::cos(phi), 0.0, std::sin(phi));
  return kMajor * radial + kCoil * (std::cos(theta) * radial + std::sin(theta) * Vec3::UnitY());
}

TEST(AppSkip, ACurveWrappedAroundATorusPassesBehindTheTubeAndAClickCyclesAPass) {
  const fs::path dir = skein::testing::freshTestDir();
  const Vec3 eye(0.6, 4.2, 1.6);
  const Vec3 target(0.6, 0.0, 0.0);
  const nlohmann::json session = {{"skein_session", 1},
                                  {"layers",
                                   {{{"name", "ring"},
                                     {"meshes",
                                      {{{"source", "builtin:torus"},
                                        {"major_radius", kMajor},
                                        {"minor_radius", kMinor},
                                        {"resolution", 96}}}}}}},
                                  {"events", {cameraJson(eye, target)}}};
  // One session file per run: a run saves its file (Ctrl+S), which the other must not open.
  std::ofstream(dir / "torus_wrap.json") << session.dump(1);
  std::ofstream(dir / "torus_click.json") << session.dump(1);
  const view::Camera camera = cameraOf(eye, target);
  nlohmann::json events = nlohmann::json::array();
  // The skip tool's choice comes before the shell tool's five: the first choice, then six back.
  events.push_back({{"type", "key"}, {"key", "1"}});
  for (int i = 0; i < 6; ++i) {
    events.push_back({{"type", "key"}, {"key", "["}});
  }
  const int n = 240;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = camera.project(coil(static_cast<double>(i) / (n - 1))).head<2>();
    const char* type = i == 0 ? "mouse_down" : i + 1 == n ? "mouse_up" : "mouse_move";
    events.push_back({{"type", type}, {"x", p.x()}, {"y", p.y()}, {"button", "left"}});
  }
  events.push_back({{"type", "wait"}, {"frames", 2}});
  // A click on the tube over the second pass (u = 0.3: theta = 270 degrees, under the tube,
  // hidden): it cycles that pass to the other side.
  const Vec2 second = camera.project(coil(0.3)).head<2>();
  events.push_back({{"type", "mouse_down"}, {"x", second.x()}, {"y", second.y()}});
  events.push_back({{"type", "mouse_up"}, {"x", second.x()}, {"y", second.y()}});
  events.push_back({{"type", "wait"}, {"frames", 3}});
  events.push_back({{"type", "key"}, {"key", "s"}, {"mods", {"ctrl"}}});
  std::ofstream(dir / "script.json") << nlohmann::json{{"skein_input", 1}, {"events", events}};
  // The wrapped curve before the click, for the picture: the same script without the click.
  nlohmann::json plain = events;
  plain.erase(plain.end() - 4, plain.end() - 2);
  std::ofstream(dir / "wrap.json") << nlohmann::json{{"skein_input", 1}, {"events", plain}};
  ASSERT_EQ(runApp(dir,
                   "torus_wrap.json --input-script wrap.json --journal wrap.journal.jsonl "
                   "--screenshot " +
                       (dir / "skippy_app_torus.png").string()),
            0)
      << logOf(dir);
  ASSERT_EQ(runApp(dir,
                   "torus_click.json --input-script script.json --journal torus.journal.jsonl "
                   "--screenshot " +
                       (dir / "skippy_app_torus_clicked.png").string()),
            0)
      << logOf(dir);
  EXPECT_GT(fs::file_size(dir / "skippy_app_torus.png"), 10000U);

  const auto wrapped = io::replaySessionFile(dir / "wrap.journal.jsonl");
  const auto clicked = io::replaySessionFile(dir / "torus.journal.jsonl");
  ASSERT_EQ(wrapped->document().curveCount(), 1U) << logOf(dir);
  const document::Curve& curve = wrapped->document().layers.back().curves.back();
  EXPECT_EQ(curve.tool, "skip");
  const auto* record = curve.data.get<tools::skip::SkipCurveRecord>("skip.inference");
  ASSERT_NE(record, nullptr);
  EXPECT_EQ(record->alternatives.size(), 5U) << "five passes over the tube";
  // Over the tube (within 0.2 of its centre line on the screen, seen from above) the curve is
  // above it where the coil is and below it (behind the tube) where the coil is.
  Polyline3 truth;
  for (int i = 0; i < 4000; ++i) {
    truth.push_back(coil(i / 3999.0));
  }
  const auto sideErrors = [&](const Polyline3& points, int flipPass, int* over) {
    int wrong = 0;
    *over = 0;
    for (const Vec3& p : points) {
      const double r = std::hypot(p.x(), p.z());
      if (std::abs(r - kMajor) > 0.2) {
        continue;
      }
      // The nearest coil point on the screen.
      const Vec2 px = camera.project(p).head<2>();
      double best = 1e18;
      double u = 0.0;
      for (std::size_t i = 0; i < truth.size(); ++i) {
        const double d = (camera.project(truth[i]).head<2>() - px).squaredNorm();
        if (d < best) {
          best = d;
          u = static_cast<double>(i) / static_cast<double>(truth.size() - 1);
        }
      }
      const Vec3 t = coil(u);
      const int pass = static_cast<int>(std::floor(u * 2.0 * kTurns));
      const double expected = pass == flipPass ? -t.y() : t.y();
      ++*over;
      wrong += p.y() * expected > 0.0 ? 0 : 1;
    }
    return wrong;
  };
  int over = 0;
  const int wrong = sideErrors(curve.points, -1, &over);
  EXPECT_GT(over, 40);
  EXPECT_LE(wrong, over / 20) << "over the tube on the coil's side (" << wrong << " of " << over
                              << " wrong)";
  // The click cycled the second pass (on segment 1) to the tube's top; the others stay.
  const document::Curve& cycled = clicked->document().layers.back().curves.back();
  const auto& command = std::get<session::CommandEvent>(clicked->events().back());
  EXPECT_EQ(command.name, "skip_depth");
  EXPECT_EQ(command.args["segment"], 1);
  int overCycled = 0;
  EXPECT_LE(sideErrors(cycled.points, 1, &overCycled), overCycled / 20);
}

}  // namespace
}  // namespace skein::app
