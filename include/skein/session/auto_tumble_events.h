#pragma once
// Auto-tumble as camera events (ILoveSketch, "Auto-Tumble"): once a sketch surface is chosen, the
// camera turns about its target along the gradient of increasing sketchability until it exceeds
// 0.8 (view::autoTumble). This is the path for a tool and its options in the session's state, as
// the camera events that record it; the app animates them one a frame, and the journal holds
// them, so replay reaches the same camera. The tool is named with its options as JSON (as in a
// stroke event), so any choice can ask for it: a preset picked in the app, or a method the auto
// tool stores. Deterministic; nothing here reads a clock.

#include "skein/session/event.h"
#include "skein/session/session.h"
#include "skein/view/auto_tumble.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace skein::session {

struct AutoTumbleEvents {
  std::vector<CameraEvent> events;  // the path's cameras in order, without times (atMs unset)
  // The tool's sketchability in the session's camera; nullopt when it has no sketch surface now
  // (Tool::sketchability), and then there is no path.
  std::optional<double> startSketchability;
  double finalSketchability = 0;  // at the last camera (the start when there is no path)
  bool reached = false;           // finalSketchability > the target (0.8)
  std::string skipped;  // why no path was taken although sketchability was low; "" otherwise
};

// The auto-tumble path of `tool` with `options` (a stroke event's options) from the session's
// camera: view::autoTumble over Tool::sketchability in the session's document, a camera where it
// is undefined counting as 0. Empty when the start already exceeds the target, when the tool has
// no sketchability, and when the tool would refuse a stroke (poll) at the path's end but not at
// its start (a symmetric pair whose first stroke must be matched in its own view). Throws
// InputError for an unknown tool or bad options, or when the session has no camera yet.
AutoTumbleEvents autoTumbleEvents(const Session& session, const std::string& tool,
                                  const nlohmann::json& options,
                                  const view::AutoTumbleOptions& tumble = {});

}  // namespace skein::session
