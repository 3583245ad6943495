#include "app/document_controller.h"
#include "app/input_controller.h"
#include "app/input_script.h"

#include "skein/error.h"
#include "skein/io/model_json.h"
#include "skein/io/session_replay.h"
#include "skein/tools/gestures/auto_tool.h"
#include "skein/tools/gestures/axis_widget.h"
#include "skein/view/navigation.h"

#include "support/test_output.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace skein::app {
namespace {

namespace fs = std::filesystem;

class AppLogic : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = skein::testing::freshTestDir();
    journal_ = dir_ / "test.journal.jsonl";
    doc_ = std::make_unique<DocumentController>(std::nullopt, findDefaultScene(), journal_);
    input_ = std::make_unique<InputController>(*doc_);
    input_->setViewport(1600, 1000);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void feed(const std::vector<ScriptFrame>& frames) {
    for (const ScriptFrame& f : frames) {
      for (const InputEvent& e : f) {
        input_->handle(e);
      }
    }
  }
  InputEvent mouse(InputEvent::Kind kind, Vec2 p, double t, MouseButton b = MouseButton::Left) {
    InputEvent e;
    e.kind = kind;
    e.position = p;
    e.button = b;
    e.timeMs = t;
    return e;
  }

  fs::path dir_;
  fs::path journal_;
  std::unique_ptr<DocumentController> doc_;
  std::unique_ptr<InputController> input_;
};

TEST_F(AppLogic, ALeftDragBecomesACurveOnTheViewPlaneThroughTheSceneCentre) {
  input_->handle(mouse(InputEvent::Kind::MouseDown, {700, 600}, 1000));
  for (int i = 1; i <= 10; ++i) {
    input_->handle(
        mouse(InputEvent::Kind::MouseMove, {700.0 + 20 * i, 600.0 - 5 * i}, 1000 + 8 * i));
    EXPECT_EQ(input_->strokePixels().size(), static_cast<std::size_t>(i + 1));
  }
  EXPECT_EQ(input_->strokePreview().curvesOf(tools::PreviewRole::Result).front().size(), 11U);
  input_->handle(mouse(InputEvent::Kind::MouseUp, {900, 550}, 1100));
  EXPECT_TRUE(input_->strokePixels().empty());
  const session::Session& s = doc_->session();
  ASSERT_EQ(s.document().curveCount(), 1U);
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_EQ(c.tool, "view_plane");
  // Times are relative to the stroke start; the plane passes through the scene centre.
  EXPECT_EQ(c.strokes[0].stroke.points[3].timeMs, 24.0);
  EXPECT_EQ(c.strokes[0].camera, s.camera());        // the stroke keeps the camera it was drawn in
  EXPECT_TRUE(s.timings().back().reusedLiveStroke);  // the preview's work was reused
  // Session time starts at the first input of a new document.
  EXPECT_EQ(std::get<session::StrokeEvent>(s.events().back()).atMs, 0.0);
  const Vec3 centre = s.rayScene().bounds().center();
  const Vec3 n = s.camera().forward();
  for (const Vec3& p : c.points) {
    EXPECT_NEAR(n.dot(p - centre), 0.0, 1e-9);
  }
  // The journal holds the whole session and replays to the same curve.
  const auto replayed = io::replaySessionFile(journal_);
  ASSERT_EQ(replayed->document().curveCount(), 1U);
  EXPECT_EQ(replayed->document().layers[0].curves[0], c);
}

