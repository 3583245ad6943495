// The engine platform seen through the session: commands routed to the tool that defines them,
// tool state that undo covers, deletes that cascade, layers, tool versions, and the derived-data
// cache with its invalidation. A small test engine ("probe") exercises what the plane tools do
// not.
#include "skein/error.h"
#include "skein/io/journal.h"
#include "skein/io/session_json.h"
#include "skein/session/session.h"
#include "skein/tools/plane/plane_tool.h"

#include "support/session_builders.h"
#include "support/test_output.h"

#include <gtest/gtest.h>

namespace skein::session {
namespace {

using skein::testing::planeOptions;
using skein::testing::strokeThrough;

// The probe's state: the curve it pinned and a counter, as typed engine state.
struct Pin {
  document::Id curve;
  int count = 0;
  bool operator==(const Pin&) const = default;
};
nlohmann::json toJson(const Pin& p) {
  return {{"curve", p.curve}, {"count", p.count}};
}
std::vector<document::Id> referencesOf(const Pin& p) {
  return {p.curve};
}

struct ProbeOptions final : tools::ToolOptions {
  double height = 0.0;
};

// Tool "probe": a stroke makes a curve of its first and last samples at `height` on the plane
// z = 0 seen from the camera, and records them as per-curve data; command "pin" {"curve"} pins
// a curve in tool state (incrementing a counter); command "raise" {"curve", "by"} replaces a curve
// in place, moved up.
class ProbeTool final : public tools::Tool {
 public:
  std::string_view name() const override { return "probe"; }
  int version() const override { return 3; }
  std::vector<std::string> optionNames() const override { return {"height"}; }
  tools::OptionsPtr parseOptions(const json::JsonReader& r) const override {
    auto o = std::make_shared<ProbeOptions>();
    o->height = r.number("height", 0.0);
    return o;
  }
  std::optional<std::string> poll(const tools::ToolContext& context) const override {
    if (context.document.toolState.find("probe.locked")) {
      return "the probe is locked";
    }
    return std::nullopt;
  }
  document::Edit apply(const tools::ToolContext& context, const tools::ToolRequest& request,
                       tools::StageTimes& stages) const override {
    const double h = tools::optionsAs<ProbeOptions>(request.options).height;
    document::Curve c;
    c.tool = "probe";
    c.type = "probe";
    const auto& pts = request.stroke.points;
    c.points = {{pts.front().position.x(), pts.front().position.y(), h},
                {pts.back().position.x(), pts.back().position.y(), h}};
    c.strokes = {tools::drawnStroke(context, request)};
    c.data.set("probe.height", document::makeData("probe.height", h));
    document::Edit e;
    e.label = "probe";
    e.additions.push_back({request.layer, 0, c});
    stages.emplace_back("probe", 0.0);
    return e;
  }
  std::vector<tools::CommandSpec> commands() const override {
    return {{"pin", {"curve"}, "pin a curve"},
            {"raise", {"curve", "by"}, "move a curve up"},
            {"lock", {}, "stop the probe"},
            {"patch", {}, "add a triangle on the bottom layer"},
            {"spawn", {}, "add a curve and pin it"}};
  }
  document::Edit command(const tools::ToolContext& context, const std::string& name,
                         const json::JsonReader& args) const override {
    if (name == "patch") {
      document::Surface tri;
      tri.vertices = {{-1, 5, -1}, {1, 5, -1}, {0, 5, 1}};
      tri.triangles = {{0, 2, 1}};
      document::Edit patch;
      patch.additions.push_back({context.document.layers.front().name, 0, tri});
      return patch;
    }
    if (name == "spawn") {
      document::Curve c;
      c.points = {{0, 0, 0}, {0, 1, 0}};
      document::Edit spawn;
      spawn.additions.push_back({context.document.layers.front().name, 0, c});
      // The curve has no id yet: the session gives it the next one, which state can name now.
      const document::Id id = context.document.peekId(document::ItemKind::Curve);
      spawn.stateChanges.push_back({"probe.pin", document::makeData("probe.pin", Pin{id, 0})});
      return spawn;
    }
    if (name == "lock") {
      document::Edit lock;
      lock.stateChanges.push_back({"probe.locked", document::makeData("probe.locked", true)});
      return lock;
    }
    const std::string id = args["curve"].string();
    const document::Curve* c = context.document.findCurve(id);
    if (c == nullptr) {
      throw InputError(args["curve"].path() + ": no curve '" + id + "'");
    }
    document::Edit e;
    e.label = name;
    if (name == "pin") {
      const Pin* old = context.document.toolState.get<Pin>("probe.pin");
      e.stateChanges.push_back(
          {"probe.pin", document::makeData("probe.pin", Pin{id, old ? old->count + 1 : 1})});
    } else {
      document::Curve moved = *c;
      for (Vec3& p : moved.points) {
        p.z() += args["by"].number();
      }
      e.replacements.emplace_back(std::move(moved));
    }
    return e;
  }
};

struct TwoStepOptions final : tools::ToolOptions {
  bool fail = false;
};

// Tool "two_step": a stroke adds a curve (as the probe does) and, as a follow-up, its own undo
// step, raises it by 1; with {"fail": 1} a second follow-up removes a curve that does not
// exist.
class TwoStepTool final : public tools::Tool {
 public:
  std::string_view name() const override { return "two_step"; }
  std::vector<std::string> optionNames() const override { return {"fail"}; }
  tools::OptionsPtr parseOptions(const json::JsonReader& r) const override {
    auto o = std::make_shared<TwoStepOptions>();
    o->fail = r.number("fail", 0.0) != 0.0;
    return o;
  }
  document::Edit apply(const tools::ToolContext& context, const tools::ToolRequest& request,
                       tools::StageTimes& /*stages*/) const override {
    document::Curve c;
    c.tool = "two_step";
    const auto& pts = request.stroke.points;
    c.points = {{pts.front().position.x(), pts.front().position.y(), 0.0},
                {pts.back().position.x(), pts.back().position.y(), 0.0}};
    document::Edit add;
    add.label = "add";
    add.additions.push_back({request.layer, 0, c});
    document::Edit raise;
    raise.label = "raise";
    c.id = context.document.peekId(document::ItemKind::Curve);
    for (Vec3& p : c.points) {
      p.z() += 1.0;
    }
    raise.replacements.emplace_back(c);
    request.outcome->followUps.push_back(raise);
    if (tools::optionsAs<TwoStepOptions>(request.options).fail) {
      document::Edit bad;
      bad.removals.emplace_back("c999");
      request.outcome->followUps.push_back(bad);
    }
    return add;
  }
};

std::shared_ptr<tools::ToolRegistry> registryWithProbe() {
  auto r = std::make_shared<tools::ToolRegistry>();
  r->add(std::make_unique<tools::plane::PlaneTool>());
  r->add(std::make_unique<ProbeTool>());
  r->add(std::make_unique<TwoStepTool>());
  return r;
}

const view::Camera kCamera = view::Camera::lookAt({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);

SceneSpec sphereScene() {
  SceneSpec scene;
  scene.layers.push_back({"base", {{"builtin:sphere", {{"radius", 1.0}}, Mat4::Identity()}}});
  return scene;
}

Session probeSession() {
  Session s(sphereScene(), {}, registryWithProbe());
  s.apply(CameraEvent{kCamera});
  return s;
}

StrokeEvent probeStroke(double height) {
  return strokeThrough({{10, 20}, {30, 40}}, "probe", {{"height", height}});
}

std::string errorOf(Session& s, const Event& e) {
  try {
    s.apply(e);
  } catch (const InputError& err) {
    return err.what();
  }
  return "";
}

TEST(EnginePlatform, CommandsAreRoutedToTheToolThatDefinesThem) {
  Session s = probeSession();
  s.apply(probeStroke(1.0));  // c1
  s.apply(CommandEvent{"raise", {{"curve", "c1"}, {"by", 2.5}}});
  s.document().validate();
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_EQ(c.id, "c1");  // replaced in place: same id, same position
  EXPECT_EQ(c.points[0].z(), 3.5);
  EXPECT_EQ(*c.data.get<double>("probe.height"), 1.0);
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_EQ(s.document().layers[0].curves[0].points[0].z(), 1.0);

  const std::string unknown = errorOf(s, CommandEvent{"explode", nlohmann::json::object()});
  EXPECT_NE(unknown.find("unknown command 'explode'; known commands: undo, redo, delete, "
                         "set_layer, set_drawing_layer, add_layer, set_base_layer, move_layer, "
                         "set_layer_visible, set_layer_locked, pin, raise, lock, patch, spawn"),
            std::string::npos)
      << unknown;
  const std::string badArg = errorOf(s, CommandEvent{"pin", {{"curve", "c1"}, {"colour", 1}}});
  EXPECT_NE(badArg.find("args.colour: command 'pin' has no argument 'colour'; its arguments are: "
                        "curve"),
            std::string::npos)
      << badArg;
  EXPECT_NE(errorOf(s, CommandEvent{"undo", {{"steps", 2}}}).find("no argument 'steps'"),
            std::string::npos);
}

TEST(EnginePlatform, ToolStateIsInTheDocumentAndUndoCoversIt) {
  Session s = probeSession();
  s.apply(probeStroke(0.0));  // c1
  s.apply(probeStroke(0.0));  // c2
  s.apply(CommandEvent{"pin", {{"curve", "c1"}}});
  s.apply(CommandEvent{"pin", {{"curve", "c2"}}});
  ASSERT_NE(s.document().toolState.get<Pin>("probe.pin"), nullptr);
  EXPECT_EQ(*s.document().toolState.get<Pin>("probe.pin"), (Pin{"c2", 2}));
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_EQ(*s.document().toolState.get<Pin>("probe.pin"), (Pin{"c1", 1}));
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_EQ(s.document().toolState.find("probe.pin"), nullptr);
  s.apply(CommandEvent{"redo", nlohmann::json::object()});
  s.apply(CommandEvent{"redo", nlohmann::json::object()});
  EXPECT_EQ(*s.document().toolState.get<Pin>("probe.pin"), (Pin{"c2", 2}));
  // Deleting the pinned curve clears the state that names it, undoably.
  s.apply(CommandEvent{"delete", {{"ids", {"c2"}}}});
  s.document().validate();
  EXPECT_EQ(s.document().toolState.find("probe.pin"), nullptr);
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_EQ(s.document().toolState.get<Pin>("probe.pin")->curve, "c2");
  s.document().validate();
}

TEST(EnginePlatform, StateCanNameAnItemAddedInTheSameEdit) {
  Session s = probeSession();
  s.apply(probeStroke(0.0));  // c1
  s.apply(CommandEvent{"spawn", nlohmann::json::object()});
  s.document().validate();
  EXPECT_EQ(s.document().toolState.get<Pin>("probe.pin")->curve, "c2");
  EXPECT_NE(s.document().findCurve("c2"), nullptr);
}

TEST(EnginePlatform, DeleteCascadesToWhatIsBuiltOnTheCurve) {
  Session s = probeSession();
  s.apply(probeStroke(0.0));  // c1
  s.apply(probeStroke(1.0));  // c2
  // A surface bounded by c1 and c2, as a later engine will make it: through a test-only edit.
  document::Document copy = s.document();
  document::Surface patch;
  patch.id = "s1";
  patch.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  patch.triangles = {{0, 1, 2}};
  patch.boundary = {"c1", "c2"};
  document::Edit e;
  e.additions.push_back({"base", 0, patch});
  copy.allocateId(document::ItemKind::Surface);
  document::applyEdit(copy, e);
  EXPECT_EQ(document::withDependents(copy, {"c1"}), (std::vector<document::Id>{"c1", "s1"}));
  // Through the session: the surfaceless case deletes just the curve.
  s.apply(CommandEvent{"delete", {{"ids", {"c1"}}}});
  EXPECT_EQ(s.document().curveCount(), 1U);
  const std::string missing = errorOf(s, CommandEvent{"delete", {{"ids", {"c2", "c7"}}}});
  EXPECT_NE(missing.find("args.ids[1]: no curve, surface or volume with id 'c7'"),
            std::string::npos)
      << missing;
}

TEST(EnginePlatform, AStrokesFollowUpsAreUndoStepsOfTheirOwn) {
  Session s = probeSession();
  s.apply(probeStroke(0.5));
  const StrokeEvent twoStep =
      strokeThrough({{10, 20}, {30, 40}}, "two_step", nlohmann::json::object());
  s.apply(twoStep);
  s.document().validate();
  ASSERT_NE(s.document().findCurve("c2"), nullptr);
  EXPECT_DOUBLE_EQ(s.document().findCurve("c2")->points[0].z(), 1.0);  // added, then raised
  EXPECT_TRUE(s.timings().back().outcome.followUps.empty());           // the timing keeps no edits
  const document::Document raised = s.document();
  s.apply(CommandEvent{"undo", nlohmann::json::object()});  // the follow-up
  EXPECT_DOUBLE_EQ(s.document().findCurve("c2")->points[0].z(), 0.0);
  const document::Document added = s.document();
  s.apply(CommandEvent{"undo", nlohmann::json::object()});  // the stroke's own edit
  EXPECT_EQ(s.document().findCurve("c2"), nullptr);
  s.apply(CommandEvent{"redo", nlohmann::json::object()});
  EXPECT_EQ(s.document(), added);
  s.apply(CommandEvent{"redo", nlohmann::json::object()});
  EXPECT_EQ(s.document(), raised);
  // Replay: the same events, the same steps.
  Session r = probeSession();
  r.apply(probeStroke(0.5));
  r.apply(twoStep);
  r.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_EQ(r.document(), added);
  // A failing follow-up leaves nothing: not the stroke's edit, not the first follow-up, and the
  // redo stack and the ids are as they were.
  EXPECT_TRUE(r.canRedo());
  const std::string why =
      errorOf(r, strokeThrough({{10, 20}, {30, 40}}, "two_step", {{"fail", 1}}));
  EXPECT_NE(why.find("c999"), std::string::npos) << why;
  EXPECT_EQ(r.document(), added);
  EXPECT_TRUE(r.canRedo());
  EXPECT_EQ(r.events().size(), 4U);  // camera, two strokes, undo: the failed stroke is not recorded
  r.apply(probeStroke(0.5));
  EXPECT_NE(r.document().findCurve("c3"), nullptr);  // c3 is still the next id
  r.document().validate();
}

TEST(EnginePlatform, PollSaysWhenAToolCannotApply) {
  Session s = probeSession();
  EXPECT_NO_THROW(s.beginStroke(probeStroke(0.0), kCamera));
  s.apply(CommandEvent{"lock", nlohmann::json::object()});
  EXPECT_EQ(s.tools().get("probe").poll(s.toolContext()), "the probe is locked");
  EXPECT_THROW(s.beginStroke(probeStroke(0.0), kCamera), InputError);
  EXPECT_NE(
      errorOf(s, probeStroke(0.0)).find("tool 'probe' cannot be used now: the probe is locked"),
      std::string::npos);
  s.apply(CommandEvent{"undo", nlohmann::json::object()});  // state is undoable
  EXPECT_NO_THROW(s.apply(probeStroke(0.0)));
}

TEST(EnginePlatform, LayersAreAddedUndoablyAndSetByName) {
  Session s = probeSession();
  s.apply(CommandEvent{"add_layer", {{"layer", "armour"}}});
  EXPECT_EQ(s.document().layers.back().name, "armour");
  s.apply(CommandEvent{"set_layer", {{"layer", "armour"}}});
  s.apply(probeStroke(0.0));
  EXPECT_EQ(s.document().layer("armour").curves.size(), 1U);
  EXPECT_NE(errorOf(s, CommandEvent{"add_layer", {{"layer", "armour"}}}).find("already used"),
            std::string::npos);
  EXPECT_NE(errorOf(s, CommandEvent{"set_layer", {{"layer", "nope"}}}).find("args.layer"),
            std::string::npos);
}

TEST(EnginePlatform, AStrokeRecordsItsToolVersionAndAnotherVersionWarns) {
  Session s = probeSession();
  const auto live = s.beginStroke(probeStroke(0.0), kCamera);
  EXPECT_EQ(live->event().toolVersion, 3);
  StrokeEvent old = probeStroke(0.0);
  old.toolVersion = 2;
  s.apply(old);
  ASSERT_EQ(s.warnings().size(), 1U);
  EXPECT_NE(s.warnings()[0].find("drawn with probe version 2, replayed with version 3"),
            std::string::npos)
      << s.warnings()[0];
  StrokeEvent same = probeStroke(0.0);
  same.toolVersion = 3;
  s.apply(same);
  EXPECT_EQ(s.warnings().size(), 1U);
}

TEST(EnginePlatform, RegistryRefusesCollidingNames) {
  // An option named like a stroke event's own member, or a command that is taken.
  class Colliding final : public tools::Tool {
   public:
    explicit Colliding(std::vector<std::string> options, std::vector<tools::CommandSpec> commands)
        : options_(std::move(options)), commands_(std::move(commands)) {}
    std::string_view name() const override { return "colliding"; }
    std::vector<std::string> optionNames() const override { return options_; }
    tools::OptionsPtr parseOptions(const json::JsonReader&) const override { return nullptr; }
    document::Edit apply(const tools::ToolContext&, const tools::ToolRequest&,
                         tools::StageTimes&) const override {
      return {};
    }
    std::vector<tools::CommandSpec> commands() const override { return commands_; }

   private:
    std::vector<std::string> options_;
    std::vector<tools::CommandSpec> commands_;
  };
  auto r = registryWithProbe();
  EXPECT_THROW(r->add(std::make_unique<Colliding>(std::vector<std::string>{"layer"},
                                                  std::vector<tools::CommandSpec>{})),
               std::invalid_argument);
  EXPECT_THROW(r->add(std::make_unique<Colliding>(
                   std::vector<std::string>{}, std::vector<tools::CommandSpec>{{"undo", {}, ""}})),
               std::invalid_argument);
  EXPECT_THROW(r->add(std::make_unique<Colliding>(
                   std::vector<std::string>{}, std::vector<tools::CommandSpec>{{"pin", {}, ""}})),
               std::invalid_argument);
}

// Every event kind, every session command, and an engine command, through a session file and a
// journal: read back equal, and replayed to the same document.
TEST(EnginePlatform, EveryEventKindRoundTripsThroughSessionFileAndJournal) {
  auto registry = registryWithProbe();
  SceneSpec scene = sphereScene();
  std::vector<Event> events;
  events.emplace_back(CameraEvent{kCamera});
  StrokeEvent plane =
      strokeThrough({{10, 300}, {300, 310}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0}));
  plane.toolVersion = 1;
  plane.stroke.modifiers = {"shift"};
  events.emplace_back(plane);
  events.emplace_back(probeStroke(2.0));
  events.emplace_back(CommandEvent{"add_layer", {{"layer", "name"}}});  // a layer called "name"
  events.emplace_back(CommandEvent{"set_layer", {{"layer", "name"}}});
  StrokeEvent onBase = probeStroke(1.0);
  onBase.layer = "base";
  events.emplace_back(onBase);
  events.emplace_back(CommandEvent{"pin", {{"curve", "c2"}}});
  events.emplace_back(CommandEvent{"raise", {{"curve", "c1"}, {"by", 1.0}}});
  events.emplace_back(CommandEvent{"undo", nlohmann::json::object()});
  events.emplace_back(CommandEvent{"redo", nlohmann::json::object()});
  events.emplace_back(CommandEvent{"delete", {{"ids", {"c3"}}}});
  events.emplace_back(probeStroke(0.5));

  Session direct(scene, {}, registry);
  direct.applyAll(events);
  EXPECT_EQ(direct.activeLayer(), "name");

  const std::filesystem::path dir = skein::testing::freshOutputDir("engine_platform_round_trip");
  io::writeSessionFile(dir / "s.json", scene, events);
  const io::SessionFile file = io::readSessionFile(dir / "s.json", *registry);
  EXPECT_EQ(file.events, events);
  {
    io::JournalWriter journal(dir / "s.journal.jsonl", scene);
    for (const Event& e : events) {
      journal.append(e);
    }
  }
  const io::SessionFile journalled = io::readSessionFile(dir / "s.journal.jsonl", *registry);
  EXPECT_EQ(journalled.events, events);
  for (const io::SessionFile* f : {&file, &journalled}) {
    Session replayed(f->scene, f->baseDir, registry);
    replayed.applyAll(f->events);
    replayed.document().validate();
    EXPECT_EQ(replayed.document(), direct.document());
    EXPECT_EQ(replayed.activeLayer(), "name");
  }
  // The command's arguments sit under "args": the layer called "name" survives.
  const nlohmann::json written = io::eventToJson(events[4]);
  EXPECT_EQ(written["name"], "set_layer");
  EXPECT_EQ(written["args"]["layer"], "name");
}

TEST(EnginePlatform, OldCommandsAreStillRead) {
  // Before args were nested, arguments were members; set_layer's layer was lost to "name".
  const nlohmann::json root = nlohmann::json::parse(R"({"skein_session": 1,
    "layers": [{"name": "base"}, {"name": "top"}],
    "events": [
      {"type": "camera", "eye": [0, 2, 6], "target": [0, 0, 0]},
      {"type": "stroke", "tool": "plane", "plane": {"point": [0, 0, 0], "normal": [0, 1, 0]},
       "points": [[10, 300], [300, 310]]},
      {"type": "command", "name": "set_layer"},
      {"type": "command", "name": "delete", "ids": ["c1"]},
      {"type": "command", "name": "undo"}]})");
  const io::SessionFile file = io::parseSession(root, {});
  ASSERT_EQ(file.events.size(), 4U);    // the set_layer without its layer is left out...
  ASSERT_EQ(file.warnings.size(), 1U);  // ...and said so
  EXPECT_NE(file.warnings[0].find("events[2]: a set_layer command written by an older Skein"),
            std::string::npos)
      << file.warnings[0];
  EXPECT_EQ(std::get<CommandEvent>(file.events[2]).args, nlohmann::json({{"ids", {"c1"}}}));
  Session s(file.scene);
  s.applyAll(file.events);
  EXPECT_EQ(s.document().curveCount(), 1U);                // deleted, then undone
  EXPECT_EQ(s.document().layer("top").curves.size(), 1U);  // the active layer stayed "top"
}

TEST(EnginePlatform, UnknownOptionsAreErrorsWhenTheFileIsRead) {
  const nlohmann::json root = nlohmann::json::parse(R"({"skein_session": 1, "events": [
      {"type": "camera", "eye": [0, 2, 6], "target": [0, 0, 0]},
      {"type": "stroke", "tool": "view_plane", "bogus": 1, "points": [[10, 300], [300, 310]]}]})");
  try {
    io::parseSession(root, {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("events[1]: bogus: tool 'view_plane' has no option 'bogus'; its options "
                        "are: point"),
              std::string::npos)
        << what;
  }
}

