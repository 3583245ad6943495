#pragma once
// The scene the shell tool's session tests draw over: the unit sphere on layer "base", seen from
// 6 units away, and the events that put the camera there and make "shell" the drawing layer.

#include "skein/document/document.h"
#include "skein/session/event.h"
#include "skein/session/scene_spec.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <vector>

namespace skein::tools::shell::testing {

// Its silhouette is a circle of about 111 px around the centre of the 640 x 480 view.
inline const view::Camera kCamera =
    view::Camera::lookAt({0, 0, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
inline const Vec2 kCentre(320, 240);

// A curve of tool "test" through the given points (for hand-built documents).
inline document::Curve curveThrough(const document::Id& id, const Polyline3& points) {
  document::Curve c;
  c.id = id;
  c.points = points;
  c.tool = "test";
  return c;
}

inline session::SceneSpec sphereScene() {
  session::SceneSpec scene;
  scene.layers.push_back(
      {"base", {{"builtin:sphere", {{"radius", 1.0}, {"resolution", 64}}, Mat4::Identity()}}});
  return scene;
}

// The camera, then a new layer "shell" as the drawing layer (the sphere's layer is the base).
inline std::vector<session::Event> setup() {
  return {session::CameraEvent{kCamera}, session::CommandEvent{"add_layer", {{"layer", "shell"}}},
          session::CommandEvent{"set_drawing_layer", {{"layer", "shell"}}}};
}

}  // namespace skein::tools::shell::testing
