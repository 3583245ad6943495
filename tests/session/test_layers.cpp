// Layers through the session: the drawing layer (set_drawing_layer, alias set_layer) and the base
// layer (set_base_layer, default: the layer below the drawing layer) the tools see in their
// context; visibility, locks and order as undoable document state; all of it replayed from the
// events and written in the model.
#include "skein/error.h"
#include "skein/io/model_json.h"
#include "skein/session/session.h"

#include "support/session_builders.h"

#include <gtest/gtest.h>

namespace skein::session {
namespace {

using skein::testing::planeOptions;
using skein::testing::strokeThrough;

const view::Camera kCamera = view::Camera::lookAt({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);

Session sphereSession() {
  SceneSpec scene;
  scene.layers.push_back({"body", {{"builtin:sphere", {{"radius", 1.0}}, Mat4::Identity()}}});
  Session s(scene);
  s.apply(CameraEvent{kCamera});
  return s;
}

StrokeEvent planeStroke() {
  return strokeThrough({{300, 200}, {320, 210}, {340, 230}}, "plane",
                       planeOptions({0, 0, 0}, {0, 0, 1}));
}

CommandEvent command(const std::string& name, nlohmann::json args) {
  return CommandEvent{name, std::move(args)};
}

std::string errorOf(Session& s, const Event& e) {
  try {
    s.apply(e);
  } catch (const InputError& err) {
    return err.what();
  }
  return "";
}

std::vector<std::string> layerNames(const Session& s) {
  std::vector<std::string> out;
  for (const document::Layer& l : s.document().layers) {
    out.push_back(l.name);
  }
  return out;
}

TEST(Layers, TheBaseLayerIsTheLayerBelowTheDrawingLayerUnlessOneIsSet) {
  Session s = sphereSession();
  // One layer: it is both the drawing and the base layer.
  EXPECT_EQ(s.drawingLayer(), "body");
  EXPECT_EQ(s.baseLayer(), "body");
  EXPECT_EQ(s.toolContext().baseLayer, "body");
  s.apply(command("add_layer", {{"layer", "skin"}}));
  s.apply(command("add_layer", {{"layer", "armour"}}));
  // add_layer does not change the drawing layer (the top one when the session began).
  EXPECT_EQ(s.drawingLayer(), "body");
  s.apply(command("set_drawing_layer", {{"layer", "armour"}}));
  EXPECT_EQ(s.drawingLayer(), "armour");
  EXPECT_EQ(s.baseLayer(), "skin");
  EXPECT_EQ(s.toolContext().baseLayer, "skin");
  s.apply(command("set_base_layer", {{"layer", "body"}}));
  EXPECT_EQ(s.baseLayer(), "body");
  EXPECT_EQ(s.explicitBaseLayer(), "body");
  s.apply(command("set_base_layer", nlohmann::json::object()));  // back to the default
  EXPECT_EQ(s.baseLayer(), "skin");
  s.apply(command("set_layer", {{"layer", "skin"}}));  // the old name is an alias
  EXPECT_EQ(s.drawingLayer(), "skin");
  EXPECT_EQ(s.baseLayer(), "body");
  EXPECT_EQ(s.baseLayerFor("armour"), "skin");
  EXPECT_NE(errorOf(s, command("set_base_layer", {{"layer", "nope"}})).find("args.layer"),
            std::string::npos);
  EXPECT_NE(errorOf(s, command("set_drawing_layer", {{"layer", 3}})).find("args.layer"),
            std::string::npos);
}

TEST(Layers, AStrokeGoesToTheDrawingLayerAndALockedLayerRefusesIt) {
  Session s = sphereSession();
  s.apply(command("add_layer", {{"layer", "skin"}}));
  s.apply(command("set_drawing_layer", {{"layer", "skin"}}));
  s.apply(planeStroke());
  EXPECT_EQ(s.document().layer("skin").curves.size(), 1U);
  EXPECT_TRUE(s.document().layer("body").curves.empty());

  s.apply(command("set_layer_locked", {{"layer", "skin"}, {"locked", true}}));
  EXPECT_TRUE(s.document().layer("skin").locked);
  const std::string refused = errorOf(s, planeStroke());
  EXPECT_NE(refused.find("layer 'skin' is locked"), std::string::npos) << refused;
  EXPECT_THROW(s.beginStroke(planeStroke(), kCamera), InputError);
  // Deleting from a locked layer is refused too.
  const std::string del = errorOf(s, command("delete", {{"ids", {"c1"}}}));
  EXPECT_NE(del.find("ids[0]: layer 'skin' is locked"), std::string::npos) << del;
  EXPECT_EQ(s.document().curveCount(), 1U);
  s.document().validate();
  // The lock is undoable.
  s.apply(command("undo", nlohmann::json::object()));
  EXPECT_FALSE(s.document().layer("skin").locked);
  EXPECT_NO_THROW(s.apply(planeStroke()));  // accepted again (it oversketches the curve)
  EXPECT_EQ(s.document().layer("skin").curves[0].strokes.size(), 2U);
  EXPECT_NE(errorOf(s, command("set_layer_locked", {{"layer", "skin"}, {"locked", "yes"}}))
                .find("args.locked: expected true or false"),
            std::string::npos);
}

TEST(Layers, VisibilityAndOrderAreUndoableEdits) {
  Session s = sphereSession();
  s.apply(command("add_layer", {{"layer", "skin"}}));
  s.apply(command("add_layer", {{"layer", "armour"}}));
  s.apply(command("set_drawing_layer", {{"layer", "armour"}}));
  s.apply(planeStroke());
  const document::Document before = s.document();

  s.apply(command("set_layer_visible", {{"layer", "body"}, {"visible", false}}));
  EXPECT_FALSE(s.document().layer("body").visible);
  s.apply(command("move_layer", {{"layer", "armour"}, {"index", 0}}));
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"armour", "body", "skin"}));
  // The base layer follows the order: armour is now the bottom layer.
  EXPECT_EQ(s.baseLayer(), "armour");
  EXPECT_EQ(s.document().layer("armour").curves.size(), 1U);  // its items moved with it
  s.document().validate();
  s.apply(command("move_layer", {{"layer", "body"}, {"index", 2}}));
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"armour", "skin", "body"}));

  s.apply(command("undo", nlohmann::json::object()));
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"armour", "body", "skin"}));
  s.apply(command("undo", nlohmann::json::object()));
  s.apply(command("undo", nlohmann::json::object()));
  EXPECT_EQ(s.document(), before);
  s.apply(command("redo", nlohmann::json::object()));
  EXPECT_FALSE(s.document().layer("body").visible);

  EXPECT_NE(errorOf(s, command("move_layer", {{"layer", "skin"}, {"index", 3}}))
                .find("args.index: expected a layer index from 0 (bottom) to 2, found 3"),
            std::string::npos);
  EXPECT_NE(
      errorOf(s, command("move_layer", {{"layer", "skin"}, {"index", 0.5}})).find("args.index"),
      std::string::npos);
  EXPECT_NE(errorOf(s, command("set_layer_visible", {{"layer", "skin"}})).find("args.visible"),
            std::string::npos);
  EXPECT_NE(
      errorOf(s, command("set_layer_visible", {{"layer", "skin"}, {"visible", true}, {"x", 1}}))
          .find("no argument 'x'"),
      std::string::npos);
}