TEST(DerivedCache, LayerScenesAreReusedUntilAnEditTouchesTheirLayers) {
  SceneSpec scene = sphereScene();
  scene.layers.push_back({"top", {{"builtin:box", {{"center", {5, 0, 0}}}, Mat4::Identity()}}});
  Session s(scene, {}, registryWithProbe());
  s.apply(CameraEvent{kCamera});
  cache::DerivedCache& cache = s.cache();
  const scene::RayScene& base = cache.layerScene(s.document(), {"base", true});
  EXPECT_EQ(base.objectCount(), 1U);  // the sphere, not the box above
  const geometry::Ray towardsBox{{5, 0, 5}, {0, 0, -1}};
  EXPECT_FALSE(base.firstHit(towardsBox).has_value());
  EXPECT_TRUE(cache.layerScene(s.document(), {"top", true}).firstHit(towardsBox).has_value());
  const std::size_t computed = cache.stats().computed;
  cache.layerScene(s.document(), {"base", true});
  EXPECT_EQ(cache.stats().computed, computed);  // reused
  // Curves are no ray geometry: strokes leave the scene alone, but not a value that reads curves.
  int calls = 0;
  const std::function<int()> countCurves = [&calls] { return ++calls; };
  cache.require<int>("probe.curves", {{"base"}, false, true, {}}, countCurves);
  StrokeEvent onBase = probeStroke(0.0);
  onBase.layer = "base";
  s.apply(onBase);
  EXPECT_TRUE(cache.contains("cache.layer_scene:all:base"));
  EXPECT_FALSE(cache.contains("probe.curves"));
  // A surface on "base" drops the scenes of "base" and of the layers above, not the mesh's field.
  const scene::DistanceField& field = cache.distanceField(s.document(), "m1");
  EXPECT_NEAR(field.distance({0, 0, 1.2}), 0.2, 2 * field.voxelSize());
  s.apply(CommandEvent{"patch", nlohmann::json::object()});
  EXPECT_FALSE(cache.contains("cache.layer_scene:all:base"));
  EXPECT_FALSE(cache.contains("cache.layer_scene:all:top"));
  EXPECT_TRUE(cache.contains("cache.distance_field:m1"));
  const geometry::Ray down{{0, 9, -0.2}, {0, -1, 0}};
  EXPECT_NEAR(cache.layerScene(s.document(), {"base", true}).firstHit(down)->t, 4.0, 1e-6);
  // Undo is an edit too.
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_FALSE(cache.contains("cache.layer_scene:all:base"));
  EXPECT_NEAR(cache.layerScene(s.document(), {"base", true}).firstHit(down)->t, 8.0, 0.05);
  // A new layer drops every layer-dependent value.
  s.apply(CommandEvent{"add_layer", {{"layer", "shell"}}});
  EXPECT_FALSE(cache.contains("cache.layer_scene:all:base"));
}

