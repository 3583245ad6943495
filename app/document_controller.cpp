#include "document_controller.h"

#include "skein/error.h"
#include "skein/mesh/mesh_import.h"

#include <algorithm>
#include <array>
#include <cstdio>

namespace skein::app {
namespace {

constexpr std::string_view kJournalSuffix = ".journal.jsonl";

// The document a journal belongs to: "x.json.journal.jsonl" (or a kept ".bak" of it) -> "x.json".
std::filesystem::path documentOfJournal(const std::filesystem::path& journal) {
  std::string name = journal.string();
  if (journal.extension() == ".bak") {
    name = name.substr(0, name.size() - 4);
  }
  if (name.size() > kJournalSuffix.size() &&
      name.compare(name.size() - kJournalSuffix.size(), kJournalSuffix.size(), kJournalSuffix) ==
          0) {
    return name.substr(0, name.size() - kJournalSuffix.size());
  }
  return std::filesystem::path(name).replace_extension(".json");
}

bool isPrefix(const std::vector<session::Event>& a, const std::vector<session::Event>& b) {
  return a.size() <= b.size() && std::equal(a.begin(), a.end(), b.begin());
}

// The first of "<path>.bak", "<path>.1.bak", "<path>.2.bak", ... that does not exist.
std::filesystem::path freeBackupName(const std::filesystem::path& path) {
  std::filesystem::path candidate = path.string() + ".bak";
  for (int n = 1; std::filesystem::exists(candidate); ++n) {
    candidate = path.string() + "." + std::to_string(n) + ".bak";
  }
  return candidate;
}

// An existing journal whose events are neither saved in the document file nor part of what is
// being opened holds work lost in a crash: it is kept under a fresh backup name. Returns a
// message for the user, or "" when there was nothing to keep.
std::string keepUnrecoveredJournal(const std::filesystem::path& journal,
                                   const std::filesystem::path& document,
                                   const std::vector<session::Event>& opened) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(journal, ec)) {
    return "";
  }
  try {
    const std::vector<session::Event> journalled =
        io::parseJournal(io::readTextFile(journal), journal.parent_path()).session.events;
    if (isPrefix(journalled, opened)) {
      return "";
    }
    if (std::filesystem::is_regular_file(document, ec) &&
        isPrefix(journalled, io::readSessionFile(document).events)) {
      return "";
    }
  } catch (const InputError&) {
    // unreadable: keep it for a human to look at
  }
  const std::filesystem::path backup = freeBackupName(journal);
  std::filesystem::rename(journal, backup, ec);
  if (ec) {
    throw Error(journal.string() + ": cannot keep the earlier journal (" + ec.message() + ")");
  }
  return "\nan earlier journal with unsaved work was kept as " + backup.string() +
         " (open it to recover)";
}

// "<stem>.skein.json" beside the mesh, or "<stem>-2.skein.json", ... when that exists: opening
// a mesh starts a new document and must not overwrite an earlier one on save.
std::filesystem::path newDocumentFor(const std::filesystem::path& meshFile) {
  const std::filesystem::path dir = meshFile.parent_path();
  const std::string stem = meshFile.stem().string();
  std::filesystem::path candidate = dir / (stem + ".skein.json");
  for (int n = 2; std::filesystem::exists(candidate); ++n) {
    candidate = dir / (stem + "-" + std::to_string(n) + ".skein.json");
  }
  return candidate;
}

}  // namespace

