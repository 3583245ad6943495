#include "skein/io/journal.h"

#include "skein/error.h"
#include "skein/io/text_file.h"

#include <sstream>

namespace skein::io {

JournalWriter::JournalWriter(std::filesystem::path path, const session::SceneSpec& scene,
                             const std::vector<session::Event>& events)
    : path_(std::move(path)) {
  // Written whole, then renamed into place: the journal being replaced (possibly the file the
  // events were just read from) is never left half-written.
  nlohmann::json header = sessionToJson(scene, {});
  header.erase("skein_session");
  header.erase("events");
  header["skein_journal"] = 1;
  std::string text = header.dump() + "\n";
  for (const session::Event& e : events) {
    text += eventToJson(e).dump() + "\n";
  }
  writeTextFileAtomically(path_, text);
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) {
    throw Error(path_.string() + ": cannot open the journal for appending");
  }
}

void JournalWriter::append(const session::Event& event) {
  if (!out_) {  // a write failed before (a full disk?): try again on a fresh stream
    out_.close();
    out_.clear();
    out_.open(path_, std::ios::binary | std::ios::app);
  }
  out_ << eventToJson(event).dump() << '\n';
  out_.flush();
  if (!out_) {
    throw Error(path_.string() + ": cannot append to the journal");
  }
}

bool looksLikeJournal(const std::string& text) {
  // By structure: a journal's first line is a whole JSON object with a top-level
  // "skein_journal" member; a session's first line is a part of one (a multi-line file) or an
  // object without it (a one-line session may still name a layer "skein_journal").
  const std::string first = text.substr(0, text.find('\n'));
  if (first.find("\"skein_journal\"") == std::string::npos) {
    return false;  // the common case, without parsing
  }
  try {
    const nlohmann::json header = parseJsonText(first, "journal header");
    return header.is_object() && header.contains("skein_journal");
  } catch (const InputError&) {
    return false;  // not a whole JSON line: read as a session (whose errors then say why)
  }
}

JournalContents parseJournal(const std::string& text, const std::filesystem::path& baseDir,
                             const tools::ToolRegistry& tools) {
  // Non-empty lines with their 1-based line numbers in the file.
  std::vector<std::pair<std::size_t, std::string>> lines;
  std::istringstream in(text);
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty()) {
      lines.emplace_back(number, line);
    }
  }
  if (lines.empty()) {
    throw InputError("journal: empty; expected a {\"skein_journal\": 1, ...} header line");
  }
  const std::string headerName = "journal line " + std::to_string(lines[0].first);
  const nlohmann::json header = parseJsonText(lines[0].second, headerName);
  const JsonReader h(header, headerName);
  if (!h.has("skein_journal") || h["skein_journal"].integer() != 1) {
    h.fail("a {\"skein_journal\": 1, ...} header");
  }
  nlohmann::json session = header;
  session.erase("skein_journal");
  session["skein_session"] = 1;
  JournalContents contents;
  contents.session = parseSession(session, baseDir, tools);
  const bool endsWithNewline = !text.empty() && text.back() == '\n';
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string name = "journal line " + std::to_string(lines[i].first);
    const bool last = i + 1 == lines.size();
    try {
      const nlohmann::json event = parseJsonText(lines[i].second, name);
      const JsonReader r(event, name);
      if (std::optional<std::string> w = legacyEventWarning(r)) {
        contents.session.warnings.push_back(*w);
        continue;
      }
      contents.session.events.push_back(eventFromJson(r, tools));
    } catch (const InputError& e) {
      if (last && !endsWithNewline) {
        contents.droppedTail = true;  // cut short by a crash while writing
        contents.session.warnings.push_back(
            name + " was cut short (a crash while writing?) and was left out");
        break;
      }
      // Damage in the middle: the events before it are the work to recover; the rest is kept in
      // the file for inspection, not guessed at.
      contents.damagedLine = lines[i].first;
      contents.skippedLines = lines.size() - i;
      contents.session.warnings.push_back(name + " is damaged (" + e.what() + "): the " +
                                          std::to_string(contents.session.events.size()) +
                                          " events before it were recovered; " + "it and the " +
                                          std::to_string(contents.skippedLines - 1) +
                                          " lines after it were skipped (they stay in the file)");
      break;
    }
  }
  return contents;
}

}  // namespace skein::io
