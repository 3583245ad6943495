#include "skein/io/session_json.h"

#include "skein/error.h"
#include "skein/io/camera_json.h"
#include "skein/io/journal.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace skein::io {
namespace {

session::MeshSpec meshFromJson(const JsonReader& r) {
  r.requireObject();
  session::MeshSpec spec;
  spec.source = r["source"].string();
  if (r.has("transform")) {
    spec.transform = r["transform"].matrix4();
  }
  for (const auto& [key, value] : r.value().items()) {
    if (key != "source" && key != "transform") {
      spec.params[key] = value;
    }
  }
  return spec;
}

nlohmann::json meshToJson(const session::MeshSpec& spec) {
  nlohmann::json j = spec.params;
  j["source"] = spec.source;
  if (spec.transform != Mat4::Identity()) {
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) {
      rows.push_back(
          {spec.transform(r, 0), spec.transform(r, 1), spec.transform(r, 2), spec.transform(r, 3)});
    }
    j["transform"] = rows;
  }
  return j;
}

document::StrokePoint pointFromJson(const JsonReader& r) {
  const std::size_t n = r.value().is_array() ? r.value().size() : 0;
  if (n != 2 && n != 4 && n != 6) {
    r.fail("[x, y], [x, y, t_ms, pressure] or [x, y, t_ms, pressure, tilt_x, tilt_y]");
  }
  document::StrokePoint p;
  p.position = {r.at(0).number(), r.at(1).number()};
  if (n >= 4) {
    p.timeMs = r.at(2).number();
    p.pressure = r.at(3).number();
  }
  if (n == 6) {
    p.tilt = {r.at(4).number(), r.at(5).number()};
  }
  return p;
}

session::StrokeEvent strokeFromJson(const JsonReader& r, const tools::ToolRegistry& tools) {
  session::StrokeEvent e;
  e.tool = r["tool"].string();
  e.layer = r.string("layer", "");
  e.toolVersion = r.integer("tool_version", 0);
  if (e.toolVersion < 0) {
    r["tool_version"].fail("a positive version");
  }
  const JsonReader points = r["points"];
  for (std::size_t i = 0; i < points.size(); ++i) {
    e.stroke.points.push_back(pointFromJson(points.at(i)));
  }
  if (r.has("modifiers")) {
    const JsonReader mods = r["modifiers"];
    for (std::size_t i = 0; i < mods.size(); ++i) {
      e.stroke.modifiers.push_back(mods.at(i).string());
    }
  }
  const std::vector<std::string>& reserved = tools::reservedStrokeKeys();
  for (const auto& [key, value] : r.value().items()) {
    if (std::find(reserved.begin(), reserved.end(), key) == reserved.end()) {
      e.options[key] = value;
    }
  }
  const tools::Tool* tool = nullptr;
  try {
    tool = &tools.get(e.tool);
  } catch (const InputError& err) {
    throw withContext(r["tool"].path(), err);
  }
  // Check the stroke here, so that the error names the event's field rather than the tool's.
  try {
    e.stroke.validate(tool->minStrokePositions());
  } catch (const InputError& err) {
    throw withContext(r.path() + ".points", err);
  }
  // Parse the options once, here, so that an unknown or bad option is an error naming the field.
  try {
    e.parsed = tools::parseToolOptions(*tool, e.options);
  } catch (const InputError& err) {
    throw withContext(r.path(), err);
  }
  return e;
}

}  // namespace

namespace {
// An event, without its optional "at_ms".
session::Event eventWithoutTimeFromJson(const JsonReader& r, const tools::ToolRegistry& tools);
}  // namespace

std::optional<std::string> legacyEventWarning(const JsonReader& r) {
  // Before command arguments were nested under "args", set_layer's layer name was written as
  // "name" and overwritten by the command name: such an event no longer says which layer.
  // Read without throwing: a "type" or "name" that is not a string is reported by the event's
  // own parser, naming the field.
  const auto stringAt = [&r](const char* key) {
    const auto it = r.value().find(key);
    return it != r.value().end() && it->is_string() ? it->get<std::string>() : std::string();
  };
  if (r.value().is_object() && stringAt("type") == "command" && stringAt("name") == "set_layer" &&
      !r.has("args") && !r.has("layer")) {
    return r.path() +
           ": a set_layer command written by an older Skein lost its layer name; it "
           "was left out (strokes after it go to the layer active before it)";
  }
  return std::nullopt;
}

session::Event eventFromJson(const JsonReader& r, const tools::ToolRegistry& tools) {
  session::Event e = eventWithoutTimeFromJson(r, tools);
  if (r.has("at_ms")) {
    const double at = r["at_ms"].number();
    if (at < 0) {
      r["at_ms"].fail("milliseconds since the session started (>= 0)");
    }
    std::visit([at](auto& x) { x.atMs = at; }, e);
  }
  return e;
}

namespace {

session::Event eventWithoutTimeFromJson(const JsonReader& r, const tools::ToolRegistry& tools) {
  r.requireObject();
  const JsonReader typeField = r["type"];
  const std::string type = typeField.string();
  if (type == "camera") {
    r.requireKnownKeys({"type", "eye", "target", "up", "fov_y_deg", "ortho_height", "near", "far",
                        "viewport", "projection", "at_ms"},
                       "a camera event", "member");
    return session::CameraEvent{cameraFromJson(r)};
  }
  if (type == "stroke") {
    return strokeFromJson(r, tools);
  }
  if (type == "command") {
    session::CommandEvent c;
    c.name = r["name"].string();
    if (r.has("args")) {
      r.requireKnownKeys({"type", "name", "args", "at_ms"}, "a command event", "member");
      r["args"].requireObject();
      c.args = r["args"].value();
    } else {
      // The older form: arguments as members of the event.
      for (const auto& [key, value] : r.value().items()) {
        if (key != "type" && key != "name" && key != "at_ms") {
          c.args[key] = value;
        }
      }
    }
    return c;
  }
  typeField.fail(R"("camera", "stroke" or "command")");
}

}  // namespace

