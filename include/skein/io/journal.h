#pragma once
// The crash journal: JSON lines, written as events happen. The first line is a header
// {"skein_journal": 1, "layers": [...]} with the scene; every further line is one event in
// session-file form. A journal is replayable like a session file (readSessionFile accepts it).

#include "skein/io/session_json.h"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>

namespace skein::io {

class JournalWriter {
 public:
  // Creates (truncates) the journal and writes the header and the given events.
  // Throws Error naming the file when it cannot be written.
  JournalWriter(std::filesystem::path path, const session::SceneSpec& scene,
                const std::vector<session::Event>& events = {});

  // Appends one event and flushes it to the file.
  void append(const session::Event& event);

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

// True when the text starts with a journal header line: a whole JSON object with a top-level
// "skein_journal" member (not merely a line that mentions it).
bool looksLikeJournal(const std::string& text);

// Parses journal text. A last line that is cut short (a crash mid-write) is dropped and
// reported in droppedTail; a bad line elsewhere is an InputError naming its line number.
// What a journal holds: its session, with every event before the first damaged line. A last line
// cut short (a crash while writing) is left out (droppedTail); a damaged line elsewhere (not
// JSON, not an event, a NUL, a second header) ends the events read: it and the lines after it
// are skipped and stay in the file, and a warning names the line and what was skipped.
struct JournalContents {
  SessionFile session;
  bool droppedTail = false;
  std::optional<std::size_t> damagedLine;  // the file's 1-based line number of the damage
  std::size_t skippedLines = 0;            // the non-empty lines from it to the end
};
JournalContents parseJournal(const std::string& text, const std::filesystem::path& baseDir,
                             const tools::ToolRegistry& tools = *tools::ToolRegistry::builtin());

}  // namespace skein::io
