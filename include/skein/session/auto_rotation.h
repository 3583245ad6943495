#pragma once
// When and how the paper turns itself (ILoveSketch, Fig. 8): a pause after the first stroke of a
// curve is taken as a cue that the paper is turned uncomfortably for that curve. The session is
// waiting for a rotation when automatic rotation is on (the sketchbook's paper_auto_rotate), the
// view is the paper (an orthographic camera looking down at the page), and the latest event is a
// timed stroke that began a new wet curve. The rotation is due `pauseMs` after that stroke ended
// (3 s: the designer's request; the paper first used 2 x the stroke's duration), as long as no
// other event comes first. The core only says when and to what; the app animates the turn and
// records it as a camera event, so replay reproduces it. Nothing here reads a clock.
#include "skein/session/session.h"
#include "skein/tools/sketchbook/sketchbook.h"
#include "skein/view/camera.h"
#include "skein/view/paper_rotation.h"
#include "skein/view/paper_view.h"

#include <optional>

namespace skein::session {

struct AutoRotationOptions {
  // The pause after a curve's first stroke (the designer's 3 s); the ink's first-stroke hold
  // (ink::InkOptions::rotationPauseMs) has the same default.
  double pauseMs = tools::sketchbook::kAutoRotationPauseMs;
  view::ComfortOptions comfort;  // the comfortable directions (see paper_rotation.h)
  view::PaperNavigationOptions navigation;
};

// A rotation the session is waiting for.
struct AutoRotation {
  double dueAtMs = 0.0;      // session ms: the first stroke's end + pauseMs
  document::Id curve;        // the curve whose first stroke asks for it
  view::PaperRotation turn;  // what comfortableRotation() found for that stroke
  view::PaperView from;      // the paper view now
  view::PaperView to;        // turned by turn.radians about turn.pivotPx
  view::Camera camera;       // paperCamera(to): the camera event that records the rotation
};

// The rotation the session is waiting for, or nullopt (see above; also when the stroke is
// comfortable already).
std::optional<AutoRotation> pendingAutoRotation(const Session& session,
                                                const AutoRotationOptions& options = {});

// The rotation that is due at `nowMs` (session ms): pendingAutoRotation() once nowMs >= its
// dueAtMs, else nullopt.
std::optional<AutoRotation> dueAutoRotation(const Session& session, double nowMs,
                                            const AutoRotationOptions& options = {});

}  // namespace skein::session
