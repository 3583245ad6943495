#pragma once
// Paper mode (2D sketching, ILoveSketch's "pen-and-paper like interaction"): the page seen from
// above as a sheet of paper, with the pin of combined zoom-and-rotation (a crosshair near the
// upper-left corner), the orientation indicator (a grey triangle in that corner), animated page
// turns dragged from the page's corners (Fig. 3) or started by keys, and the automatic paper
// rotation animated when the session says it is due. Everything it changes reaches the document
// as events: camera events for navigation and rotation, sketchbook commands for pages. It holds
// no GL and no window; the app draws its shapes().
//
// Input in paper mode (the controller gives every event to handle() first):
//   left drag from the bottom-right corner: flip the page (turn it back); from the top-right
//   corner: tear it off; from the bottom-left corner: leaf back. Released before a third of the
//   way, the page falls back. Any other left drag draws.
//   right drag (or alt + left): zoom-and-rotate about the pin; shift + right, middle drag (or
//   alt + shift + left): pan; wheel: zoom about the pin.
//   keys: f flip, t tear, b leaf back, n leaf forward, r automatic rotation on/off, o upright.
#include "document_controller.h"
#include "input_event.h"

#include "skein/render/render_style.h"
#include "skein/session/auto_rotation.h"
#include "skein/types.h"
#include "skein/view/camera.h"
#include "skein/view/paper_view.h"

#include <optional>
#include <string>
#include <vector>

namespace skein::app {

// A 2D shape drawn over the frame, in viewport pixels (y down).
struct PaperShape {
  std::vector<Vec2> points;
  render::Color color{0.0f, 0.0f, 0.0f, 1.0f};
  bool filled = false;  // a filled convex polygon, else a polyline
  bool closed = false;  // a polyline: join the last point to the first
  float width = 1.5f;   // a polyline's width, pixels
  bool onTop = false;   // drawn over the app's panel too (a turning sheet), else under it
};

// What paper mode draws over the frame.
struct PaperOverlay {
  std::vector<PaperShape> shapes;  // in order
  std::string label;               // "page 2 of 3", drawn at labelPx
  Vec2 labelPx{0.0, 0.0};
};

// The page [lo, hi] folded along the perpendicular bisector of `corner` and `pointer`: `lifted`
// is the part on the corner's side (the page lifted off what lies beneath), `flap` that part
// mirrored across the fold (the back of the page lying over the rest), `fold` the fold's ends on
// the page's border. All empty when the pointer is at the corner.
struct PageFold {
  std::vector<Vec2> lifted;
  std::vector<Vec2> flap;
  std::vector<Vec2> fold;
};
PageFold foldPage(const Vec2& lo, const Vec2& hi, const Vec2& corner, const Vec2& pointer);

// The parts of the polyline `line` inside the convex polygon `convex` (either orientation), in
// order: each a polyline of at least 2 points. Empty when `convex` has fewer than 3 points.
std::vector<std::vector<Vec2>> clipToConvex(const std::vector<Vec2>& line,
                                            const std::vector<Vec2>& convex);

// What a page turn does when it completes.
enum class PageAction { Flip, Tear, LeafBack, LeafForward };

struct PaperModeOptions {
  double cornerPx = 80.0;           // a drag starting this close to a page corner turns the page
  double commitFraction = 1.0 / 3;  // ... and completes when released this far (of the diagonal)
  double turnMs = 380.0;            // a page turn started by a key
  double settleMs = 180.0;          // the rest of a turn after release, or its fall back
  double rotateMs = 600.0;          // the automatic rotation's animation
  double zoomPerStep = 0.9;         // scale factor per wheel step (< 1: a step away zooms in)
  view::PaperNavigationOptions navigation;
  session::AutoRotationOptions autoRotation;
};

class PaperMode {
 public:
  explicit PaperMode(PaperModeOptions options = {}) : options_(std::move(options)) {}

  bool enabled() const { return enabled_; }
  // Turns paper mode on: the camera becomes the paper camera (kept when it already looks down at
  // the page; else the page centred at the camera's target, 2.5 page units high) and is
  // submitted.
  void enter(view::Camera& camera, DocumentController& doc, double clockMs);
  // Turns paper mode off, finishing any animation first (its event is submitted).
  void leave(view::Camera& camera, DocumentController& doc, double clockMs);

  // Handles an input event in paper mode; true when it used it (the controller then does not).
  bool handle(const InputEvent& e, view::Camera& camera, DocumentController& doc);
  // Advances the animations to `clockMs` (the input clock), submitting the event of one that
  // completes, and starts the automatic rotation when the session says it is due.
  void tick(double clockMs, view::Camera& camera, DocumentController& doc);
  // Starts an animated page turn (the keys). A command that would fail (a blank page to flip) is
  // submitted at once, so that the status line says why, and nothing moves.
  void startTurn(PageAction action, const view::Camera& camera, DocumentController& doc,
                 double clockMs);
  // True while a page turn or a rotation is animating, or a paper drag is under way.
  bool busy() const;

  // The pin, the orientation indicator, the corners to grab, the page turn under way (with the
  // curves of the page beneath it, as that page will open, where the sheet is lifted).
  PaperOverlay overlay(const view::Camera& camera, const DocumentController& doc) const;

 private:
  enum class Drag { None, Turn, ZoomRotate, Pan };
  struct Turn {
    PageAction action = PageAction::Flip;
    Vec2 corner{0.0, 0.0};
    Vec2 pointer{0.0, 0.0};  // now
    Vec2 from{0.0, 0.0};     // where the animation started
    Vec2 to{0.0, 0.0};       // where it ends
    double startMs = 0.0;
    double durationMs = 0.0;
    bool animating = false;  // false while dragged
    bool commit = false;     // submit the command at the end
  };
  struct Rotation {
    session::AutoRotation target;
    double startMs = 0.0;
  };
  void finishRotation(view::Camera& camera, DocumentController& doc, double clockMs);

  PaperModeOptions options_;
  bool enabled_ = false;
  Drag drag_ = Drag::None;
  Vec2 last_{0.0, 0.0};
  double clockMs_ = 0.0;
  std::optional<Turn> turn_;
  std::optional<Rotation> rotation_;
};

// The sketchbook command of a page action, as an event at session time `atMs`.
session::CommandEvent pageCommand(PageAction action, double atMs);

// The viewport corner a page action is dragged from: bottom right (flip, leaf forward), top right
// (tear), bottom left (leaf back).
Vec2 cornerOf(PageAction action, const view::Camera& camera);

// Where a page turn from `corner` ends: the fold lies beyond the opposite corner.
Vec2 farPoint(const Vec2& corner, const view::Camera& camera);

// After a page opened: shows it as it was left (sketchbook::currentPageCamera), recorded as a
// camera event; a page never seen before keeps the view.
void showOpenedPage(view::Camera& camera, DocumentController& doc, double clockMs);

// Submits `camera` as a camera event at input clock `clockMs`, unless the session has it already.
void submitCamera(const view::Camera& camera, DocumentController& doc, double clockMs);

}  // namespace skein::app
