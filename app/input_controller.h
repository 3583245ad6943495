#pragma once
// Turns input into session events: a left drag draws a stroke with the current sketch tool;
// right drag (or Alt + left) orbits, middle drag (or Shift + right) pans, the wheel dollies;
// Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y undo and redo, Ctrl+S saves, 1-9 pick a tool choice, P toggles
// paper mode (2D sketching on the sketchbook's page; see paper_mode.h for its input). The tools
// and their presets come from the session's tool registry; the controller builds no options.
// The view camera follows navigation live; a camera event is submitted when a navigation
// gesture ends and before any stroke drawn in a camera the session has not seen.

#include "document_controller.h"
#include "input_event.h"
#include "paper_mode.h"

#include "skein/view/camera.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace skein::app {

// One choice of the tool menu: a tool of the registry with one of its presets.
struct ToolChoice {
  std::string tool;
  std::string label;
  nlohmann::json options = nlohmann::json::object();
};

class InputController {
 public:
  explicit InputController(DocumentController& document);

  // The viewport in pixels (the framebuffer size).
  void setViewport(int width, int height);
  void handle(const InputEvent& event);

  // Every tool of the registry with each of its presets, in registry order.
  std::vector<ToolChoice> toolChoices() const;
  // The current choice (an index into toolChoices()) and its entry.
  std::size_t choiceIndex() const { return choice_; }
  ToolChoice choice() const;
  // Picks a choice; out-of-range indices are ignored.
  void setChoice(std::size_t index);
  void undo();
  void redo();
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

  // Paper mode: on or off (entering it makes the camera the paper camera and picks the auto
  // tool). `clockMs` is the input clock.
  bool paperMode() const { return paper_.enabled(); }
  void setPaperMode(bool on, double clockMs);
  // Starts an animated page turn (the panel's buttons), in paper mode.
  void turnPage(PageAction action);
  // Opens page `number` of the sketchbook (page_leaf), shown as it was left.
  void openPage(int number);
  // Advances paper mode's animations (page turns, the automatic rotation) to the input clock, and
  // records the settling of a wet curve that connects once it has dried (an ink_dry command), so
  // that the connection shows when it happens rather than at the next event.
  void tick(double clockMs);
  // What paper mode draws over the frame (empty outside it).
  PaperOverlay paperOverlay() const { return paper_.overlay(camera_, document_); }

 private:
  enum class Drag { None, Stroke, Orbit, Pan };
  // The start of a stroke event for the current choice (tool, options, modifiers; no points).
  session::StrokeEvent strokeHeader(const std::vector<std::string>& modifiers) const;
  // Submits the view camera if the session has not seen it; false when it was rejected.
  bool syncCamera(double atMs);
  // The session time of the latest input event (for commands from the panel's buttons).
  double nowMs();
  // The fewest distinct positions the current tool takes in a stroke (1: it reads taps).
  std::size_t minStrokePositions() const;
  // Submits ink_dry when the wet curve names curves to connect to and has dried by the session
  // time of `clockMs` (not after an undo: the session then lets it dry unconnected).
  void settleInk(double clockMs);

  DocumentController& document_;
  view::Camera camera_;
  PaperMode paper_;
  std::size_t choice_ = 0;
  Drag drag_ = Drag::None;
  Vec2 last_ = Vec2::Zero();
  std::unique_ptr<session::LiveStroke> live_;  // the stroke being drawn
  double lastInputMs_ = 0.0;                   // the input clock at the latest input event
  double strokeStartMs_ = 0.0;                 // the input clock at the stroke's first sample
  double strokeSessionMs_ = 0.0;               // the same moment in session time
  document::EngineDataPtr settleChecked_;      // the wet state settleInk() last found dried
};

}  // namespace skein::app