DocumentController::DocumentController(const std::optional<std::filesystem::path>& file,
                                       const std::filesystem::path& defaultScene,
                                       const std::optional<std::filesystem::path>& journal) {
  io::SessionFile loaded;
  if (file && mesh::isMeshFile(*file)) {
    session::SceneSpec scene;
    scene.layers.push_back({"base",
                            {{std::filesystem::absolute(*file).string(), nlohmann::json::object(),
                              Mat4::Identity()}}});
    loaded.scene = scene;
    documentPath_ = newDocumentFor(*file);
  } else if (file) {
    loaded = io::readSessionFile(*file);
    // Opening a journal recovers its document, which is saved beside it.
    documentPath_ = loaded.fromJournal ? documentOfJournal(*file) : *file;
  } else {
    loaded = io::readSessionFile(defaultScene);
    documentPath_ = std::filesystem::current_path() / "untitled.skein.json";
  }
  const std::string name = file ? file->string() : defaultScene.string();
  try {
    session_ = std::make_unique<session::Session>(loaded.scene, loaded.baseDir);
    session_->applyAll(loaded.events);
  } catch (const InputError& e) {
    throw withContext(name, e);
  }
  // A mesh or the default scene has not been saved yet; a session file is saved as it is.
  savedEventCount_ = file && !mesh::isMeshFile(*file) ? session_->events().size() : 0;
  const std::filesystem::path journalPath =
      journal.value_or(std::filesystem::path(documentPath_.string() + std::string(kJournalSuffix)));
  std::string kept;
  if (!file || std::filesystem::absolute(*file) != std::filesystem::absolute(journalPath)) {
    kept = keepUnrecoveredJournal(journalPath, documentPath_, session_->events());
  }
  // The journal is replayable on its own: its relative mesh paths start from its own folder.
  journal_ = std::make_unique<io::JournalWriter>(
      journalPath,
      io::rebaseMeshPaths(session_->scene(), session_->baseDir(),
                          std::filesystem::absolute(journalPath).parent_path()),
      session_->events());
  status_ = "opened " + name + kept;
  for (const std::string& w : loaded.warnings) {
    status_ += "\nwarning: " + w;
  }
  for (const std::string& w : session_->warnings()) {
    status_ += "\nwarning: " + w;
  }
}

bool DocumentController::beginStroke(const session::StrokeEvent& header,
                                     const view::Camera& camera,
                                     std::unique_ptr<session::LiveStroke>& live) {
  try {
    live = session_->beginStroke(header, camera);
  } catch (const InputError& e) {
    status_ = e.what();
    return false;
  }
  return true;
}

bool DocumentController::submit(const session::Event& event, session::LiveStroke* live) {
  try {
    session_->apply(event, live);
  } catch (const InputError& e) {
    status_ = e.what();
    return false;
  } catch (const std::exception& e) {  // a bug, not the user's input: report it, keep running
    status_ = std::string("internal error (please report): ") + e.what();
    return false;
  }
  try {
    journal_->append(event);
  } catch (const Error& e) {
    status_ = std::string("warning: the event was applied but not journalled: ") + e.what();
    return true;
  }
  if (std::holds_alternative<session::StrokeEvent>(event)) {
    const auto& t = session_->timings().back();
    std::array<char, 96> text{};
    std::snprintf(text.data(), text.size(), "stroke applied in %.2f ms", t.wallMs);
    status_ = text.data();
  }
  return true;
}

bool DocumentController::save() {
  try {
    const session::SceneSpec scene =
        io::rebaseMeshPaths(session_->scene(), session_->baseDir(), documentPath_.parent_path());
    io::writeSessionFile(documentPath_, scene, session_->events());
  } catch (const Error& e) {
    status_ = std::string("save failed: ") + e.what();
    return false;
  }
  savedEventCount_ = session_->events().size();
  status_ = "saved " + documentPath_.string();
  return true;
}

bool DocumentController::saveAs(const std::filesystem::path& path) {
  const std::filesystem::path previous = documentPath_;
  documentPath_ = path;
  if (!save()) {
    documentPath_ = previous;
    return false;
  }
  return true;
}

std::filesystem::path findDefaultScene(const char* argv0) {
  std::vector<std::filesystem::path> candidates;
  if (argv0 != nullptr) {
    std::error_code ec;
    const auto exe = std::filesystem::canonical(argv0, ec);
    if (!ec) {
      candidates.push_back(exe.parent_path().parent_path() / "share/skein/scenes/default.json");
    }
  }
  candidates.emplace_back(std::filesystem::path(SKEIN_DATA_DIR) / "scenes/default.json");
  for (const auto& c : candidates) {
    if (std::filesystem::is_regular_file(c)) {
      return c;
    }
  }
  throw InputError("default scene not found; looked in " + candidates.front().string());
}

}  // namespace skein::app