// The events of a frame handed over together (the app does) give what they give one at a time:
// the same stroke, sample for sample, with each sample's own time, pressure and tilt, and the
// same camera events around it.
TEST_F(AppLogic, AFramesEventsTogetherGiveTheSameStrokeAsOneAtATime) {
  std::vector<InputEvent> frame;
  frame.push_back(mouse(InputEvent::Kind::MouseDown, {700, 600}, 1000));
  frame.back().pressure = 0.25;
  frame.back().tilt = {0.5, -0.25};
  for (int i = 1; i <= 12; ++i) {
    frame.push_back(
        mouse(InputEvent::Kind::MouseMove, {700.0 + 15 * i, 600.0 - 4 * i}, 1000 + 9.0 * i));
    frame.back().pressure = 0.25 + 0.05 * i;
    frame.back().tilt = {0.5 - 0.0625 * i, -0.25};
  }
  frame.push_back(mouse(InputEvent::Kind::MouseUp, {880, 552}, 1120));  // still moving
  // A tumble after it, in the same frame.
  frame.push_back(mouse(InputEvent::Kind::MouseDown, {500, 500}, 1300, MouseButton::Right));
  frame.push_back(mouse(InputEvent::Kind::MouseMove, {540, 510}, 1316));
  frame.push_back(mouse(InputEvent::Kind::MouseUp, {540, 510}, 1332, MouseButton::Right));

  input_->handle(frame);
  const std::vector<session::Event> together = doc_->session().events();
  const fs::path otherJournal = dir_ / "one_at_a_time.journal.jsonl";
  DocumentController other(std::nullopt, findDefaultScene(), otherJournal);
  InputController oneAtATime(other);
  oneAtATime.setViewport(1600, 1000);
  for (const InputEvent& e : frame) {
    oneAtATime.handle(e);
  }
  EXPECT_EQ(together, other.session().events());
  ASSERT_GE(together.size(), 2U);
  const auto* stroke = std::get_if<session::StrokeEvent>(&together[together.size() - 2]);
  ASSERT_NE(stroke, nullptr);
  ASSERT_EQ(stroke->stroke.points.size(), 13U);
  for (int i = 0; i <= 12; ++i) {
    EXPECT_EQ(stroke->stroke.points[i].timeMs, 9.0 * i) << i;
    EXPECT_DOUBLE_EQ(stroke->stroke.points[i].pressure, 0.25 + 0.05 * i) << i;
    EXPECT_EQ(stroke->stroke.points[i].tilt, Vec2(0.5 - 0.0625 * i, -0.25)) << i;
  }
  EXPECT_TRUE(std::holds_alternative<session::CameraEvent>(together.back()));
}

// Opening a document starts building its scene meshes' distance fields in the background (the
// shell and skip tools read them); the first shell stroke takes them from there.
TEST_F(AppLogic, OpeningADocumentBuildsTheDistanceFieldsBeforeTheFirstShellStroke) {
  const std::vector<ToolChoice> choices = input_->toolChoices();
  const auto shell = std::find_if(choices.begin(), choices.end(),
                                  [](const ToolChoice& c) { return c.tool == "shell"; });
  ASSERT_NE(shell, choices.end());
  const cache::DerivedCache& cache = doc_->session().cache();
  std::size_t meshes = 0;
  for (const document::Layer& l : doc_->session().document().layers) {
    meshes += l.meshes.size();
  }
  ASSERT_GT(meshes, 0U);
  EXPECT_EQ(cache.fieldBuilds().size(), meshes);  // under way or done, none taken yet
  EXPECT_EQ(cache.stats().prefetched, 0U);
  input_->setChoice(static_cast<std::size_t>(shell - choices.begin()), false);
  // A shell stroke over the capsule of the default scene.
  input_->handle(mouse(InputEvent::Kind::MouseDown, {760, 330}, 1000));
  for (int i = 1; i <= 12; ++i) {
    input_->handle(
        mouse(InputEvent::Kind::MouseMove, {760.0 + 8 * i, 330.0 + 12 * i}, 1000 + 16.0 * i));
  }
  input_->handle(mouse(InputEvent::Kind::MouseUp, {856, 474}, 1200));
  EXPECT_GE(cache.stats().prefetched, 1U) << doc_->status();
}