// Distance fields built in the background (prefetchDistanceFields) are the ones distanceField()
// would build, taken when first needed and built once; a mesh an edit removes drops its build.
TEST(DerivedCache, PrefetchedDistanceFieldsAreTheOnesBuiltOnDemand) {
  SceneSpec scene = sphereScene();
  scene.layers.push_back({"top", {{"builtin:box", {{"center", {5, 0, 0}}}, Mat4::Identity()}}});
  Session s(scene, {}, registryWithProbe());
  Session direct(scene, {}, registryWithProbe());
  cache::DerivedCache& cache = s.cache();
  EXPECT_EQ(cache.prefetchDistanceFields(s.document()), 2U);  // the sphere and the box
  EXPECT_EQ(cache.prefetchDistanceFields(s.document()), 0U);  // under way already
  const std::size_t computed = cache.stats().computed;
  for (const char* id : {"m1", "m2"}) {
    const scene::DistanceField& field = cache.distanceField(s.document(), id);
    const scene::DistanceField& built = direct.cache().distanceField(direct.document(), id);
    EXPECT_EQ(field.voxelSize(), built.voxelSize()) << id;
    for (const Vec3& p : {Vec3(0, 0, 1.2), Vec3(4.6, 0.1, -0.2), Vec3(0.3, -0.9, 0.1)}) {
      EXPECT_EQ(field.distance(p), built.distance(p)) << id;
    }
  }
  EXPECT_EQ(cache.stats().computed, computed + 2);
  EXPECT_EQ(cache.stats().prefetched, 2U);  // the background builds, not builds of its own
  EXPECT_TRUE(cache.fieldsInProgress().empty());
  EXPECT_EQ(cache.prefetchDistanceFields(s.document()), 0U);  // built
  cache.distanceField(s.document(), "m1");
  EXPECT_EQ(cache.stats().computed, computed + 2);  // reused
  // A build under way for a mesh that goes: dropped, and a new one starts for the mesh that
  // comes back (undo).
  Session edited(scene, {}, registryWithProbe());
  ASSERT_EQ(edited.cache().prefetchDistanceFields(edited.document()), 2U);
  cache::DocumentChange removed;
  removed.items.insert("m2");
  edited.cache().invalidate(removed);
  EXPECT_EQ(edited.cache().prefetchDistanceFields(edited.document()), 1U);
}

