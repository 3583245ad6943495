#include "document_controller.h"

#include "skein/error.h"
#include "skein/mesh/mesh_import.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <future>

namespace skein::app {
namespace {

constexpr std::string_view kJournalSuffix = ".journal.jsonl";
constexpr std::size_t kNeverSaved = static_cast<std::size_t>(-1);  // dirty whatever the events

bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// `path` made absolute and normal, once; throws Error with the OS reason when it cannot be (the
// current folder was removed, say).
std::filesystem::path absolutePath(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path out = std::filesystem::absolute(path, ec);
  if (ec || out.empty()) {
    throw Error(path.string() + ": cannot make the path absolute (" + ec.message() + ")");
  }
  return out.lexically_normal();
}

// The same file, however spelled (symbolic links, "..").
bool samePath(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) {
    return true;
  }
  std::error_code ecb;
  const auto ca = std::filesystem::weakly_canonical(a, ec);
  const auto cb = std::filesystem::weakly_canonical(b, ecb);
  return ec || ecb ? a.lexically_normal() == b.lexically_normal() : ca == cb;
}

// The document a journal belongs to: "x.json.journal.jsonl", or a kept backup of it
// ("x.json.journal.jsonl.bak", "x.json.journal.jsonl.3.bak"), -> "x.json". A journal named
// otherwise ("y.jsonl") belongs to no document: `belongs` is then false and the name is "y.json".
std::filesystem::path documentOfJournal(const std::filesystem::path& journal, bool& belongs) {
  belongs = true;
  std::string name = journal.string();
  if (endsWith(name, ".bak")) {
    name.resize(name.size() - 4);
    const std::size_t dot = name.find_last_of('.');
    if (dot != std::string::npos && dot + 1 < name.size() &&
        std::all_of(name.begin() + static_cast<std::ptrdiff_t>(dot) + 1, name.end(),
                    [](unsigned char c) { return std::isdigit(c) != 0; })) {
      name.resize(dot);
    }
  }
  if (endsWith(name, kJournalSuffix)) {
    return name.substr(0, name.size() - kJournalSuffix.size());
  }
  belongs = false;
  return std::filesystem::path(name).replace_extension(".json");
}

// The length of the common prefix of two event lists.
std::size_t commonPrefix(const std::vector<session::Event>& a,
                         const std::vector<session::Event>& b) {
  return static_cast<std::size_t>(
      std::mismatch(a.begin(),
                    a.begin() + static_cast<std::ptrdiff_t>(std::min(a.size(), b.size())),
                    b.begin())
          .first -
      a.begin());
}

// The first of "<path>.bak", "<path>.1.bak", "<path>.2.bak", ... that does not exist.
std::filesystem::path freeBackupName(const std::filesystem::path& path) {
  std::filesystem::path candidate = path.string() + ".bak";
  for (int n = 1; std::filesystem::exists(candidate); ++n) {
    candidate = path.string() + "." + std::to_string(n) + ".bak";
  }
  return candidate;
}

// Moves `journal` to a fresh backup name; throws Error with the reason when it cannot.
std::filesystem::path moveToBackup(const std::filesystem::path& journal) {
  const std::filesystem::path backup = freeBackupName(journal);
  std::error_code ec;
  std::filesystem::rename(journal, backup, ec);
  if (ec) {
    throw Error(journal.string() + ": cannot keep the earlier journal (" + ec.message() + ")");
  }
  return backup;
}

std::string localTime(const std::filesystem::path& file) {
  std::error_code ec;
  const auto written = std::filesystem::last_write_time(file, ec);
  if (ec) {
    return "an unknown time";
  }
  const std::time_t t =
      std::chrono::system_clock::to_time_t(std::chrono::file_clock::to_sys(written));
  std::tm local{};
  localtime_r(&t, &local);
  std::array<char, 32> text{};
  std::strftime(text.data(), text.size(), "%Y-%m-%d %H:%M", &local);
  return text.data();
}

// An existing journal whose events are neither saved in the document file nor part of what is
// being opened holds work lost in a crash: it is moved to a fresh backup name, and described.
// Returns nothing when there was nothing to keep.
std::optional<PendingRecovery> keepUnrecoveredJournal(const std::filesystem::path& journal,
                                                      const std::filesystem::path& document,
                                                      const std::vector<session::Event>& opened) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(journal, ec)) {
    return std::nullopt;
  }
  PendingRecovery found;
  found.modified = localTime(journal);
  try {
    const std::vector<session::Event> journalled =
        io::parseJournal(io::readTextFile(journal), journal.parent_path()).session.events;
    found.journalled = journalled.size();
    std::size_t saved = commonPrefix(journalled, opened);
    if (saved == journalled.size()) {
      return std::nullopt;
    }
    if (std::filesystem::is_regular_file(document, ec)) {
      saved = std::max(saved, commonPrefix(journalled, io::readSessionFile(document).events));
      if (saved == journalled.size()) {
        return std::nullopt;
      }
    }
    found.unsaved = journalled.size() - saved;
  } catch (const InputError& e) {
    found.problem = e.what();  // unreadable: keep it for a human to look at
  }
  found.backup = moveToBackup(journal);
  return found;
}