// The release ends the stroke where and when the pen lifted: a rest before it (longer than
// kLiftWithMotionMs) is a last sample at the same place; a release within a frame of the last
// motion (a flick leaving the paper moving) adds nothing; a release elsewhere is a last move.
TEST_F(AppLogic, TheReleaseRecordsARestButNotTheEndOfAMotion) {
  double base = 1000.0;  // the input clock at each stroke's start, 10 s apart
  const auto draw = [this, &base](double releaseMs, Vec2 releaseAt) {
    base += 10000.0;
    input_->handle(mouse(InputEvent::Kind::MouseDown, {700, 600}, base));
    for (int i = 1; i <= 6; ++i) {
      input_->handle(mouse(InputEvent::Kind::MouseMove, {700.0 + 30 * i, 600.0}, base + 16.0 * i));
    }
    input_->handle(mouse(InputEvent::Kind::MouseUp, releaseAt, base + releaseMs));
    const auto& s = doc_->session();
    const document::Curve& c = s.document().layers[0].curves.back();
    return c.strokes.back().stroke.points;
  };
  const Vec2 last(880, 600);
  const std::vector<document::StrokePoint> moving = draw(96.0 + 16.0, last);
  ASSERT_EQ(moving.size(), 7U);
  EXPECT_EQ(moving.back().timeMs, 96.0);
  const std::vector<document::StrokePoint> rested = draw(96.0 + 64.0, last);
  ASSERT_EQ(rested.size(), 8U);
  EXPECT_EQ(rested.back().position, last);
  EXPECT_EQ(rested.back().timeMs, 160.0);
  const std::vector<document::StrokePoint> moved = draw(96.0 + 8.0, Vec2(890, 600));
  ASSERT_EQ(moved.size(), 8U);
  EXPECT_EQ(moved.back().position, Vec2(890, 600));
  EXPECT_EQ(moved.back().timeMs, 104.0);
}

TEST_F(AppLogic, AClickIsNotAStrokeAndTumblingEmitsOneCameraEvent) {
  const std::size_t events = doc_->session().events().size();
  input_->handle(mouse(InputEvent::Kind::MouseDown, {500, 500}, 0));
  input_->handle(mouse(InputEvent::Kind::MouseUp, {500, 500}, 90));
  EXPECT_EQ(doc_->session().events().size(), events);
  const view::Camera before = input_->viewCamera();
  input_->handle(mouse(InputEvent::Kind::MouseDown, {500, 500}, 100, MouseButton::Right));
  for (int i = 1; i <= 5; ++i) {
    input_->handle(mouse(InputEvent::Kind::MouseMove, {500.0 + 10 * i, 500}, 100 + 16 * i));
  }
  EXPECT_EQ(doc_->session().events().size(), events);  // live, not yet an event
  input_->handle(mouse(InputEvent::Kind::MouseUp, {550, 500}, 200, MouseButton::Right));
  ASSERT_EQ(doc_->session().events().size(), events + 1);
  EXPECT_TRUE(std::holds_alternative<session::CameraEvent>(doc_->session().events().back()));
  // Timed in session time, which began at the click (input clock 0).
  EXPECT_EQ(session::eventTime(doc_->session().events().back()), 200.0);
  // The trackball tumble keeps the target and the distance to it, turning the eye; the event
  // holds the camera of the drag's trackball turns, one per mouse move.
  const view::Camera after = doc_->session().camera();
  EXPECT_NEAR((after.eye - after.target).norm(), (before.eye - before.target).norm(), 1e-9);
  EXPECT_EQ(after.target, before.target);
  EXPECT_GT((after.eye - before.eye).norm(), 0.1);
  view::Camera expected = before;
  for (int i = 1; i <= 5; ++i) {
    expected = view::trackball(expected, {500.0 + 10 * (i - 1), 500}, {500.0 + 10 * i, 500});
  }
  EXPECT_EQ(after, expected);
}

