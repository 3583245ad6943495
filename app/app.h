#pragma once
// The Skein desktop app (GLFW + ImGui). It turns input into session events and draws the document.

#include "document_controller.h"

#include <filesystem>
#include <optional>

namespace skein::app {

// What closing the window does to a document with unsaved changes.
enum class UnsavedOnQuit {
  Ask,      // a modal: Save / Discard / Cancel (the default with a window)
  Save,     // save it (a refused overwrite keeps the journal, as Keep)
  Discard,  // quit; the journal is kept as a backup (DocumentController::discardUnsaved)
  Keep,     // quit; the journal stays, so the next opening offers to recover it (the default
            // under an input script, so that scripted runs never wait for a click)
};

struct AppOptions {
  std::optional<std::filesystem::path> file;  // a session, journal or mesh; default scene if absent
  std::optional<std::filesystem::path>
      inputScript;  // synthetic input to replay (see input_script.h)
  std::optional<std::filesystem::path> screenshot;  // PNG of the last frame, written before exit
  std::optional<std::filesystem::path> journal;     // default: <document>.journal.jsonl
  int maxFrames = 0;                                // exit after this many frames; 0 = until closed
  int frameDelayMs = 0;  // added to every frame (a slow machine on purpose, for tests); >= 0
  std::optional<UnsavedOnQuit> unsavedOnQuit;  // default: Ask, or Keep under an input script
  std::optional<RecoveryChoice> recovery;  // answers the recovery prompt in advance; default: ask
};

// Runs the app until its window closes; returns the exit code. Throws skein::Error when no
// window can be opened (no display), naming the headless alternative.
int runApp(const AppOptions& options);

}  // namespace skein::app
