#pragma once
// What a tool may read when it turns a stroke or a command into an edit.

#include "skein/cache/derived_cache.h"
#include "skein/document/document.h"
#include "skein/document/edit.h"
#include "skein/document/stroke.h"
#include "skein/scene/ray_scene.h"
#include "skein/tools/tool_options.h"
#include "skein/view/camera.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace skein::tools {

// Wall times of a tool's stages in milliseconds, in the order they ran ("project", 0.3).
using StageTimes = std::vector<std::pair<std::string, double>>;

// The document, every scene mesh as ray-queryable geometry, the camera of the stroke, the
// session's derived-data cache (restricted ray scenes, contours, distance fields, ...), and when
// the event happened.
struct ToolContext {
  const document::Document& document;
  const scene::RayScene& scene;
  const view::Camera& camera;
  cache::DerivedCache& cache;
  // Milliseconds since the session started (the event's at_ms; for a live stroke, the time it
  // began); nullopt when the event has no time, which counts as long after the previous event.
  std::optional<double> atMs = std::nullopt;
  // The base layer: strokes are inferred against it and every layer below it (the session's
  // set_base_layer, else the layer below the drawing layer, else the drawing layer when it is the
  // bottom one; see Session::baseLayerFor). "" = not known: use the request's layer.
  std::string baseLayer;
};

// What the session does with a stroke besides committing its edit: a gesture tool's rolls undo
// and redo (the edit is then empty).
enum class SessionAction { None, Undo, Redo };

// What a tool reports about a stroke beyond its edit, for the session and the model.
struct StrokeOutcome {
  std::string gesture;  // the gesture it recognized ("tap", "roll_clockwise", ...); "" = none
  std::string detail;   // what it saw or did, one line
  SessionAction action = SessionAction::None;
  // Edits the session commits after the stroke's own edit, in order, each its own undo step (the
  // ink service's connection of an untimed new curve: the new curve, then the connection; a timed
  // one connects when it settles, see Session). Each is made for the
  // document as the edits before it leave it; ids of items the stroke's edit adds are known
  // (Document::peekId). Only with action None.
  std::vector<document::Edit> followUps;
};

// One stroke to turn into geometry, with the tool's parsed options and the layer the result goes
// into (always an existing layer). Tools may fill `outcome` (never null when the session calls).
struct ToolRequest {
  const document::Stroke& stroke;
  const ToolOptions& options;
  const std::string& layer;
  StrokeOutcome* outcome = nullptr;
};

// The stroke as the document keeps it: the samples and the camera they were drawn in.
document::DrawnStroke drawnStroke(const ToolContext& context, const ToolRequest& request);

}  // namespace skein::tools
