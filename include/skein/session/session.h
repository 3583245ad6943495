#pragma once
// An event-sourced sketching session: a scene plus a list of events, and the document they make.
// The app, the CLI, undo/redo, the journal and the tests all go through Session::apply().

#include "skein/cache/derived_cache.h"
#include "skein/document/document.h"
#include "skein/document/edit.h"
#include "skein/progress.h"
#include "skein/scene/ray_scene.h"
#include "skein/session/event.h"
#include "skein/session/live_stroke.h"
#include "skein/session/scene_spec.h"
#include "skein/tools/tool.h"
#include "skein/tools/tool_registry.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace skein::session {

// Timing of one applied stroke event.
struct EventTiming {
  std::size_t index = 0;          // position in events()
  double wallMs = 0.0;            // whole apply() call
  tools::StageTimes stages;       // as reported by the tool
  bool reusedLiveStroke = false;  // the edit came from the stroke operation of the app's drawing
  tools::StrokeOutcome outcome;   // the gesture the tool recognized, if any, and what it did
};

class Session {
 public:
  // Loads the scene's meshes (relative paths against baseDir) and builds their BVHs. Throws
  // InputError naming the layer and mesh ("layers[0].meshes[1] (cup.obj): ..."). Reports how far
  // the loading has got to `progress` (each mesh an equal share), and throws Cancelled when it is
  // cancelled.
  explicit Session(
      SceneSpec scene, std::filesystem::path baseDir = {},
      std::shared_ptr<const tools::ToolRegistry> tools = tools::ToolRegistry::builtin(),
      ProgressSpan progress = {});

  // Applies one event and records it. On InputError the session is unchanged and the event is
  // not recorded (strong guarantee). With `live` (from beginStroke, for this very stroke event,
  // begun on the current document and camera), the stroke's edit comes from the live operation
  // instead of Tool::apply(); the result is the same.
  void apply(const Event& event, LiveStroke* live = nullptr);
  // Applies events in order; an error is rethrown as "events[i]: ..." with i counted from
  // `firstIndex` (the event's position in its file).
  void applyAll(const std::vector<Event>& events, std::size_t firstIndex = 0);

  // Begins a stroke for `header` (tool, options, layer and modifiers; its points are ignored),
  // seen by `camera`. Throws InputError for an unknown tool, bad options, an unknown layer, a
  // degenerate camera, or a tool whose poll() says it cannot apply now.
  std::unique_ptr<LiveStroke> beginStroke(const StrokeEvent& header,
                                          const view::Camera& camera) const;

  // The context tools see for `camera` (default: the session's camera) at time `atMs`.
  tools::ToolContext toolContext(const view::Camera& camera,
                                 std::optional<double> atMs = std::nullopt) const;
  tools::ToolContext toolContext() const { return toolContext(camera_); }