TEST_F(AppLogic, CtrlClickOnASurfaceMakesItsVolume) {
  // A closed circle on the view plane, and its patch.
  input_->handle(mouse(InputEvent::Kind::MouseDown, {900, 500}, 1000));
  for (int i = 1; i <= 48; ++i) {
    const double a = 2.0 * M_PI * i / 48;
    input_->handle(mouse(InputEvent::Kind::MouseMove,
                         {800 + 100 * std::cos(a), 500 + 100 * std::sin(a)}, 1000 + 8 * i));
  }
  input_->handle(mouse(InputEvent::Kind::MouseUp, {900, 500}, 1400));
  const session::Session& s = doc_->session();
  ASSERT_EQ(s.document().curveCount(), 1U);
  const document::Id curve = s.document().layers[0].curves[0].id;
  ASSERT_TRUE(doc_->submit(session::CommandEvent{"make_patch", {{"curves", {curve}}}, 1500.0}));
  ASSERT_EQ(s.document().layers[0].surfaces.size(), 1U);
  const document::Id surface = s.document().layers[0].surfaces[0].id;
  const std::size_t events = s.events().size();
  // A Ctrl-click beside it does nothing; on it, a make_volume command.
  InputEvent miss = mouse(InputEvent::Kind::MouseDown, {200, 200}, 2000);
  miss.modifiers.ctrl = true;
  input_->handle(miss);
  input_->handle(mouse(InputEvent::Kind::MouseUp, {200, 200}, 2050));
  EXPECT_EQ(s.events().size(), events);
  InputEvent down = mouse(InputEvent::Kind::MouseDown, {810, 490}, 3000);
  down.modifiers.ctrl = true;
  input_->handle(down);
  input_->handle(mouse(InputEvent::Kind::MouseUp, {810, 490}, 3050));
  ASSERT_EQ(s.events().size(), events + 1);
  const auto* command = std::get_if<session::CommandEvent>(&s.events().back());
  ASSERT_NE(command, nullptr);
  EXPECT_EQ(command->name, "make_volume");
  EXPECT_EQ(command->args.at("surface"), surface);
  ASSERT_EQ(s.document().layers[0].volumes.size(), 1U);
  EXPECT_EQ(s.document().layers[0].volumes[0].surfaces, std::vector<document::Id>{surface});
  // Ctrl + a drag from the surface extrudes it along the stroke.
  InputEvent from = mouse(InputEvent::Kind::MouseDown, {790, 510}, 4000);
  from.modifiers.ctrl = true;
  input_->handle(from);
  for (int i = 1; i <= 10; ++i) {
    input_->handle(mouse(InputEvent::Kind::MouseMove, {790.0, 510.0 - 15 * i}, 4000 + 8 * i));
  }
  input_->handle(mouse(InputEvent::Kind::MouseUp, {790, 360}, 4100));
  const auto* stroke = std::get_if<session::StrokeEvent>(&s.events().back());
  ASSERT_NE(stroke, nullptr);
  EXPECT_EQ(stroke->tool, "extrude");
  ASSERT_EQ(s.document().layers[0].volumes.size(), 2U);
  EXPECT_EQ(s.document().layers[0].volumes[1].surfaces, std::vector<document::Id>{surface});
}

TEST_F(AppLogic, CtrlRightDragDollyZoomsKeepingTheTargetPlanesSize) {
  const view::Camera before = input_->viewCamera();
  InputEvent down = mouse(InputEvent::Kind::MouseDown, {800, 600}, 0, MouseButton::Right);
  down.modifiers.ctrl = true;
  input_->handle(down);
  input_->handle(mouse(InputEvent::Kind::MouseMove, {800, 500}, 16));
  input_->handle(mouse(InputEvent::Kind::MouseMove, {800, 400}, 32));
  input_->handle(mouse(InputEvent::Kind::MouseUp, {800, 400}, 48, MouseButton::Right));
  const view::Camera after = doc_->session().camera();
  // 200 px up: the fov grows by exp(0.7); distance * tan(fov / 2) stays.
  EXPECT_NEAR(after.fovYDeg, before.fovYDeg * std::exp(0.7), 1e-9);
  const auto kept = [](const view::Camera& c) {
    return (c.target - c.eye).norm() * std::tan(0.5 * c.fovYDeg * M_PI / 180.0);
  };
  EXPECT_NEAR(kept(after), kept(before), 1e-9);
  EXPECT_EQ(after.target, before.target);
}

// |n . v| of the plane z = centre.z (normal z) seen from `c`, v from the scene centre to the eye.
double planeZSketchability(const view::Camera& c, const Vec3& centre) {
  return std::abs((c.eye - centre).normalized().z());
}

