#pragma once
// The session file format (docs/formats.md): {"skein_session": 1, "layers": [...], "events":
// [...]}. One event alone, in the same JSON form, is also a line of the crash journal.

#include "skein/io/text_file.h"
#include "skein/json/json_reader.h"
#include "skein/session/event.h"
#include "skein/session/scene_spec.h"
#include "skein/tools/tool_registry.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace skein::io {

using json::JsonReader;

// A session as read from a file.
struct SessionFile {
  session::SceneSpec scene;
  std::vector<session::Event> events;
  std::filesystem::path baseDir;      // the file's folder: relative mesh paths resolve here
  std::vector<std::string> warnings;  // things read past, e.g. a journal's cut-short last line
  bool fromJournal = false;           // read from a crash journal rather than a session file
};

// Parses a session document; errors name the field ("events[3].points[2]: ..."). Stroke options
// are parsed by their tools in `tools`, so an unknown tool or option is an error here.
SessionFile parseSession(const nlohmann::json& root, const std::filesystem::path& baseDir,
                         const tools::ToolRegistry& tools = *tools::ToolRegistry::builtin());
// Reads and parses a session file or a journal (see journal.h); errors start with the file name.
SessionFile readSessionFile(const std::filesystem::path& path,
                            const tools::ToolRegistry& tools = *tools::ToolRegistry::builtin());

// One event in file form, and back. Commands are written {"type": "command", "name": N,
// "args": {...}}; the older form with the arguments as members is read too.
session::Event eventFromJson(const JsonReader& r,
                             const tools::ToolRegistry& tools = *tools::ToolRegistry::builtin());
// A warning when `r` is an event of an older format that can no longer be applied and is left
// out (a set_layer command that lost its layer name), else nullopt.
std::optional<std::string> legacyEventWarning(const JsonReader& r);
nlohmann::json eventToJson(const session::Event& event);

// A whole session document (scene and events).
nlohmann::json sessionToJson(const session::SceneSpec& scene,
                             const std::vector<session::Event>& events);
// Writes a session file atomically (temporary file, then rename). Throws Error on I/O failure.
void writeSessionFile(const std::filesystem::path& path, const session::SceneSpec& scene,
                      const std::vector<session::Event>& events);

// The scene with relative mesh paths rewritten from `fromDir` to `toDir`, for saving a session
// in another folder.
session::SceneSpec rebaseMeshPaths(const session::SceneSpec& scene,
                                   const std::filesystem::path& fromDir,
                                   const std::filesystem::path& toDir);

}  // namespace skein::io
