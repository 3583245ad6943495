#pragma once
// Turns input into session events: a left drag draws a stroke with the current sketch tool;
// right drag (or Alt + left) tumbles the view with a virtual trackball, Ctrl + right drag (or
// Ctrl + Alt + left) dolly-zooms (vertical motion: up widens the perspective, the target's plane
// keeps its size), middle drag (or Shift + right) pans, the wheel dollies; Ctrl+Z / Ctrl+Shift+Z /
// Ctrl+Y undo and redo, Ctrl+S saves, Ctrl-click on a surface makes its volume (make_volume) and
// Ctrl + left drag from one extrudes it along the stroke (tool extrude), 1-9 pick a tool choice and
// ] / [ the next / previous one, A turns auto-tumble on or off, E switches the auto tool's strokes
// between ink and the epipolar pair ("method": "epipolar"), P toggles paper mode (2D sketching on
// the sketchbook's page; see paper_mode.h for its input). The tools and their presets come from the
// session's tool registry; the controller builds no options. The view camera follows navigation
// live; a camera event is submitted when a navigation gesture ends and before any stroke drawn in a
// camera the session has not seen.
//
// With the skip tool (Skippy; docs/skippy.md "In the app"): the wheel while drawing steps the
// depth of the last inferred segment (recorded in the stroke's "depth_steps"); a click on a skip
// curve, or on the geometry covering it, cycles that segment's depths (skip_depth); Ctrl-click
// on a surface places a transient sphere there (add_transient); the wheel over a transient scales
// it (scale_transient); Shift-click on a transient or tube removes it (remove_transient); the
// space bar held while drawing makes the stroke ignore the geometry (modifier "no_intersect").
//
// Auto-tumble (ILoveSketch): when a choice with a sketch surface is picked, the camera follows
// session::autoTumbleEvents' path towards sketchability 0.8, one camera event a frame (tick()),
// so the journal holds the path and replay reaches the same camera. Any mouse press stops it.

#include "document_controller.h"
#include "input_event.h"
#include "paper_mode.h"
#include "sketch_surface_view.h"

#include "skein/view/camera.h"

#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace skein::app {

// One choice of the tool menu: a tool of the registry with one of its presets.
struct ToolChoice {
  std::string tool;
  std::string label;
  nlohmann::json options = nlohmann::json::object();
};

// A release this soon after the last motion sample (ms; two 60 Hz frames) belongs to that motion.
inline constexpr double kLiftWithMotionMs = 30.0;

class InputController {
 public:
  explicit InputController(DocumentController& document);

  // The viewport in pixels (the framebuffer size).
  void setViewport(int width, int height);
  void handle(const InputEvent& event);
  // The events in order, as handle() of each would; the motion samples of a stroke that come one
  // after another reach its tool together (one extend() for the run, not one for each).
  void handle(std::span<const InputEvent> events);

  // Every tool of the registry with each of its presets, in registry order.
  std::vector<ToolChoice> toolChoices() const;
  // The current choice (an index into toolChoices()) and its entry. The choice follows its tool
  // and preset when the list changes (a new curve adds extrude presets before later tools).
  std::size_t choiceIndex() const;
  ToolChoice choice() const;
  // Picks a choice; out-of-range indices are ignored. A different choice starts the auto-tumble
  // for it (when on, and `tumble`).
  void setChoice(std::size_t index, bool tumble = true);
  void undo();
  void redo();
  // Adds a layer on top ("layer N") and makes it the drawing layer (key L).
  void addLayer();
  // The input clock (ms) at the latest input event.
  double latestInputMs() const { return lastInputMs_; }

  // The camera the user looks through: the session's, plus navigation not yet submitted.
  view::Camera viewCamera() const;
  // The stroke being drawn, in pixels (empty when none).
  std::vector<Vec2> strokePixels() const;
  // The tool's preview of the stroke being drawn (empty when none).
  tools::Preview strokePreview() const;
  // The current tool's guides for its options (a plane's grid), for drawing; empty for the view
  // plane, which faces whatever camera the stroke is drawn in.
  std::vector<Polyline3> sketchGuides() const;
  // The current tool's sketch surface as drawn: guides, fill and sketchability in the view camera
  // (sketch_surface_view.h).
  SketchSurfaceView sketchSurface() const;

  // Auto-tumble on or off (on by default; key A); turning it off stops a tumble under way.
  bool autoTumble() const { return autoTumble_; }
  void setAutoTumble(bool on);
  // Starts the auto-tumble for `tool` with `options` (a stroke event's options): a choice picked
  // here, or a method the auto tool stores. Submits the view camera first; does nothing when
  // auto-tumble is off, in paper mode or during a drag. Returns the number of cameras queued.
  std::size_t startAutoTumble(const std::string& tool, const nlohmann::json& options);
  // True while an auto-tumble is animating.
  bool tumbling() const { return !tumblePath_.empty(); }
  // True during a navigation drag (tumble, dolly-zoom or pan), or an auto-tumble.
  bool navigating() const;

  // The current tool's markers for its options (where curves cross the sketch surface).
  std::vector<Vec3> sketchMarkers() const;
  // The options stroke events of the current choice carry: the preset's, plus "method":
  // "epipolar" for the auto tool when autoEpipolar() is on.
  nlohmann::json choiceOptions() const;

  // Whether the auto tool's strokes that are not gestures make epipolar pairs (symmetric in one
  // view, two-view after a view change) instead of ink; off by default.
  bool autoEpipolar() const { return autoEpipolar_; }
  void setAutoEpipolar(bool on) { autoEpipolar_ = on; }