TEST_F(AppLogic, ChoosingASketchSurfaceAutoTumblesOneCameraEventAFrame) {
  // Look at the scene centre nearly edge-on to the plane z = centre.z (sketchability 0.1).
  const Vec3 centre = doc_->session().rayScene().bounds().center();
  const view::Camera poor = view::Camera::lookAt(centre + 6.0 * Vec3(std::sqrt(0.99), 0.0, 0.1),
                                                 centre, {0, 1, 0}, 40, 1600, 1000);
  ASSERT_TRUE(doc_->submit(session::CameraEvent{poor, 0.0}));
  input_ = std::make_unique<InputController>(*doc_);
  input_->setViewport(1600, 1000);
  std::size_t planeZ = 0;
  const std::vector<ToolChoice> choices = input_->toolChoices();
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i].tool == "ortho_plane" && choices[i].options.value("axis", "") == "z") {
      planeZ = i;
    }
  }
  ASSERT_GT(planeZ, 0U);
  EXPECT_TRUE(input_->autoTumble());  // on by default
  const std::size_t before = doc_->session().events().size();
  input_->setChoice(planeZ);
  ASSERT_TRUE(input_->tumbling());
  EXPECT_NEAR(*input_->sketchSurface().sketchability, 0.1, 1e-9);
  EXPECT_NEAR(*input_->sketchSurface().opacity, 0.1, 1e-6);
  EXPECT_EQ(input_->sketchSurface().fill.triangles.size(), 2U);
  int frames = 0;
  for (double clock = 100; input_->tumbling() && frames < 200; clock += 16, ++frames) {
    input_->tick(clock);
    EXPECT_EQ(doc_->session().events().size(), before + static_cast<std::size_t>(frames) + 1);
    EXPECT_EQ(doc_->session().camera(), input_->viewCamera());  // each frame's camera recorded
  }
  EXPECT_GE(frames, 16);
  EXPECT_LE(frames, 20);
  EXPECT_GT(planeZSketchability(doc_->session().camera(), centre), 0.8);
  EXPECT_GT(*input_->sketchSurface().sketchability, 0.8);
  // The journal replays to the same camera.
  const auto replayed = io::replaySessionFile(journal_);
  EXPECT_EQ(replayed->camera(), doc_->session().camera());

  // A choice without a sketch surface, or one seen well already, adds no event.
  const std::size_t settled = doc_->session().events().size();
  input_->setChoice(0);
  input_->setChoice(planeZ);
  EXPECT_FALSE(input_->tumbling());
  EXPECT_EQ(doc_->session().events().size(), settled);

  // Off (key A): choosing again does not turn the view.
  InputEvent a;
  a.kind = InputEvent::Kind::Key;
  a.key = 'a';
  a.timeMs = 5000;
  input_->handle(a);
  EXPECT_FALSE(input_->autoTumble());
  input_->setChoice(0);
  const std::size_t events = doc_->session().events().size();
  input_->setChoice(planeZ - 1);  // the plane normal to y, seen from the side
  EXPECT_FALSE(input_->tumbling());
  input_->tick(6000);
  EXPECT_EQ(doc_->session().events().size(), events);
  // On again: a mouse press stops a tumble under way where it is.
  input_->handle(a);
  EXPECT_TRUE(input_->autoTumble());
  input_->setChoice(planeZ - 2);  // the plane normal to x
  input_->tick(6100);
  EXPECT_TRUE(input_->tumbling());
  input_->handle(mouse(InputEvent::Kind::MouseDown, {10, 10}, 6200, MouseButton::Middle));
  EXPECT_FALSE(input_->tumbling());
  input_->handle(mouse(InputEvent::Kind::MouseUp, {10, 10}, 6210, MouseButton::Middle));
}