  const document::Document& document() const { return document_; }
  const SceneSpec& scene() const { return scene_; }
  const std::filesystem::path& baseDir() const { return baseDir_; }
  const scene::RayScene& rayScene() const { return *rayScene_; }
  const tools::ToolRegistry& tools() const { return *tools_; }
  cache::DerivedCache& cache() const { return cache_; }
  const std::vector<Event>& events() const { return events_; }
  const std::vector<EventTiming>& timings() const { return timings_; }
  // The current camera; hasCamera() is false until the first camera event.
  const view::Camera& camera() const { return camera_; }
  bool hasCamera() const { return hasCamera_; }
  // The drawing layer: the layer strokes go into by default; the top layer until a
  // set_drawing_layer (alias set_layer) command names another one.
  const std::string& drawingLayer() const;
  const std::string& activeLayer() const { return drawingLayer(); }  // = drawingLayer()
  // The base layer strokes drawn into `drawingLayer` are inferred against (with every layer below
  // it): the one set_base_layer named, else the layer just below the drawing layer, else (the
  // drawing layer is the bottom one) the drawing layer itself.
  std::string baseLayerFor(const std::string& drawingLayer) const;
  std::string baseLayer() const { return baseLayerFor(drawingLayer()); }
  // The layer set_base_layer named ("" = none: the default above).
  const std::string& explicitBaseLayer() const { return baseLayer_; }
  bool canUndo() const { return !done_.empty(); }
  bool canRedo() const { return !undone_.empty(); }
  // The time of the last event that had one (at_ms), if any.
  std::optional<double> lastEventTime() const { return lastEventTime_; }
  // Counts document changes (edits, undo, redo); a live stroke is valid for one revision.
  std::uint64_t revision() const { return revision_; }
  // Warnings found while loading the scene (degenerate triangles, unreferenced vertices) and
  // while replaying (an event made by another version of its tool).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void applyStroke(const StrokeEvent& e, EventTiming& timing, LiveStroke* live);
  void applyCommand(const CommandEvent& e);
  // The layer commands (set_drawing_layer, set_base_layer, add_layer, move_layer,
  // set_layer_visible, set_layer_locked); false when `e` is none of them.
  bool applyLayerCommand(const CommandEvent& e, const json::JsonReader& args);
  // Throws InputError when the layer is locked.
  void requireUnlocked(const std::string& layer) const;
  void checkTime(const Event& event) const;
  void commit(document::Edit edit);
  // Commits a stroke's edit and then its follow-ups (StrokeOutcome::followUps), each its own undo
  // step; on an error none stays.
  void commitSteps(document::Edit edit, std::vector<document::Edit> followUps);
  // Applies or reverts an edit and updates the cache and the revision.
  document::AppliedEdit applyAndTrack(const document::Edit& edit);
  void revertAndTrack(const document::AppliedEdit& applied);
  void invalidate(const document::AppliedEdit& applied);

  SceneSpec scene_;
  std::filesystem::path baseDir_;
  std::shared_ptr<const tools::ToolRegistry> tools_;
  std::unique_ptr<scene::RayScene> rayScene_;
  document::Document document_;
  mutable cache::DerivedCache cache_;  // derived data: logically const
  view::Camera camera_;
  bool hasCamera_ = false;
  std::string activeLayer_;  // the drawing layer as set (drawingLayer() checks it still exists)
  std::string baseLayer_;    // set_base_layer's layer, "" = the default
  std::uint64_t revision_ = 0;
  std::optional<double> lastEventTime_;
  // One undo step: the edits applied in it, in order (one, or the step that made a wet curve with
  // its drying folded in when the curve settled with a connection).
  using UndoStep = std::vector<document::AppliedEdit>;
  // What settling the wet curve did (settleWetCurve), to take back if the event fails.
  struct Settled {
    std::vector<UndoStep> done;
    std::vector<UndoStep> undone;
    document::Document::IdCounters counters;
    std::size_t applied = 0;  // edits applied: the drying, the connection
    std::string detail;
  };
  // Whether the wet curve settles with its connection at an event at `atMs` that would apply
  // `edit` (nullptr: the event changes nothing itself, an undo): when it has dried by then (and
  // was not restored by an undo: the redo stack is empty), or when `edit` dries it.
  bool settleDue(std::optional<double> atMs, const document::Edit* edit) const;
  // Settles the wet curve (tools::ink::settleWetCurve): its drying folded into the undo step that
  // made it wet when that is the last step (else a step of its own), the connection its own step.
  // Nullopt when it does not connect.
  std::optional<Settled> settleWetCurve();
  // Takes back a settling (strong guarantee of the event that failed after it).
  void unsettle(const Settled& settled);
  void revertStep(const UndoStep& step);

  std::vector<UndoStep> done_;
  std::vector<UndoStep> undone_;
  std::vector<Event> events_;
  std::vector<EventTiming> timings_;
  std::vector<std::string> warnings_;
};

}  // namespace skein::session