// "<dir>/<stem>.skein.json", or "<dir>/<stem>-2.skein.json", ... when that exists: a new
// document must not overwrite an earlier one on save.
std::filesystem::path freeDocumentName(const std::filesystem::path& dir, const std::string& stem) {
  std::filesystem::path candidate = dir / (stem + ".skein.json");
  for (int n = 2; std::filesystem::exists(candidate); ++n) {
    candidate = dir / (stem + "-" + std::to_string(n) + ".skein.json");
  }
  return candidate;
}

std::filesystem::path journalBeside(const std::filesystem::path& document) {
  return document.string() + std::string(kJournalSuffix);
}

// What the app's progress bar says while `event` is applied.
std::string workMessage(const session::Event& event) {
  if (const auto* stroke = std::get_if<session::StrokeEvent>(&event)) {
    return "Applying the " + stroke->tool + " stroke";
  }
  if (const auto* command = std::get_if<session::CommandEvent>(&event)) {
    return "Applying " + command->name;
  }
  return "Moving the camera";
}

// The name of a scene mesh for a message: "dragon871k" for "meshes/dragon871k.ply", "sphere" for
// "builtin:sphere".
std::string meshName(const std::string& source) {
  if (source.starts_with("builtin:")) {
    return source.substr(8);
  }
  return std::filesystem::path(source).stem().string();
}

// The progress of work named `message`: that of the slowest distance field still being built
// when there is one (the work may be waiting for it), else the message with no fraction.
DocumentController::WorkProgress workProgress(
    const std::string& message, const std::vector<cache::DerivedCache::FieldBuild>& builds) {
  DocumentController::WorkProgress out{message, std::nullopt, 0.0};
  for (const cache::DerivedCache::FieldBuild& b : builds) {
    const double f = b.progress->fraction();
    if (f < 1.0 && !b.progress->cancelled() && (!out.fraction || f < *out.fraction)) {
      out.message = "Building the distance field of " + meshName(b.source);
      out.fraction = f;
    }
  }
  return out;
}

}  // namespace

