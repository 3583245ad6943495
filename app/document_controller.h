#pragma once
// Owns the open document: its session, its file, its journal. Every change goes through submit(),
// which applies the event and appends it to the journal. Paths are made absolute once, when the
// document is opened or saved under a new name, so a later change of folder cannot break them.
//
// Events are applied on a worker thread (worker.h). submit() waits for its event as a call would,
// but once the work has taken longer than a frame (16 ms) it calls the while-busy hook about
// every 16 ms until the work ends: the app draws a frame there (the scene as it was, a progress
// bar, the strokes being drawn) and keeps the input events in order for afterwards. During the
// hook the session belongs to the worker: session() must not be called (busy() says so).

#include "worker.h"

#include "skein/io/journal.h"
#include "skein/io/model_export.h"
#include "skein/session/session.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace skein::app {

// An earlier journal found on opening, holding work that is in neither the document file nor
// what was opened (a crash). It has already been moved aside to `backup`, so nothing is lost
// whatever the user chooses.
struct PendingRecovery {
  std::filesystem::path backup;  // where the earlier journal now is
  std::size_t journalled = 0;    // events in it
  std::size_t unsaved = 0;       // of those, events that the document file does not hold
  std::string modified;          // local time of its last write, "2026-12-14 14:30"
  std::string problem;           // why it cannot be read, or "" when it can
};

// What to do with a PendingRecovery: load its events as the document (unsaved), or leave them in
// the backup file (Discard also leaves the backup: work is never deleted).
enum class RecoveryChoice { Recover, KeepAsBackup, Discard };

class DocumentController {
 public:
  // Opens a session (.json), a journal (.jsonl) or a mesh file, or the default scene when `file`
  // is empty (an untitled document, named untitled.skein.json, or untitled-2.skein.json, ... when
  // that exists). The journal goes to `journal`, or beside the document. Throws InputError when
  // the file cannot be opened (the controller is then unusable). Reports how far the opening has
  // got to `progress` (loading the meshes, then replaying the file's events), when given.
  DocumentController(const std::optional<std::filesystem::path>& file,
                     const std::filesystem::path& defaultScene,
                     const std::optional<std::filesystem::path>& journal = std::nullopt,
                     Progress* progress = nullptr);

  // Applies an event and journals it. A bad event is not applied: status() says why; returns
  // false. `live` is the app's operation for this stroke event (see Session::apply).
  // On the worker; see the top of this file.
  bool submit(const session::Event& event, session::LiveStroke* live = nullptr);

  // What the worker is doing, for the app's progress bar.
  struct WorkProgress {
    std::string message;             // "Building the distance field of dragon871k"
    std::optional<double> fraction;  // in [0, 1], when known
    double elapsedMs = 0.0;          // since the work began
  };
  // Called on the submitting thread while an event's work outlasts the budget (see the top).
  void setWhileBusy(std::function<void(const WorkProgress&)> hook) { whileBusy_ = std::move(hook); }
  // True while the worker holds the session, inside the while-busy hook.
  bool busy() const { return busy_; }
  // Goes up whenever the document may have changed (an applied event, a recovery): a drawing of
  // it can be kept while this stays the same.
  std::uint64_t changes() const { return changes_; }
  // The scene meshes whose distance field is still being built.
  std::vector<document::Id> fieldsInProgress() const;
  // Begins a live stroke into `live` (Session::beginStroke); on InputError, status() says why
  // and it returns false.
  bool beginStroke(const session::StrokeEvent& header, const view::Camera& camera,
                   std::unique_ptr<session::LiveStroke>& live);

