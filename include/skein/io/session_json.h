#pragma once
// The session file format (docs/formats.md): {"skein_session": 1, "layers": [...], "events":
// [...]}. One event alone, in the same JSON form, is also a line of the crash journal.

#include "skein/json/json_reader.h"
#include "skein/io/text_file.h"
#include "skein/session/event.h"
#include "skein/session/scene_spec.h"

#include <filesystem>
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

// Parses a session document; errors name the field ("events[3].points[2]: ...").
SessionFile parseSession(const nlohmann::json& root, const std::filesystem::path& baseDir);
// Reads and parses a session file or a journal (see journal.h); errors start with the file name.
SessionFile readSessionFile(const std::filesystem::path& path);

// One event in file form, and back.
session::Event eventFromJson(const JsonReader& r);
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