DocumentController::DocumentController(const std::optional<std::filesystem::path>& fileArg,
                                       const std::filesystem::path& defaultScene,
                                       const std::optional<std::filesystem::path>& journal,
                                       Progress* progress) {
  std::optional<std::filesystem::path> file;
  if (fileArg) {
    file = absolutePath(*fileArg);
  }
  io::SessionFile loaded;
  if (file && mesh::isMeshFile(*file)) {
    // A new document beside the mesh, which it names relative to itself.
    documentPath_ = freeDocumentName(file->parent_path(), file->stem().string());
    session::SceneSpec scene;
    scene.layers.push_back(
        {"base",
         {{file->lexically_relative(documentPath_.parent_path()).generic_string(),
           nlohmann::json::object(), Mat4::Identity()}}});
    loaded.scene = scene;
    loaded.baseDir = documentPath_.parent_path();
    autoStem_ = file->stem().string();
  } else if (file) {
    loaded = io::readSessionFile(*file);
    // Opening a journal recovers its document, which is saved beside it.
    // It is the document's own file, unless the journal was named otherwise.
    bool belongs = true;
    documentPath_ = loaded.fromJournal ? documentOfJournal(*file, belongs) : *file;
    if (belongs) {
      owned_.push_back(documentPath_);
    }
  } else {
    loaded = io::readSessionFile(absolutePath(defaultScene));
    autoStem_ = "untitled";
    documentPath_ = freeDocumentName(absolutePath(std::filesystem::current_path()), autoStem_);
  }
  const std::string name = file ? file->string() : defaultScene.string();
  try {
    // The meshes the most of it; the events after them (a long session replays for a while).
    const ProgressSpan opening{progress, 0.0, 1.0};
    session_ = std::make_unique<session::Session>(
        loaded.scene, loaded.baseDir, tools::ToolRegistry::builtin(), opening.part(0.0, 0.9));
    session_->applyAll(loaded.events);
    opening.set(1.0);
  } catch (const InputError& e) {
    throw withContext(name, e);
  }
  openedEventCount_ = session_->events().size();
  // A session file is saved as it is; a mesh or the default scene has nothing to save yet; a
  // journal holds work that is not saved.
  if (!autoStem_.empty()) {
    savedEventCount_ = 0;
  } else {
    savedEventCount_ = loaded.fromJournal ? kNeverSaved : session_->events().size();
  }
  explicitJournal_ = journal.has_value();
  const std::filesystem::path journalPath =
      journal ? absolutePath(*journal) : journalBeside(documentPath_);
  if (!file || !samePath(*file, journalPath)) {
    recovery_ = keepUnrecoveredJournal(journalPath, documentPath_, session_->events());
  }
  // The journal is replayable on its own: its relative mesh paths start from its own folder.
  journal_ = std::make_unique<io::JournalWriter>(
      journalPath,
      io::rebaseMeshPaths(session_->scene(), session_->baseDir(), journalPath.parent_path()),
      session_->events());
  status_ = "opened " + name;
  if (recovery_) {
    status_ += "\nan earlier journal with unsaved work was kept as " + recovery_->backup.string();
  }
  for (const std::string& w : loaded.warnings) {
    status_ += "\nwarning: " + w;
  }
  for (const std::string& w : session_->warnings()) {
    status_ += "\nwarning: " + w;
  }
  // The shell and skip tools read the scene meshes' distance fields: built from now on, off the
  // drawing thread, not at their first stroke.
  session_->cache().prefetchDistanceFields(session_->document());
}

double DocumentController::sessionTime(double clockMs) {
  const std::optional<double> last = session_->lastEventTime();
  if (!clockOffsetMs_) {
    constexpr double kReopenGapMs = 3'600'000.0;  // a reopened document continues an hour later
    clockOffsetMs_ = (last ? *last + kReopenGapMs : 0.0) - clockMs;
  }
  return std::max(clockMs + *clockOffsetMs_, last.value_or(0.0));
}

bool DocumentController::beginStroke(const session::StrokeEvent& header, const view::Camera& camera,
                                     std::unique_ptr<session::LiveStroke>& live) {
  try {
    live = session_->beginStroke(header, camera);
  } catch (const InputError& e) {
    status_ = e.what();
    return false;
  }
  return true;
}

const session::Session& DocumentController::session() const {
  assert(!busy_ && "the session belongs to the worker while busy()");
  return *session_;
}

