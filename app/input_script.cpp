#include "input_script.h"

#include "skein/error.h"
#include "skein/io/session_json.h"

#include <string>

namespace skein::app {
namespace {

constexpr double kFrameMs = 16.0;

MouseButton buttonFrom(const json::JsonReader& r) {
  const std::string name = r.string("button", "left");
  if (name == "left") {
    return MouseButton::Left;
  }
  if (name == "right") {
    return MouseButton::Right;
  }
  if (name == "middle") {
    return MouseButton::Middle;
  }
  r["button"].fail(R"("left", "right" or "middle")");
}

Modifiers modifiersFrom(const json::JsonReader& r) {
  Modifiers m;
  if (!r.has("mods")) {
    return m;
  }
  const json::JsonReader mods = r["mods"];
  for (std::size_t i = 0; i < mods.size(); ++i) {
    const std::string name = mods.at(i).string();
    if (name == "shift") {
      m.shift = true;
    } else if (name == "ctrl") {
      m.ctrl = true;
    } else if (name == "alt") {
      m.alt = true;
    } else if (name == "space") {
      m.space = true;
    } else {
      mods.at(i).fail(R"("shift", "ctrl", "alt" or "space")");
    }
  }
  return m;
}

// An integer member in [minimum, kMaxScriptSteps] (`fallback` when absent).
int boundedSteps(const json::JsonReader& e, const char* key, int fallback, int minimum) {
  const double n = e.has(key) ? e[key].number() : fallback;
  if (n < minimum || n > kMaxScriptSteps) {
    e[key].fail("an integer in [" + std::to_string(minimum) + ", " +
                std::to_string(kMaxScriptSteps) + "]");
  }
  return e.integer(key, fallback);
}

}  // namespace

std::vector<ScriptFrame> readInputScript(const std::filesystem::path& path) {
  const nlohmann::json root = io::parseJsonText(io::readTextFile(path), path.string());
  std::vector<ScriptFrame> frames;
  double time = 0.0;
  auto single = [&frames, &time](InputEvent e) {
    time += kFrameMs;
    e.timeMs = time;
    frames.push_back({e});
  };
  try {
    const json::JsonReader r(root, "");
    if (!r.has("skein_input") || r["skein_input"].integer() != 1) {
      r.fail(R"({"skein_input": 1, "events": [...]})");
    }
    const json::JsonReader events = r["events"];
    for (std::size_t i = 0; i < events.size(); ++i) {
      const json::JsonReader e = events.at(i);
      const std::string type = e["type"].string();
      const std::size_t needed =
          type == "drag"   ? 2 + static_cast<std::size_t>(boundedSteps(e, "steps", 20, 1))
          : type == "wait" ? static_cast<std::size_t>(boundedSteps(e, "frames", 1, 0))
                           : 1;
      if (frames.size() + needed > kMaxScriptFrames) {
        throw InputError(
            e.path() + ": the script would take " + std::to_string(frames.size() + needed) +
            " frames with this event, more than the limit of " + std::to_string(kMaxScriptFrames));
      }
      InputEvent in;
      in.modifiers = modifiersFrom(e);
      in.button = buttonFrom(e);
      if (type == "mouse_down" || type == "mouse_move" || type == "mouse_up") {
        in.kind = type == "mouse_down"   ? InputEvent::Kind::MouseDown
                  : type == "mouse_move" ? InputEvent::Kind::MouseMove
                                         : InputEvent::Kind::MouseUp;
        in.position = {e["x"].number(), e["y"].number()};
        single(in);
      } else if (type == "drag") {
        const Vec2 from = e["from"].vec2();
        const Vec2 to = e["to"].vec2();
        const int steps = boundedSteps(e, "steps", 20, 1);
        in.kind = InputEvent::Kind::MouseDown;
        in.position = from;
        single(in);
        for (int k = 1; k <= steps; ++k) {
          in.kind = InputEvent::Kind::MouseMove;
          const double s = static_cast<double>(k) / steps;
          // A gentle arc, so that a drawn stroke is a curve, not a segment.
          const Vec2 normal(-(to - from).y(), (to - from).x());
          in.position = from + s * (to - from) + 0.15 * std::sin(s * 3.14159265358979) * normal;
          single(in);
        }
        in.kind = InputEvent::Kind::MouseUp;
        single(in);
      } else if (type == "scroll") {
        in.kind = InputEvent::Kind::Scroll;
        in.scroll = e["steps"].number();
        single(in);
      } else if (type == "key") {
        const std::string key = e["key"].string();
        if (key.size() != 1) {
          e["key"].fail("a single character");
        }
        in.kind = InputEvent::Kind::Key;
        in.key = key[0];
        single(in);
      } else if (type == "wait") {
        const int n = boundedSteps(e, "frames", 1, 0);
        for (int k = 0; k < n; ++k) {
          time += kFrameMs;
          frames.emplace_back();
        }
      } else {
        e["type"].fail("mouse_down, mouse_move, mouse_up, drag, scroll, key or wait");
      }
    }
  } catch (const InputError& err) {
    throw withContext(path.string(), err);
  }
  return frames;
}

}  // namespace skein::app