TEST(Layers, AnUndoneAddLayerSendsStrokesToTheTopLayer) {
  Session s = sphereSession();
  s.apply(command("add_layer", {{"layer", "skin"}}));
  s.apply(command("set_drawing_layer", {{"layer", "skin"}}));
  s.apply(command("set_base_layer", {{"layer", "skin"}}));
  s.apply(command("undo", nlohmann::json::object()));  // takes the layer away
  EXPECT_EQ(s.drawingLayer(), "body");
  EXPECT_EQ(s.baseLayer(), "body");
  s.apply(planeStroke());
  EXPECT_EQ(s.document().layer("body").curves.size(), 1U);
}

TEST(Layers, ReplayGivesTheSameLayersAndTheModelWritesThem) {
  Session s = sphereSession();
  const std::vector<Event> events = {
      command("add_layer", {{"layer", "skin"}}),
      command("set_drawing_layer", {{"layer", "skin"}}),
      planeStroke(),
      command("set_layer_locked", {{"layer", "body"}, {"locked", true}}),
      command("set_layer_visible", {{"layer", "body"}, {"visible", false}}),
      command("set_base_layer", {{"layer", "body"}}),
  };
  s.applyAll(events);
  Session replayed = sphereSession();
  replayed.applyAll(events);
  EXPECT_EQ(replayed.document(), s.document());
  EXPECT_EQ(replayed.drawingLayer(), "skin");
  EXPECT_EQ(replayed.baseLayer(), "body");

  const nlohmann::json model = io::modelToJson(s);
  EXPECT_EQ(model["layers"], (nlohmann::json{"body", "skin"}));
  EXPECT_EQ(model["layer_states"][0],
            (nlohmann::json{{"name", "body"}, {"visible", false}, {"locked", true}}));
  EXPECT_EQ(model["layer_states"][1],
            (nlohmann::json{{"name", "skin"}, {"visible", true}, {"locked", false}}));
  EXPECT_EQ(model["drawing_layer"], "skin");
  EXPECT_EQ(model["base_layer"], "body");
}

}  // namespace
}  // namespace skein::session
