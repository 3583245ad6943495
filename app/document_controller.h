#pragma once
// Owns the open document: its session, its file, its journal. Every change goes through submit(),
// which applies the event and appends it to the journal.

#include "skein/io/journal.h"
#include "skein/session/session.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace skein::app {

class DocumentController {
 public:
  // Opens a session (.json), a journal (.jsonl) or a mesh file, or the default scene when `file`
  // is empty. The journal goes to `journal`, or beside the document. Throws InputError when the
  // file cannot be opened (the controller is then unusable).
  DocumentController(const std::optional<std::filesystem::path>& file,
                     const std::filesystem::path& defaultScene,
                     const std::optional<std::filesystem::path>& journal = std::nullopt);

  // Applies an event and journals it. A bad event is not applied: status() says why; returns
  // false. `live` is the app's operation for this stroke event (see Session::apply).
  bool submit(const session::Event& event, session::LiveStroke* live = nullptr);
  // Begins a live stroke into `live` (Session::beginStroke); on InputError, status() says why
  // and it returns false.
  bool beginStroke(const session::StrokeEvent& header, const view::Camera& camera,
                   std::unique_ptr<session::LiveStroke>& live);

  // Writes the session file (atomically) to documentPath(); status() reports the result.
  bool save();
  // Saves under a new path, which becomes the document path.
  bool saveAs(const std::filesystem::path& path);

  const session::Session& session() const { return *session_; }
  const std::filesystem::path& documentPath() const { return documentPath_; }
  const std::filesystem::path& journalPath() const { return journal_->path(); }
  const std::string& status() const { return status_; }
  bool dirty() const { return session_->events().size() != savedEventCount_; }

 private:
  std::unique_ptr<session::Session> session_;
  std::unique_ptr<io::JournalWriter> journal_;
  std::filesystem::path documentPath_;
  std::string status_;
  std::size_t savedEventCount_ = 0;
};

// Where the default scene is: the installed share/skein/scenes, else the source tree's data/.
std::filesystem::path findDefaultScene(const char* argv0 = nullptr);

}  // namespace skein::app