TEST(DerivedCache, SketchedSurfacesOfLowerLayersAreRayQueryable) {
  document::Document doc;
  doc.addLayer("base");
  doc.addLayer("top");
  document::Surface floor;
  floor.id = doc.allocateId(document::ItemKind::Surface);
  floor.vertices = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
  floor.triangles = {{0, 2, 1}, {0, 3, 2}};
  document::Edit e;
  e.additions.push_back({"base", 0, floor});
  document::applyEdit(doc, e);
  cache::DerivedCache cache;
  const geometry::Ray down{{0.2, 3, 0.3}, {0, -1, 0}};
  const auto hit = cache.layerScene(doc, {"top", true}).firstHit(down);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 3.0, 1e-6);
  EXPECT_FALSE(cache.layerScene(doc, {"top", false}).firstHit(down).has_value());  // meshes only
}

TEST(DerivedCache, ContoursAreKeptPerCameraAndDroppedByCameraEvents) {
  Session s = probeSession();
  cache::DerivedCache& cache = s.cache();
  const std::vector<Polyline3>& contours = cache.occludingContours(s.document(), "base", kCamera);
  ASSERT_FALSE(contours.empty());
  const std::size_t computed = cache.stats().computed;
  cache.occludingContours(s.document(), "base", kCamera);
  EXPECT_EQ(cache.stats().computed, computed);
  s.apply(CameraEvent{view::Camera::lookAt({6, 0, 0}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480)});
  EXPECT_FALSE(cache.contains("cache.contours:base"));
  // The same key asked for another camera recomputes for that camera.
  const view::Camera other = view::Camera::lookAt({0, 6, 0.1}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  cache.occludingContours(s.document(), "base", kCamera);
  cache.occludingContours(s.document(), "base", other);
  EXPECT_EQ(cache.stats().computed, computed + 2);
  // The generic slot: typed, computed once.
  int calls = 0;
  const std::function<int()> compute = [&calls] { return ++calls; };
  EXPECT_EQ(cache.require<int>("probe.answer", {{"base"}, false}, compute), 1);
  EXPECT_EQ(cache.require<int>("probe.answer", {{"base"}, false}, compute), 1);
  EXPECT_THROW(cache.require<double>("probe.answer", {}, [] { return 0.0; }), std::logic_error);
}

}  // namespace
}  // namespace skein::session

