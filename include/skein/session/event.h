#pragma once
// The events a document is made from. Applying the same events to the same scene gives the same
// document, bit for bit.

#include "skein/document/stroke.h"
#include "skein/tools/tool_options.h"
#include "skein/view/camera.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <variant>

namespace skein::session {

// Every event may say when it happened: milliseconds since the session started, never
// decreasing from one event to the next. An event without a time counts as long after the one
// before it (so sessions written without times behave as if every pause were long).

// The view changed (navigation); not undoable.
struct CameraEvent {
  view::Camera camera;
  std::optional<double> atMs;  // when it happened (see above)

  bool operator==(const CameraEvent&) const = default;
};

// A finished stroke for a tool, drawn in the current camera.
struct StrokeEvent {
  std::string tool;                                   // a name in the tool registry
  nlohmann::json options = nlohmann::json::object();  // the tool's options, as written
  std::string layer;                                  // target layer; "" = the active layer
  document::Stroke stroke;
  int toolVersion = 0;         // the tool's version when the stroke was drawn; 0 = not recorded
  std::optional<double> atMs;  // when the stroke began (its samples' times count from there)
  // `options` parsed by the tool (tools::parseToolOptions) when the event was read; the session
  // parses them when this is null. Derived from `options`, so not part of equality.
  tools::OptionsPtr parsed;

  bool operator==(const StrokeEvent& o) const {
    return tool == o.tool && options == o.options && layer == o.layer && stroke == o.stroke &&
           toolVersion == o.toolVersion && atMs == o.atMs;
  }
};

// A command: the session's own (undo, redo, delete {"ids"}, set_drawing_layer {"layer"} (alias
// set_layer), set_base_layer {"layer"?}, add_layer {"layer"}, move_layer {"layer", "index"},
// set_layer_visible {"layer", "visible"}, set_layer_locked {"layer", "locked"}) or one a tool
// defines; `args` are its arguments by name.
struct CommandEvent {
  std::string name;
  nlohmann::json args = nlohmann::json::object();
  std::optional<double> atMs;  // when it happened, see above

  bool operator==(const CommandEvent&) const = default;
};

using Event = std::variant<CameraEvent, StrokeEvent, CommandEvent>;

// The time of any event, if it has one.
inline std::optional<double> eventTime(const Event& e) {
  return std::visit([](const auto& x) { return x.atMs; }, e);
}

}  // namespace skein::session