nlohmann::json eventToJson(const session::Event& event) {
  return std::visit(
      [](const auto& e) -> nlohmann::json {
        using T = std::decay_t<decltype(e)>;
        nlohmann::json j;
        if constexpr (std::is_same_v<T, session::CameraEvent>) {
          j = cameraToJson(e.camera);
          j["type"] = "camera";
        } else if constexpr (std::is_same_v<T, session::StrokeEvent>) {
          j = e.options;
          j["type"] = "stroke";
          j["tool"] = e.tool;
          if (!e.layer.empty()) {
            j["layer"] = e.layer;
          }
          nlohmann::json points = nlohmann::json::array();
          for (const document::StrokePoint& p : e.stroke.points) {
            // The tilt only when the pen reported one (files without it stay as they were).
            points.push_back(
                p.tilt == Vec2::Zero()
                    ? nlohmann::json{p.position.x(), p.position.y(), p.timeMs, p.pressure}
                    : nlohmann::json{p.position.x(), p.position.y(), p.timeMs, p.pressure,
                                     p.tilt.x(), p.tilt.y()});
          }
          j["points"] = std::move(points);
          j["modifiers"] = e.stroke.modifiers;
          if (e.toolVersion != 0) {
            j["tool_version"] = e.toolVersion;
          }
        } else {
          j["type"] = "command";
          j["name"] = e.name;
          if (!e.args.empty()) {
            j["args"] = e.args;
          }
        }
        if (e.atMs) {
          j["at_ms"] = *e.atMs;
        }
        return j;
      },
      event);
}

SessionFile parseSession(const nlohmann::json& root, const std::filesystem::path& baseDir,
                         const tools::ToolRegistry& tools) {
  const JsonReader r(root, "");
  r.requireObject();
  if (!r.has("skein_session")) {
    throw InputError("skein_session: missing; expected {\"skein_session\": 1, ...}");
  }
  if (r["skein_session"].integer() != 1) {
    r["skein_session"].fail("format version 1");
  }
  SessionFile file;
  file.baseDir = baseDir;
  if (r.has("layers")) {
    const JsonReader layers = r["layers"];
    for (std::size_t i = 0; i < layers.size(); ++i) {
      const JsonReader l = layers.at(i);
      session::LayerSpec spec;
      spec.name = l["name"].string();
      if (l.has("meshes")) {
        const JsonReader meshes = l["meshes"];
        for (std::size_t m = 0; m < meshes.size(); ++m) {
          spec.meshes.push_back(meshFromJson(meshes.at(m)));
        }
      }
      file.scene.layers.push_back(std::move(spec));
    }
  }
  if (r.has("events")) {
    const JsonReader events = r["events"];
    for (std::size_t i = 0; i < events.size(); ++i) {
      if (std::optional<std::string> w = legacyEventWarning(events.at(i))) {
        file.warnings.push_back(*w);
        continue;
      }
      file.events.push_back(eventFromJson(events.at(i), tools));
    }
  }
  return file;
}

SessionFile readSessionFile(const std::filesystem::path& path, const tools::ToolRegistry& tools) {
  const std::string text = readTextFile(path);
  if (looksLikeJournal(text)) {
    try {
      SessionFile file = parseJournal(text, path.parent_path(), tools).session;
      file.fromJournal = true;
      return file;
    } catch (const InputError& e) {
      throw withContext(path.string(), e);
    }
  }
  const nlohmann::json root = parseJsonText(text, path.string());
  try {
    return parseSession(root, path.parent_path(), tools);
  } catch (const InputError& e) {
    throw withContext(path.string(), e);
  }
}

nlohmann::json sessionToJson(const session::SceneSpec& scene,
                             const std::vector<session::Event>& events) {
  nlohmann::json j;
  j["skein_session"] = 1;
  nlohmann::json layers = nlohmann::json::array();
  for (const session::LayerSpec& l : scene.layers) {
    nlohmann::json meshes = nlohmann::json::array();
    for (const session::MeshSpec& m : l.meshes) {
      meshes.push_back(meshToJson(m));
    }
    layers.push_back({{"name", l.name}, {"meshes", meshes}});
  }
  j["layers"] = layers;
  nlohmann::json list = nlohmann::json::array();
  for (const session::Event& e : events) {
    list.push_back(eventToJson(e));
  }
  j["events"] = list;
  return j;
}

session::SceneSpec rebaseMeshPaths(const session::SceneSpec& scene,
                                   const std::filesystem::path& fromDir,
                                   const std::filesystem::path& toDir) {
  session::SceneSpec out = scene;
  for (session::LayerSpec& layer : out.layers) {
    for (session::MeshSpec& mesh : layer.meshes) {
      const std::filesystem::path source(mesh.source);
      if (mesh.source.rfind("builtin:", 0) == 0 || source.is_absolute()) {
        continue;
      }
      const std::filesystem::path absolute =
          std::filesystem::absolute(fromDir / source).lexically_normal();
      mesh.source = absolute.lexically_relative(std::filesystem::absolute(toDir)).generic_string();
    }
  }
  return out;
}

void writeSessionFile(const std::filesystem::path& path, const session::SceneSpec& scene,
                      const std::vector<session::Event>& events) {
  writeTextFileAtomically(path, sessionToJson(scene, events).dump(1) + "\n");
}

}  // namespace skein::io