namespace skein::session {
namespace {

TEST(EventTime, TimesMustNotDecreaseAndReachTheTools) {
  Session s = probeSession();
  StrokeEvent first = probeStroke(0.0);
  first.atMs = 1000.0;
  s.apply(first);
  EXPECT_EQ(s.lastEventTime(), 1000.0);
  StrokeEvent untimed = probeStroke(0.0);  // counts as long after; leaves the last time alone
  s.apply(untimed);
  EXPECT_EQ(s.lastEventTime(), 1000.0);
  CommandEvent early{"undo", nlohmann::json::object(), 999.0};
  const std::string error = errorOf(s, early);
  EXPECT_NE(error.find("at_ms: 999.000000 ms is before the previous event's 1000.000000 ms"),
            std::string::npos)
      << error;
  EXPECT_EQ(s.events().size(), 3U);   // not recorded
  CameraEvent same{kCamera, 1000.0};  // equal times are fine
  s.apply(same);
  EXPECT_NE(errorOf(s, CameraEvent{kCamera, -5.0}).find("at_ms"), std::string::npos);
  // The tools see the event's time, and a live stroke the time it began.
  EXPECT_EQ(s.toolContext(kCamera, 1200.0).atMs, 1200.0);
  StrokeEvent header = probeStroke(0.0);
  header.atMs = 1500.0;
  const auto live = s.beginStroke(header, kCamera);
  EXPECT_EQ(live->event().atMs, 1500.0);
}

TEST(EventTime, TimesRoundTripAndOldFilesHaveNone) {
  std::vector<Event> events;
  events.emplace_back(CameraEvent{kCamera, 0.0});
  StrokeEvent stroke = probeStroke(1.0);
  stroke.atMs = 16.5;
  events.emplace_back(stroke);
  events.emplace_back(CommandEvent{"undo", nlohmann::json::object(), 2000.0});
  auto registry = registryWithProbe();
  for (const Event& e : events) {
    const nlohmann::json j = io::eventToJson(e);
    EXPECT_EQ(j["at_ms"], *eventTime(e));
    EXPECT_EQ(io::eventFromJson(io::JsonReader(j, "e"), *registry), e);
  }
  const nlohmann::json old = {{"type", "command"}, {"name", "undo"}};
  EXPECT_FALSE(eventTime(io::eventFromJson(io::JsonReader(old, "e"))).has_value());
  // A camera event's members are checked too: a typo is not ignored.
  const nlohmann::json typo = {
      {"type", "camera"}, {"eye", {0, 0, 5}}, {"target", {0, 0, 0}}, {"fov_deg", 30}};
  EXPECT_THROW(io::eventFromJson(io::JsonReader(typo, "e")), InputError);
  const nlohmann::json negative = {{"type", "command"}, {"name", "undo"}, {"at_ms", -1}};
  EXPECT_THROW(io::eventFromJson(io::JsonReader(negative, "e")), InputError);
}

}  // namespace
}  // namespace skein::session
