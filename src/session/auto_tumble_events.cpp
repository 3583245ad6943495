#include "skein/session/auto_tumble_events.h"

#include "skein/error.h"
#include "skein/tools/tool.h"

namespace skein::session {

AutoTumbleEvents autoTumbleEvents(const Session& session, const std::string& tool,
                                  const nlohmann::json& options,
                                  const view::AutoTumbleOptions& tumble) {
  if (!session.hasCamera()) {
    throw InputError("auto-tumble: the session has no camera yet; expected a camera event first");
  }
  const tools::Tool& t = session.tools().get(tool);
  const tools::OptionsPtr parsed = tools::parseToolOptions(t, options);
  const view::Camera& start = session.camera();
  AutoTumbleEvents out;
  out.startSketchability = t.sketchability(session.toolContext(start), *parsed);
  if (!out.startSketchability) {
    return out;
  }
  const auto sketchability = [&session, &t, &parsed](const view::Camera& camera) {
    return t.sketchability(session.toolContext(camera), *parsed).value_or(0.0);
  };
  const view::AutoTumblePath path = view::autoTumble(start, sketchability, tumble);
  out.finalSketchability = path.finalSketchability;
  out.reached = path.reached;
  if (path.cameras.empty()) {
    return out;
  }
  if (!t.poll(session.toolContext(start)) && t.poll(session.toolContext(path.cameras.back()))) {
    out.finalSketchability = *out.startSketchability;
    out.reached = false;
    out.skipped = "auto-tumble: not taken: " + *t.poll(session.toolContext(path.cameras.back()));
    return out;
  }
  for (const view::Camera& camera : path.cameras) {
    out.events.push_back(CameraEvent{camera, std::nullopt});
  }
  return out;
}

}  // namespace skein::session
