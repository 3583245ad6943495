#pragma once
// The crash journal: JSON lines, written as events happen. The first line is a header
// {"skein_journal": 1, "layers": [...]} with the scene; every further line is one event in
// session-file form. A journal is replayable like a session file (readSessionFile accepts it).

#include "skein/io/session_json.h"

#include <filesystem>
#include <fstream>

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

// True when the text starts with a journal header line.
bool looksLikeJournal(const std::string& text);

// Parses journal text. A last line that is cut short (a crash mid-write) is dropped and
// reported in droppedTail; a bad line elsewhere is an InputError naming its line number.
struct JournalContents {
  SessionFile session;
  bool droppedTail = false;
};
JournalContents parseJournal(const std::string& text, const std::filesystem::path& baseDir,
                             const tools::ToolRegistry& tools = *tools::ToolRegistry::builtin());

}  // namespace skein::io