void DocumentController::onWorker(const std::function<void()>& work, const std::string& message) {
  assert(!busy_ && "no work is handed over from the while-busy hook");
  // Taken before the worker starts: while it runs, only the builds' own progress is read.
  const std::vector<cache::DerivedCache::FieldBuild> builds = session_->cache().fieldBuilds();
  const auto start = std::chrono::steady_clock::now();
  std::future<void> done = worker_.run(work);
  const auto budget = std::chrono::duration<double, std::milli>(kWorkBudgetMs);
  if (done.wait_for(budget) != std::future_status::ready) {
    busy_ = true;
    while (done.wait_for(std::chrono::milliseconds(16)) != std::future_status::ready) {
      if (whileBusy_) {
        WorkProgress p = workProgress(message, builds);
        p.elapsedMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        whileBusy_(p);
      }
    }
    busy_ = false;
  }
  done.get();
}

bool DocumentController::submit(const session::Event& event, session::LiveStroke* live) {
  try {
    onWorker([&] { session_->apply(event, live); }, workMessage(event));
    ++changes_;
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
  session_->cache().prefetchDistanceFields(session_->document());  // a mesh it added
  if (std::holds_alternative<session::StrokeEvent>(event)) {
    const auto& t = session_->timings().back();
    std::array<char, 96> text{};
    std::snprintf(text.data(), text.size(), "stroke applied in %.2f ms", t.wallMs);
    status_ = text.data();
  }
  return true;
}

std::vector<document::Id> DocumentController::fieldsInProgress() const {
  return session_->cache().fieldsInProgress();
}

bool DocumentController::owns(const std::filesystem::path& path) const {
  return std::any_of(owned_.begin(), owned_.end(),
                     [&](const std::filesystem::path& p) { return samePath(p, path); });
}

bool DocumentController::writeTo(const std::filesystem::path& target, bool overwrite) {
  std::filesystem::path path;
  try {
    path = absolutePath(target);
  } catch (const Error& e) {
    status_ = std::string("save failed: ") + e.what();
    return false;
  }
  std::error_code ec;
  if (!overwrite && std::filesystem::exists(path, ec) && !owns(path)) {
    refused_ = path;
    status_ = "not saved: " + path.string() +
              " already exists and is not this document's file (save under another name, or "
              "confirm replacing it)";
    return false;
  }
  refused_.reset();
  try {
    const session::SceneSpec scene =
        io::rebaseMeshPaths(session_->scene(), session_->baseDir(), path.parent_path());
    io::writeSessionFile(path, scene, session_->events());
  } catch (const Error& e) {
    status_ = std::string("save failed: ") + e.what();
    return false;
  }
  if (!owns(path)) {
    owned_.push_back(path);
  }
  autoStem_.clear();
  savedEventCount_ = session_->events().size();
  status_ = "saved " + path.string();
  if (path != documentPath_) {
    documentPath_ = path;
    moveJournalBesideDocument();
  }
  return true;
}

void DocumentController::moveJournalBesideDocument() {
  const std::filesystem::path old = journal_->path();
  const std::filesystem::path next = journalBeside(documentPath_);
  if (explicitJournal_ || samePath(old, next)) {
    return;
  }
  try {
    // An earlier journal of the new name with work not in it is kept, never overwritten.
    if (const auto kept = keepUnrecoveredJournal(next, documentPath_, session_->events())) {
      status_ += "\nan earlier journal there was kept as " + kept->backup.string();
    }
    journal_ = std::make_unique<io::JournalWriter>(
        next, io::rebaseMeshPaths(session_->scene(), session_->baseDir(), next.parent_path()),
        session_->events());
  } catch (const Error& e) {
    status_ += std::string("\nwarning: the journal stays at ") + old.string() + ": " + e.what();
    return;
  }
  // Only now that the new journal holds every event.
  std::error_code ec;
  std::filesystem::remove(old, ec);
}

bool DocumentController::save(bool overwrite) {
  std::error_code ec;
  if (!autoStem_.empty() && !overwrite && std::filesystem::exists(documentPath_, ec)) {
    // The name picked on opening was taken meanwhile: the next free one.
    return writeTo(freeDocumentName(documentPath_.parent_path(), autoStem_), false);
  }
  return writeTo(documentPath_, overwrite);
}

bool DocumentController::saveAs(const std::filesystem::path& path, bool overwrite) {
  return writeTo(path, overwrite);
}

bool DocumentController::exportTo(const std::filesystem::path& path) {
  try {
    const std::filesystem::path absolute = absolutePath(path);
    io::exportModel(session_->document(), absolute);
    status_ = "exported " + absolute.string();
    return true;
  } catch (const Error& e) {
    status_ = std::string("not exported: ") + e.what();
    return false;
  }
}

std::filesystem::path DocumentController::exportPath(io::ExportFormat format) const {
  std::filesystem::path path = documentPath_;
  return path.replace_extension("." + io::exportFormatName(format));
}

bool DocumentController::resolveRecovery(RecoveryChoice choice) {
  if (!recovery_) {
    return false;
  }
  const std::filesystem::path backup = recovery_->backup;
  if (choice != RecoveryChoice::Recover) {
    status_ = (choice == RecoveryChoice::Discard ? "discarded the earlier work; it stays in "
                                                 : "the earlier work is kept in ") +
              backup.string() + " (open it to recover)";
    recovery_.reset();
    return true;
  }
  if (session_->events().size() != openedEventCount_) {
    status_ = "cannot recover into a document that has changed since it was opened; open " +
              backup.string() + " to recover";
    return false;
  }
  try {
    const io::SessionFile f = io::readSessionFile(backup);
    std::unique_ptr<session::Session> recovered;
    onWorker(
        [&] {
          recovered = std::make_unique<session::Session>(f.scene, f.baseDir);
          recovered->applyAll(f.events);
        },
        "Recovering " + std::to_string(f.events.size()) + " events");
    const std::filesystem::path journalPath = journal_->path();
    auto journal = std::make_unique<io::JournalWriter>(
        journalPath,
        io::rebaseMeshPaths(recovered->scene(), recovered->baseDir(), journalPath.parent_path()),
        recovered->events());
    session_ = std::move(recovered);
    journal_ = std::move(journal);
    ++changes_;
    session_->cache().prefetchDistanceFields(session_->document());
    status_ = "recovered " + std::to_string(session_->events().size()) + " events from " +
              backup.string() + "; not saved yet";
    for (const std::string& w : f.warnings) {
      status_ += "\nwarning: " + w;
    }
  } catch (const Error& e) {
    status_ = std::string("cannot recover: ") + e.what();
    return false;
  }
  savedEventCount_ = kNeverSaved;
  openedEventCount_ = session_->events().size();
  recovery_.reset();
  std::error_code ec;
  std::filesystem::remove(backup, ec);  // the new journal holds all of it
  return true;
}

std::optional<std::filesystem::path> DocumentController::discardUnsaved() {
  try {
    const std::filesystem::path backup = moveToBackup(journal_->path());
    status_ = "discarded the unsaved changes; they stay in " + backup.string();
    return backup;
  } catch (const Error& e) {
    status_ = e.what();
    return std::nullopt;
  }
}

std::string recoveryQuestion(const PendingRecovery& recovery,
                             const std::filesystem::path& document) {
  std::string q = "Recover unsaved work from " + recovery.modified + "?\n";
  if (!recovery.problem.empty()) {
    q += "The journal cannot be read: " + recovery.problem + "\n";
  } else {
    q += std::to_string(recovery.unsaved) + " of its " + std::to_string(recovery.journalled) +
         " events are not in " + document.filename().string() + ".\n";
  }
  q += "It was kept as " + recovery.backup.string();
  return q;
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
