#pragma once
// Synthetic input for tests and demos, fed through the same InputController as real input:
// {"skein_input": 1, "events": [
//   {"type": "drag", "button": "left", "from": [x, y], "to": [x, y], "steps": 20, "mods": []},
//   {"type": "mouse_down" | "mouse_move" | "mouse_up", "x": .., "y": .., "button": "left"},
//   {"type": "scroll", "steps": 1}, {"type": "key", "key": "z", "mods": ["ctrl"]},
//   {"type": "wait", "frames": 3}]}
// Positions are viewport pixels. Each event takes one frame and 16 ms of synthetic time.

#include "input_event.h"

#include <cstddef>
#include <filesystem>
#include <vector>

namespace skein::app {

// One frame's worth of script: input events (possibly none, for a wait).
using ScriptFrame = std::vector<InputEvent>;

// The most frames one `wait` may take and the most moves one `drag` may have.
constexpr int kMaxScriptSteps = 100'000;
// The most frames a whole script may take (about 4.4 hours at 16 ms a frame).
constexpr std::size_t kMaxScriptFrames = 1'000'000;

// Reads an input script; throws InputError naming the file and field, also when a wait or drag
// exceeds kMaxScriptSteps or the script would take more than kMaxScriptFrames frames.
std::vector<ScriptFrame> readInputScript(const std::filesystem::path& path);

}  // namespace skein::app