// A span of the auto tool across two global axes chooses a plane (auto.method): the app tumbles
// to it as to a plane picked in the panel, one recorded camera a frame.
TEST_F(AppLogic, ChoosingAPlaneOnTheAxisWidgetTumblesToIt) {
  // Seen nearly edge-on: the plane z = 0 through the origin at sketchability 0.1.
  const Vec3 eye = 6.0 * Vec3(std::sqrt(0.495), std::sqrt(0.495), 0.1);
  const view::Camera poor = view::Camera::lookAt(eye, Vec3::Zero(), {0, 0, 1}, 40, 1600, 1000);
  ASSERT_TRUE(doc_->submit(session::CameraEvent{poor, 0.0}));
  input_ = std::make_unique<InputController>(*doc_);
  input_->setViewport(1600, 1000);
  const std::vector<ToolChoice> choices = input_->toolChoices();
  const auto autoChoice = std::find_if(choices.begin(), choices.end(),
                                       [](const ToolChoice& c) { return c.tool == "auto"; });
  ASSERT_NE(autoChoice, choices.end());
  input_->setChoice(static_cast<std::size_t>(autoChoice - choices.begin()));
  EXPECT_FALSE(input_->tumbling());  // auto without a method has no sketch surface
  // A span through the middles of the global x and y axes' images, slowing to a stop.
  const tools::gestures::AxisWidgetImage w = tools::gestures::axisWidgetImage(poor, Vec3::Zero());
  const Vec2 a = 0.5 * (w.axes[0].start + w.axes[0].end);
  const Vec2 b = 0.5 * (w.axes[1].start + w.axes[1].end);
  const auto at = [&a, &b](double t) {
    const double f = t * t * t * (10 - 15 * t + 6 * t * t);
    return Vec2(a + 0.3 * (a - b) + f * 1.6 * (b - a));
  };
  input_->handle(mouse(InputEvent::Kind::MouseDown, at(0.0), 1000));
  for (int i = 1; i < 30; ++i) {
    input_->handle(mouse(InputEvent::Kind::MouseMove, at(i / 29.0), 1000 + 16.0 * i));
  }
  input_->handle(mouse(InputEvent::Kind::MouseUp, at(1.0), 1000 + 16.0 * 29 + 64));
  const auto* m = doc_->session().document().toolState.get<tools::gestures::Method>(
      tools::gestures::kMethodKey);
  ASSERT_NE(m, nullptr) << doc_->session().timings().back().outcome.detail;
  EXPECT_EQ(m->tool, "ortho_plane");
  EXPECT_EQ(m->options.value("axis", ""), "z");
  ASSERT_TRUE(input_->sketchSurface().sketchability);
  EXPECT_NEAR(*input_->sketchSurface().sketchability, 0.1, 1e-9);
  ASSERT_TRUE(input_->tumbling());
  const std::size_t before = doc_->session().events().size();
  int frames = 0;
  for (double clock = 2000; input_->tumbling() && frames < 200; clock += 16, ++frames) {
    input_->tick(clock);
  }
  EXPECT_EQ(doc_->session().events().size(), before + static_cast<std::size_t>(frames));
  EXPECT_GT(*input_->sketchSurface().sketchability, 0.8);
  const auto replayed = io::replaySessionFile(journal_);
  EXPECT_EQ(replayed->camera(), doc_->session().camera());
}

TEST_F(AppLogic, StrokesWithoutNavigationAddNoCameraEvents) {
  auto cameraEvents = [this] {
    const auto& events = doc_->session().events();
    return std::count_if(events.begin(), events.end(), [](const session::Event& e) {
      return std::holds_alternative<session::CameraEvent>(e);
    });
  };
  const auto before = cameraEvents();
  for (int k = 0; k < 3; ++k) {
    input_->handle(mouse(InputEvent::Kind::MouseDown, {600.0 + 50 * k, 600}, 100.0 * k));
    input_->handle(mouse(InputEvent::Kind::MouseMove, {700.0 + 50 * k, 620}, 100.0 * k + 8));
    input_->handle(mouse(InputEvent::Kind::MouseUp, {700.0 + 50 * k, 620}, 100.0 * k + 16));
  }
  // Drawn in rhythm, each along the last: one wet curve, refined by each stroke (inking).
  ASSERT_EQ(doc_->session().document().curveCount(), 1U);
  EXPECT_EQ(doc_->session().document().layers.back().curves.back().strokes.size(), 3U);
  EXPECT_EQ(cameraEvents(), before);
}

TEST_F(AppLogic, SavedCamerasKeepTheDefaultClipRangeForTheRendererToFit) {
  InputEvent scroll;
  scroll.kind = InputEvent::Kind::Scroll;
  scroll.scroll = 12.0;  // far in
  input_->handle(scroll);
  ASSERT_TRUE(doc_->saveAs(dir_ / "zoomed.json"));
  const auto replayed = io::replaySessionFile(dir_ / "zoomed.json");
  EXPECT_EQ(replayed->camera().nearClip, view::Camera{}.nearClip);
  EXPECT_EQ(replayed->camera().farClip, view::Camera{}.farClip);
  EXPECT_EQ(replayed->camera(), input_->viewCamera());
}