  // Paper mode: on or off (entering it makes the camera the paper camera and picks the auto
  // tool). `clockMs` is the input clock.
  bool paperMode() const { return paper_.enabled(); }
  void setPaperMode(bool on, double clockMs);
  // Starts an animated page turn (the panel's buttons), in paper mode.
  void turnPage(PageAction action);
  // Opens page `number` of the sketchbook (page_leaf), shown as it was left.
  void openPage(int number);
  // Advances the auto-tumble (one camera event a call) and paper mode's animations (page turns,
  // the automatic rotation) to the input clock, and records the settling of a wet curve that
  // connects once it has dried (an ink_dry command), so that the connection shows when it
  // happens rather than at the next event.
  void tick(double clockMs);
  // What paper mode draws over the frame (empty outside it).
  PaperOverlay paperOverlay() const { return paper_.overlay(camera_, document_); }

  // A scaffold of the document for the skip panel's list (tools/skip/scaffolds.h).
  struct ScaffoldItem {
    document::Id id;    // the volume
    std::string type;   // "transient" or "tube"
    std::string label;  // e.g. "v2  transient builtin:sphere" or "v3  tube of c1"
  };
  // Every transient and tube of the document, in layer then volume order.
  std::vector<ScaffoldItem> scaffolds() const;
  // The panel's remove button: submits remove_transient {"id": id} at `inputMs` (app clock, ms).
  // False when the session refused it (the status line says why).
  bool removeScaffold(const document::Id& id, double inputMs);
  // The document's curves for the panel's "Tube from curve" list, as "c4  skip" (id, then the
  // tool that made it), in layer then curve order (the newest last).
  struct CurveItem {
    document::Id id;
    std::string label;
  };
  std::vector<CurveItem> curves() const;
  // The panel's "Tube from curve": submits curve_to_geometry {"curve": curve, "radius": radius}
  // (radius <= 0 leaves it out: 1 % of the scene's size). False when refused.
  bool tubeFromCurve(const document::Id& curve, double radius, double inputMs);

 private:
  enum class Drag { None, Stroke, Tumble, DollyZoom, Pan };
  // The start of a stroke event for the current choice (tool, options, modifiers; no points).
  session::StrokeEvent strokeHeader(const std::vector<std::string>& modifiers) const;
  // Submits the view camera if the session has not seen it; false when it was rejected.
  bool syncCamera(double atMs);
  // Ctrl-click: when a sketched surface is under `pixel`, submits make_volume for it (after the
  // camera) and returns true.
  bool makeVolumeAt(const Vec2& pixel, double inputMs);
  // The session time of the latest input event (for commands from the panel's buttons).
  double nowMs();
  // Starts the auto-tumble to the method the auto tool's axis widget chose, when the last
  // stroke changed it (`before`: the auto.method state before that stroke).
  void tumbleToNewMethod(const document::EngineDataPtr& before);
  // Ends the stroke at the release: a sample at the release position and time when the pointer
  // moved since the last sample or rested there for kLiftWithMotionMs or more (a stroke drawn to
  // a stop then records its stop, as a tablet's pen-up does).
  void appendLift(const InputEvent& e);
  // The fewest distinct positions the current tool takes in a stroke (1: it reads taps).
  std::size_t minStrokePositions() const;
  // Submits ink_dry when the wet curve names curves to connect to and has dried by the session
  // time of `clockMs` (not after an undo: the session then lets it dry unconnected).
  void settleInk(double clockMs);

  // True when the current choice is the skip tool.
  bool skipTool() const;
  // The stroke modifiers for keys held at the press: "shift", "ctrl", "alt", "space"; with the
  // skip tool the space bar gives "no_intersect" (the stroke ignores the geometry) instead.
  std::vector<std::string> strokeModifiers(const Modifiers& modifiers) const;
  // The wheel while drawing a skip stroke: appends [last point, +1 or -1] to the live stroke's
  // "depth_steps", so its preview and its event (replay) move that segment. False when nothing
  // was drawn yet or the live stroke cannot take new options.
  bool skipWheelWhileDrawing(double scroll);
  // A click (no drag) with the skip tool at `pixel`: Shift on a scaffold removes it, Ctrl on a
  // surface places a transient, otherwise the skip segment under it cycles one depth on. True
  // when it sent a command.
  bool skipClick(const Vec2& pixel, const Modifiers& modifiers, double inputMs);
  // The wheel over a transient with the skip tool (not drawing): scales it by 1.1 a step. True
  // when it sent the command.
  bool skipWheelOverTransient(const Vec2& pixel, double scroll, double inputMs);

  DocumentController& document_;
  view::Camera camera_;
  PaperMode paper_;
  // Picks choice `index` of `all` and remembers its tool and label.
  void selectChoice(std::size_t index, const std::vector<ToolChoice>& all);

  std::size_t choice_ = 0;
  std::string choiceTool_;     // the picked choice's tool ("" until one is picked)
  std::string choiceLabel_;    // ... and its preset's label
  bool autoEpipolar_ = false;  // the auto tool's "method": "epipolar"
  Drag drag_ = Drag::None;
  Vec2 last_ = Vec2::Zero();
  std::unique_ptr<session::LiveStroke> live_;  // the stroke being drawn
  double lastInputMs_ = 0.0;                   // the input clock at the latest input event
  double strokeStartMs_ = 0.0;                 // the input clock at the stroke's first sample
  double strokeSessionMs_ = 0.0;               // the same moment in session time
  std::optional<Vec2> ctrlClickAt_;            // where a Ctrl + left press began
  std::optional<Vec2> leftPressAt_;            // where the left press of a stroke began
  bool autoTumble_ = true;                     // auto-tumble on a new sketch surface
  std::deque<view::Camera> tumblePath_;        // the auto-tumble's cameras still to submit
  document::EngineDataPtr settleChecked_;      // the wet state settleInk() last found dried
};

}  // namespace skein::app
