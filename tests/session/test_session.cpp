#include "skein/error.h"
#include "skein/io/model_json.h"
#include "skein/session/session.h"
#include "skein/tools/plane/plane_tool.h"

#include "support/session_builders.h"

#include <gtest/gtest.h>

#include <random>

namespace skein::session {
namespace {

using skein::testing::planeOptions;
using skein::testing::strokeThrough;

SceneSpec sphereScene() {
  SceneSpec scene;
  scene.layers.push_back({"base", {{"builtin:sphere", {{"radius", 1.0}}, Mat4::Identity()}}});
  return scene;
}

// A varied event list: camera moves, strokes on several planes, undo, redo, delete.
std::vector<Event> someEvents() {
  std::vector<Event> events;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> px(50, 600);
  // Below the ground plane's horizon in both cameras (pixel y 20 and 137).
  std::uniform_real_distribution<double> py(200, 470);
  events.emplace_back(
      CameraEvent{view::Camera::lookAt({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480)});
  for (int k = 0; k < 6; ++k) {
    std::vector<Vec2> pixels;
    for (int i = 0; i < 20; ++i) {
      pixels.emplace_back(px(rng), py(rng));
    }
    events.emplace_back(k % 2 == 0
                            ? strokeThrough(pixels, "plane", planeOptions({0, 0, 0}, {0, 1, 0}))
                            : strokeThrough(pixels, "view_plane", nlohmann::json::object()));
    if (k == 2) {
      events.emplace_back(
          CameraEvent{view::Camera::lookAt({4, 1, 3}, {0, 0, 0}, {0, 1, 0}, 50, 640, 480)});
      events.emplace_back(CommandEvent{"undo", nlohmann::json::object()});
      events.emplace_back(CommandEvent{"redo", nlohmann::json::object()});
    }
  }
  events.emplace_back(CommandEvent{"delete", {{"ids", {"c2"}}}});
  return events;
}

Session replay(const std::vector<Event>& events) {
  Session s(sphereScene());
  for (const Event& e : events) {
    s.apply(e);
    s.document().validate();
  }
  return s;
}

// Loading a scene reports its progress, each mesh an equal share, up to 1; a cancelled load stops
// with Cancelled.
TEST(Session, LoadingReportsProgressAndStopsWhenCancelled) {
  SceneSpec scene;
  scene.layers.push_back({"base",
                          {{"builtin:sphere", nlohmann::json::object(), Mat4::Identity()},
                           {"builtin:torus", nlohmann::json::object(), Mat4::Identity()}}});
  Progress progress;
  const Session s(scene, {}, tools::ToolRegistry::builtin(), {&progress, 0.0, 0.5});
  EXPECT_EQ(s.document().layers.front().meshes.size(), 2U);
  EXPECT_EQ(progress.fraction(), 0.5);
  Progress cancelled;
  cancelled.cancel();
  EXPECT_THROW(Session(scene, {}, tools::ToolRegistry::builtin(), {&cancelled}), Cancelled);
  EXPECT_EQ(cancelled.fraction(), 0.0);  // stopped before the first mesh
}

TEST(Session, ReplayIsDeterministic) {
  const std::vector<Event> events = someEvents();
  const Session a = replay(events);
  const Session b = replay(events);
  EXPECT_EQ(a.document().curveCount(), 5U);  // 6 strokes, one deleted
  EXPECT_EQ(io::modelToJson(a.document()).dump(), io::modelToJson(b.document()).dump());
  // Bit for bit: every coordinate identical.
  ASSERT_EQ(a.document().layers[0].curves.size(), b.document().layers[0].curves.size());
  for (std::size_t i = 0; i < a.document().layers[0].curves.size(); ++i) {
    const auto& ca = a.document().layers[0].curves[i];
    const auto& cb = b.document().layers[0].curves[i];
    ASSERT_EQ(ca.points.size(), cb.points.size());
    for (std::size_t j = 0; j < ca.points.size(); ++j) {
      EXPECT_EQ(std::memcmp(ca.points[j].data(), cb.points[j].data(), sizeof(double) * 3), 0);
    }
  }
  EXPECT_EQ(a.timings().size(), 6U);
}

TEST(Session, UndoAllThenRedoAll) {
  const std::vector<Event> events = someEvents();
  Session s = replay(events);
  const std::string full = io::modelToJson(s.document()).dump();
  const std::string empty = io::modelToJson(Session(sphereScene()).document()).dump();
  int undos = 0;
  while (s.canUndo()) {
    s.apply(CommandEvent{"undo", nlohmann::json::object()});
    s.document().validate();
    ++undos;
  }
  EXPECT_EQ(undos, 7);  // 6 strokes and the delete
  EXPECT_EQ(s.document().curveCount(), 0U);
  EXPECT_EQ(io::modelToJson(s.document()).dump(), empty);
  while (s.canRedo()) {
    s.apply(CommandEvent{"redo", nlohmann::json::object()});
    s.document().validate();
  }
  EXPECT_EQ(io::modelToJson(s.document()).dump(), full);
}

TEST(Session, UndoOfDeleteRestoresTheCurveInPlace) {
  std::vector<Event> events = someEvents();
  events.pop_back();  // without the delete
  Session s = replay(events);
  const std::string before = io::modelToJson(s.document()).dump();
  s.apply(CommandEvent{"delete", {{"ids", {"c3", "c1"}}}});
  EXPECT_EQ(s.document().curveCount(), 4U);
  EXPECT_EQ(s.document().findCurve("c1"), nullptr);
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_EQ(io::modelToJson(s.document()).dump(), before);
}

TEST(Session, ANewStrokeClearsRedoAndIdsAreNeverReused) {
  Session s(sphereScene());
  s.apply(CameraEvent{view::Camera::lookAt({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480)});
  const auto stroke =
      strokeThrough({{10, 300}, {300, 310}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0}));
  s.apply(stroke);
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_TRUE(s.canRedo());
  s.apply(stroke);
  EXPECT_FALSE(s.canRedo());
  ASSERT_EQ(s.document().curveCount(), 1U);
  EXPECT_EQ(s.document().layers[0].curves[0].id, "c2");
}

TEST(Session, BadEventsLeaveTheSessionUnchanged) {
  Session s(sphereScene());
  const auto stroke =
      strokeThrough({{10, 300}, {300, 310}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0}));
  EXPECT_THROW(s.apply(stroke), InputError);  // no camera yet
  view::Camera bad = view::Camera::lookAt({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  bad.target = bad.eye;
  EXPECT_THROW(s.apply(CameraEvent{bad}), InputError);
  EXPECT_FALSE(s.hasCamera());
  const view::Camera camera = view::Camera::lookAt({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  s.apply(CameraEvent{camera});
  s.apply(stroke);  // c1
  const std::string before = io::modelToJson(s.document()).dump();
  auto unknownTool = stroke;
  unknownTool.tool = "lasso";
  auto onePoint = stroke;
  onePoint.stroke.points.resize(1);
  auto nanPoint = stroke;
  nanPoint.stroke.points[1].position.x() = std::nan("");
  auto badLayer = stroke;
  badLayer.layer = "nope";
  auto missesPlane = stroke;
  missesPlane.stroke.points = {{{320, 240}, 0, 1}, {{320, 10}, 8, 1}};
  missesPlane.options = planeOptions({0, 0, 100}, {0, 0, 1});  // behind the camera
  for (const Event& e :
       std::vector<Event>{unknownTool, onePoint, nanPoint, badLayer, missesPlane,
                          CommandEvent{"explode", nlohmann::json::object()},
                          CommandEvent{"delete", {{"ids", {"c99"}}}},
                          CommandEvent{"delete", {{"ids", {"c1", "c1"}}}},
                          CommandEvent{"delete", {{"ids", nlohmann::json::array()}}},
                          CommandEvent{"set_layer", {{"name", "nope"}}}}) {
    EXPECT_THROW(s.apply(e), InputError);
    EXPECT_EQ(io::modelToJson(s.document()).dump(), before);
    s.document().validate();
    EXPECT_EQ(s.camera(), camera);
    EXPECT_EQ(s.activeLayer(), "base");
    EXPECT_TRUE(s.canUndo());
    EXPECT_FALSE(s.canRedo());
  }
  EXPECT_EQ(s.events().size(), 2U);
  // No id was used up by the failed events: a stroke elsewhere (not over c1, which it would
  // oversketch) is c2.
  s.apply(strokeThrough({{10, 400}, {300, 410}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0})));
  EXPECT_EQ(s.document().layers[0].curves.back().id, "c2");
  // applyAll names the failing event's index.
  try {
    s.applyAll({stroke, onePoint}, 10);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("events[11]"), std::string::npos) << e.what();
  }
}

// A tool whose edit adds a curve and removes an id that does not exist: applying it fails after
// the session has allocated the new curve's id.
class FailingEditTool final : public tools::Tool {
 public:
  std::string_view name() const override { return "failing"; }
  std::vector<std::string> optionNames() const override { return {"plane"}; }
  tools::OptionsPtr parseOptions(const json::JsonReader& /*options*/) const override {
    return std::make_shared<const tools::ToolOptions>();
  }
  document::Edit apply(const tools::ToolContext&, const tools::ToolRequest& request,
                       tools::StageTimes&) const override {
    document::Curve c;
    c.points = {{0, 0, 0}, {1, 0, 0}};
    document::Edit e;
    e.additions.push_back({request.layer, 0, c});
    e.removals.push_back("c999");
    return e;
  }
};

TEST(Session, AFailedEditGivesBackTheIdsItTook) {
  auto registry = std::make_shared<tools::ToolRegistry>();
  registry->add(std::make_unique<tools::plane::PlaneTool>());
  registry->add(std::make_unique<FailingEditTool>());
  Session s(sphereScene(), {}, registry);
  s.apply(CameraEvent{view::Camera::lookAt({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480)});
  const auto stroke =
      strokeThrough({{10, 300}, {300, 310}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0}));
  s.apply(stroke);  // c1
  auto failing = stroke;
  failing.tool = "failing";
  EXPECT_THROW(s.apply(failing), InputError);
  EXPECT_EQ(s.document().curveCount(), 1U);
  s.apply(strokeThrough({{10, 400}, {300, 410}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0})));
  EXPECT_EQ(s.document().layers[0].curves.back().id, "c2");  // not c3: c2 was given back
}

TEST(Session, StrokesGoToTheActiveOrNamedLayer) {
  SceneSpec scene = sphereScene();
  scene.layers.push_back({"shell", {}});
  Session s(scene);
  EXPECT_EQ(s.activeLayer(), "shell");
  s.apply(CameraEvent{view::Camera::lookAt({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480)});
  auto stroke = strokeThrough({{10, 300}, {300, 310}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0}));
  s.apply(stroke);
  s.apply(CommandEvent{"set_layer", {{"layer", "base"}}});
  s.apply(stroke);
  // Another stroke (the same one would oversketch the shell's curve).
  stroke = strokeThrough({{10, 400}, {300, 410}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0}));
  stroke.layer = "shell";
  s.apply(stroke);
  EXPECT_EQ(s.document().layer("shell").curves.size(), 2U);
  EXPECT_EQ(s.document().layer("base").curves.size(), 1U);
  EXPECT_EQ(s.document().layer("base").meshes.size(), 1U);
}

TEST(Session, SceneErrorsNameTheLayerAndMesh) {
  SceneSpec scene;
  scene.layers.push_back({"base", {{"builtin:sphere", {{"radius", -2.0}}, Mat4::Identity()}}});
  try {
    Session s(scene);
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("layers[0].meshes[0]"), std::string::npos) << what;
    EXPECT_NE(what.find("radius"), std::string::npos) << what;
  }
  scene.layers[0].meshes[0].params = {{"raduis", 2.0}};
  EXPECT_THROW(Session{scene}, InputError);
  scene.layers[0].meshes[0].params = {{"resolution", -3}};  // not silently the default
  EXPECT_THROW(Session{scene}, InputError);
  scene.layers[0].meshes[0] = {"builtin:box", {{"resolution", 4096}}, Mat4::Identity()};
  EXPECT_THROW(Session{scene}, InputError);  // 200 million triangles: refused, not an OOM kill
  scene.layers[0].meshes[0] = {"builtin:teapot", nlohmann::json::object(), Mat4::Identity()};
  EXPECT_THROW(Session{scene}, InputError);
  scene.layers = {{"a", {}}, {"a", {}}};
  EXPECT_THROW(Session{scene}, InputError);
}

}  // namespace
}  // namespace skein::session