  // Writes the session file (atomically) to documentPath(); status() reports the result. It
  // refuses to replace a file that this document did not open or save (see refusedOverwrite())
  // unless `overwrite`; an untitled or mesh document whose name was taken meanwhile moves to the
  // next free name instead.
  bool save(bool overwrite = false);
  // Saves under a new path, which becomes the document path; the journal follows the document
  // (unless one was given to the constructor). Refuses to overwrite as save() does.
  bool saveAs(const std::filesystem::path& path, bool overwrite = false);
  // The file the last save() or saveAs() refused to replace, if it refused; cleared by the next
  // save. The app asks the user, then calls saveAs(*refusedOverwrite(), true).
  const std::optional<std::filesystem::path>& refusedOverwrite() const { return refused_; }
  // As refusedOverwrite(), once: clears it, so that the app asks once per refusal.
  std::optional<std::filesystem::path> takeRefusedOverwrite() {
    return std::exchange(refused_, {});
  }

  // Exports the model to `path` (relative: to the working folder) in the format of its extension
  // (io::exportModel), replacing an earlier export; status() reports the result, or why nothing
  // was written (an unknown extension, no hexahedra for .vtu). Exporting is not an event.
  bool exportTo(const std::filesystem::path& path);
  // Where the export menu writes a format: beside the document, with its stem ("cup.step").
  std::filesystem::path exportPath(io::ExportFormat format) const;

  // The earlier journal with unsaved work found on opening, until resolveRecovery().
  const std::optional<PendingRecovery>& pendingRecovery() const { return recovery_; }
  // Acts on pendingRecovery(). Recover replaces the session with the journal's events (the
  // document keeps its name and is unsaved) and removes the backup once a new journal holds them;
  // it fails (status() says why, the backup stays) if the journal cannot be read or the document
  // has changed since it was opened. Returns false on failure or when nothing is pending.
  bool resolveRecovery(RecoveryChoice choice);

  // Quitting without saving: the journal is moved to a backup (as for a crash), so that the next
  // opening does not offer to recover it but the work can still be opened. Returns the backup.
  std::optional<std::filesystem::path> discardUnsaved();

  // The session time (ms since the session started, for events' at_ms) of a moment of the app's
  // monotonic input clock. The first call maps the clock so that a new document starts at 0 and
  // a reopened one an hour after its last event; times never go below the last event's.
  double sessionTime(double clockMs);

  // The session; never while busy().
  const session::Session& session() const;
  const std::filesystem::path& documentPath() const { return documentPath_; }
  const std::filesystem::path& journalPath() const { return journal_->path(); }
  const std::string& status() const { return status_; }
  bool dirty() const { return session_->events().size() != savedEventCount_; }

 private:
  bool owns(const std::filesystem::path& path) const;
  // Runs `work` (which may touch the session) on the worker and waits for it, calling the
  // while-busy hook once it outlasts the budget; rethrows what it threw. `message` names it.
  void onWorker(const std::function<void()>& work, const std::string& message);
  bool writeTo(const std::filesystem::path& target, bool overwrite);
  void moveJournalBesideDocument();

  std::unique_ptr<session::Session> session_;
  Worker worker_;
  std::function<void(const WorkProgress&)> whileBusy_;
  static constexpr double kWorkBudgetMs = 16.0;  // waited before the hook: one 60 Hz frame
  bool busy_ = false;
  std::uint64_t changes_ = 0;
  std::unique_ptr<io::JournalWriter> journal_;
  std::filesystem::path documentPath_;
  std::vector<std::filesystem::path> owned_;  // the files this document opened or saved
  std::optional<std::filesystem::path> refused_;
  std::optional<PendingRecovery> recovery_;
  std::string status_;
  std::size_t savedEventCount_ = 0;
  std::optional<double> clockOffsetMs_;  // session time = clock + offset
  std::size_t openedEventCount_ = 0;
  std::string autoStem_;  // "untitled" or the mesh's stem, until the document is first saved
  bool explicitJournal_ = false;  // the journal was given: it stays where it is
};

// The question the app asks about a pending recovery: "Recover unsaved work from <time> (<n>
// events not in <document>)?".
std::string recoveryQuestion(const PendingRecovery& recovery,
                             const std::filesystem::path& document);

// Where the default scene is: the installed share/skein/scenes, else the source tree's data/.
std::filesystem::path findDefaultScene(const char* argv0 = nullptr);

}  // namespace skein::app