TEST_F(AppLogic, PrincipalPlaneToolsShowTheirPlaneAsAGrid) {
  EXPECT_TRUE(input_->sketchGuides().empty());  // the view plane has no fixed plane
  // The view plane, XY, YZ, ZX, ink, auto, then the 3D methods (keys 7-9: symmetric, epipolar,
  // the orthographic plane normal to x; the extrusions appear once there is a curve), and last
  // Skippy's skip tool, then the shell tool's five (auto, and each type forced).
  ASSERT_EQ(input_->toolChoices().size(), 17U);
  EXPECT_EQ(input_->toolChoices()[11].tool, "skip");
  EXPECT_EQ(input_->toolChoices()[12].tool, "shell");
  EXPECT_EQ(input_->toolChoices()[12].label, "Auto");
  EXPECT_EQ(input_->toolChoices()[16].tool, "shell");
  EXPECT_EQ(input_->toolChoices()[4].tool, "ink");
  EXPECT_EQ(input_->toolChoices()[5].tool, "auto");
  EXPECT_EQ(input_->toolChoices()[6].tool, "symmetric");
  EXPECT_EQ(input_->toolChoices()[7].tool, "epipolar");
  EXPECT_EQ(input_->toolChoices()[8].tool, "ortho_plane");
  EXPECT_EQ(input_->toolChoices()[1].label, "XY plane");
  input_->setChoice(1);
  const Vec3 centre = doc_->session().rayScene().bounds().center();
  const std::vector<Polyline3> grid = input_->sketchGuides();
  ASSERT_FALSE(grid.empty());
  for (const Polyline3& line : grid) {
    for (const Vec3& p : line) {
      EXPECT_NEAR(p.z(), centre.z(), 1e-12);
    }
  }
}

TEST_F(AppLogic, ScriptedInputDrawsUndoesAndRedoes) {
  feed(readInputScript(fs::path(skein::testing::testDataDir()) / "app_draw_stroke.json"));
  const session::Session& s = doc_->session();
  ASSERT_EQ(s.document().curveCount(), 2U);
  EXPECT_EQ(input_->choice().label, "YZ plane");
  const document::Curve& second = s.document().layers[0].curves[1];
  EXPECT_EQ(second.tool, "plane");
  const Vec3 centre = s.rayScene().bounds().center();
  for (const Vec3& p : second.points) {
    EXPECT_NEAR(p.x(), centre.x(), 1e-9);  // the YZ plane through the scene centre
  }
  EXPECT_FALSE(s.canRedo());  // undone, then redone
}

TEST_F(AppLogic, SaveWritesASessionThatReplaysToTheSameDocument) {
  feed(readInputScript(fs::path(skein::testing::testDataDir()) / "app_draw_stroke.json"));
  EXPECT_TRUE(doc_->dirty());
  ASSERT_TRUE(doc_->saveAs(dir_ / "saved.json")) << doc_->status();
  EXPECT_FALSE(doc_->dirty());
  const auto replayed = io::replaySessionFile(dir_ / "saved.json");
  EXPECT_EQ(io::modelToJson(replayed->document()).dump(),
            io::modelToJson(doc_->session().document()).dump());
  EXPECT_FALSE(doc_->saveAs("/nonexistent_dir/x.json"));
  EXPECT_NE(doc_->status().find("save failed"), std::string::npos);
  EXPECT_EQ(doc_->documentPath(), dir_ / "saved.json");
}

TEST(InputScript, BadScriptsNameTheField) {
  const fs::path p = skein::testing::freshTestDir() / "script.json";
  std::ofstream(p) << R"({"skein_input": 1, "events": [{"type": "drag", "from": [1, 2]}]})";
  try {
    readInputScript(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("events[0].to"), std::string::npos) << e.what();
  }
  fs::remove(p);
}

}  // namespace
}  // namespace skein::app
