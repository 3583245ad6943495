#include "skein/session/auto_rotation.h"

#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/sketchbook/sketchbook.h"

namespace skein::session {

std::optional<AutoRotation> pendingAutoRotation(const Session& session,
                                                const AutoRotationOptions& options) {
  const document::Document& doc = session.document();
  if (!session.hasCamera() || !tools::sketchbook::autoRotationApplies(doc, session.camera()) ||
      session.events().empty()) {
    return std::nullopt;
  }
  const auto* stroke = std::get_if<StrokeEvent>(&session.events().back());
  const auto* wet = doc.toolState.get<tools::ink::WetCurve>(tools::ink::kWetCurveKey);
  if (stroke == nullptr || !stroke->atMs || wet == nullptr || wet->spans.size() != 1 ||
      wet->spans.front().startMs != *stroke->atMs) {
    return std::nullopt;  // not right after the first stroke of a curve
  }
  const document::Curve* curve = doc.findCurve(wet->curve);
  if (curve == nullptr || curve->strokes.empty() ||
      !(curve->strokes.front().camera == session.camera())) {
    return std::nullopt;
  }
  AutoRotation r;
  r.turn =
      view::comfortableRotation(curve->strokes.front().stroke.distinctPositions(), options.comfort);
  if (!r.turn.rotate) {
    return std::nullopt;
  }
  r.dueAtMs = wet->spans.front().endMs + options.pauseMs;
  r.curve = curve->id;
  r.from = view::paperViewOf(session.camera());
  r.to = view::rotateAboutPixel(r.from, r.turn.pivotPx, r.turn.radians);
  view::PaperNavigationOptions navigation = options.navigation;
  navigation.eyeHeight = session.camera().eye.z();  // the same camera, turned
  r.camera = view::paperCamera(r.to, navigation);
  r.camera.nearClip = session.camera().nearClip;
  r.camera.farClip = session.camera().farClip;
  return r;
}

std::optional<AutoRotation> dueAutoRotation(const Session& session, double nowMs,
                                            const AutoRotationOptions& options) {
  std::optional<AutoRotation> r = pendingAutoRotation(session, options);
  if (r && nowMs < r->dueAtMs) {
    return std::nullopt;
  }
  return r;
}

}  // namespace skein::session
