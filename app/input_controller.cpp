#include "input_controller.h"

#include "skein/error.h"
#include "skein/session/auto_tumble_events.h"
#include "skein/tools/gestures/auto_tool.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/skip/scaffolds.h"
#include "skein/tools/skip/segment_pick.h"
#include "skein/tools/skip/skip_tool.h"
#include "skein/tools/solid/surface_pick.h"
#include "skein/view/framing.h"
#include "skein/view/navigation.h"

#include <algorithm>
#include <cmath>

namespace skein::app {
namespace {

std::vector<std::string> modifierNames(const Modifiers& m) {
  std::vector<std::string> names;
  if (m.shift) {
    names.emplace_back("shift");
  }
  if (m.ctrl) {
    names.emplace_back("ctrl");
  }
  if (m.alt) {
    names.emplace_back("alt");
  }
  if (m.space) {
    names.emplace_back("space");
  }
  return names;
}

// True when a press at `pressAt`, the stroke's samples and the release at `releaseAt` all lie
// within kClickPx of the press: a click, not a drag.
constexpr double kClickPx = 3.0;
bool isClick(const document::Stroke& stroke, const Vec2& pressAt, const Vec2& releaseAt) {
  if ((releaseAt - pressAt).norm() >= kClickPx) {
    return false;
  }
  return std::all_of(stroke.points.begin(), stroke.points.end(),
                     [&pressAt](const document::StrokePoint& p) {
                       return (p.position - pressAt).norm() < kClickPx;
                     });
}

}  // namespace

InputController::InputController(DocumentController& document) : document_(document) {
  const session::Session& s = document_.session();
  camera_ = s.hasCamera() ? s.camera() : view::frameBounds(s.rayScene().bounds(), 1280, 800);
}

void InputController::setViewport(int width, int height) {
  if (width > 0 && height > 0) {
    camera_.width = width;
    camera_.height = height;
  }
}

view::Camera InputController::viewCamera() const {
  return camera_;
}

bool InputController::syncCamera(double atMs) {
  const session::Session& s = document_.session();
  if (s.hasCamera() && s.camera() == camera_) {
    return true;
  }
  return document_.submit(session::CameraEvent{camera_, atMs});
}

bool InputController::makeVolumeAt(const Vec2& pixel, double inputMs) {
  const std::optional<document::Id> surface =
      tools::solid::surfaceAt(document_.session().document(), camera_, pixel);
  if (!surface) {
    return false;
  }
  const double at = document_.sessionTime(inputMs);
  if (syncCamera(at)) {
    document_.submit(session::CommandEvent{"make_volume", {{"surface", *surface}}, at});
  }
  return true;
}

std::vector<ToolChoice> InputController::toolChoices() const {
  const session::Session& s = document_.session();
  const tools::ToolContext context = s.toolContext(camera_);
  std::vector<ToolChoice> out;
  for (const tools::Tool* tool : s.tools().tools()) {
    for (const tools::ToolPreset& p : tool->presets(context)) {
      out.push_back({std::string(tool->name()), p.label, p.options});
    }
  }
  return out;
}

std::size_t InputController::choiceIndex() const {
  if (choiceTool_.empty()) {
    return choice_;
  }
  const std::vector<ToolChoice> all = toolChoices();
  if (choice_ < all.size() && all[choice_].tool == choiceTool_ &&
      all[choice_].label == choiceLabel_) {
    return choice_;
  }
  // The list changed: the same tool and preset, else the tool's first preset.
  std::optional<std::size_t> sameTool;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].tool == choiceTool_ && all[i].label == choiceLabel_) {
      return i;
    }
    if (all[i].tool == choiceTool_ && !sameTool) {
      sameTool = i;
    }
  }
  return sameTool.value_or(choice_);
}

ToolChoice InputController::choice() const {
  const std::vector<ToolChoice> all = toolChoices();
  const std::size_t i = choiceIndex();
  return i < all.size() ? all[i] : ToolChoice{};
}

void InputController::selectChoice(std::size_t index, const std::vector<ToolChoice>& all) {
  choice_ = index;
  if (index < all.size()) {
    choiceTool_ = all[index].tool;
    choiceLabel_ = all[index].label;
  }
}

void InputController::setChoice(std::size_t index, bool tumble) {
  const std::vector<ToolChoice> all = toolChoices();
  if (index >= all.size()) {
    return;
  }
  const bool changed = index != choiceIndex();
  selectChoice(index, all);
  if (changed && tumble) {
    startAutoTumble(all[index].tool, all[index].options);
  }
}

void InputController::setAutoTumble(bool on) {
  autoTumble_ = on;
  if (!on) {
    tumblePath_.clear();
  }
}

std::size_t InputController::startAutoTumble(const std::string& tool,
                                             const nlohmann::json& options) {
  tumblePath_.clear();
  if (!autoTumble_ || paper_.enabled() || drag_ != Drag::None) {
    return 0;
  }
  try {
    const session::Session& s = document_.session();
    // Nothing to do (and no camera event) without a surface or when the view is good already.
    const tools::Tool& t = s.tools().get(tool);
    const std::optional<double> now =
        t.sketchability(s.toolContext(camera_), *tools::parseToolOptions(t, options));
    if (!now || *now > view::AutoTumbleOptions{}.targetSketchability) {
      return 0;
    }
    // The path starts from the camera the user sees: the session must have it.
    if (!s.hasCamera() || !(s.camera() == camera_)) {
      if (!syncCamera(nowMs())) {
        return 0;
      }
    }
    for (const session::CameraEvent& e : session::autoTumbleEvents(s, tool, options).events) {
      tumblePath_.push_back(e.camera);
    }
  } catch (const InputError&) {
    tumblePath_.clear();  // a tool or options the session does not know: no tumble
  }
  return tumblePath_.size();
}

SketchSurfaceView InputController::sketchSurface() const {
  const ToolChoice c = choice();
  const session::Session& s = document_.session();
  try {
    const tools::Tool& tool = s.tools().get(c.tool);
    const tools::OptionsPtr options = tools::parseToolOptions(tool, choiceOptions());
    const tools::ToolContext context = s.toolContext(camera_);
    return sketchSurfaceView(tool.guides(context, *options), tool.surfaceFill(context, *options),
                             tool.sketchability(context, *options));
  } catch (const InputError&) {
    return {};
  }
}

nlohmann::json InputController::choiceOptions() const {
  const ToolChoice c = choice();
  nlohmann::json options = c.options;
  if (c.tool == "auto" && autoEpipolar_) {
    options["method"] = "epipolar";
  }
  return options;
}

std::vector<Polyline3> InputController::sketchGuides() const {
  const session::Session& s = document_.session();
  try {
    const tools::Tool& tool = s.tools().get(choice().tool);
    return tool.guides(s.toolContext(camera_), *tools::parseToolOptions(tool, choiceOptions()));
  } catch (const InputError&) {
    return {};
  }
}

std::vector<Vec3> InputController::sketchMarkers() const {
  const session::Session& s = document_.session();
  try {
    const tools::Tool& tool = s.tools().get(choice().tool);
    return tool.markers(s.toolContext(camera_), *tools::parseToolOptions(tool, choiceOptions()));
  } catch (const InputError&) {
    return {};
  }
}

session::StrokeEvent InputController::strokeHeader(
    const std::vector<std::string>& modifiers) const {
  const ToolChoice c = choice();
  session::StrokeEvent e;
  e.tool = c.tool;
  e.options = choiceOptions();
  e.stroke.modifiers = modifiers;
  return e;
}

std::vector<std::string> InputController::strokeModifiers(const Modifiers& modifiers) const {
  std::vector<std::string> names = modifierNames(modifiers);
  if (skipTool() && modifiers.space) {
    // The space bar held with the skip tool: the stroke ignores the geometry (as it gives the
    // shell tool's planar reading), so the event names the skip tool's modifier instead.
    std::replace(names.begin(), names.end(), std::string("space"),
                 std::string(tools::skip::kNoIntersectModifier));
  }
  return names;
}

std::vector<Vec2> InputController::strokePixels() const {
  std::vector<Vec2> pixels;
  if (drag_ == Drag::Stroke && live_) {
    for (const document::StrokePoint& p : live_->event().stroke.points) {
      pixels.push_back(p.position);
    }
  }
  return pixels;
}

tools::Preview InputController::strokePreview() const {
  if (drag_ != Drag::Stroke || !live_) {
    return {};
  }
  return live_->preview();
}

std::size_t InputController::minStrokePositions() const {
  try {
    return document_.session().tools().get(choice().tool).minStrokePositions();
  } catch (const InputError&) {
    return 2;
  }
}

double InputController::nowMs() {
  return document_.sessionTime(lastInputMs_);
}

void InputController::addLayer() {
  const document::Document& doc = document_.session().document();
  std::size_t n = doc.layers.size() + 1;
  while (doc.hasLayer("layer " + std::to_string(n))) {
    ++n;
  }
  const std::string name = "layer " + std::to_string(n);
  if (document_.submit(session::CommandEvent{"add_layer", {{"layer", name}}, nowMs()})) {
    document_.submit(session::CommandEvent{"set_drawing_layer", {{"layer", name}}, nowMs()});
  }
}

void InputController::undo() {
  if (document_.session().canUndo()) {
    document_.submit(session::CommandEvent{"undo", nlohmann::json::object(), nowMs()});
  }
}

void InputController::redo() {
  if (document_.session().canRedo()) {
    document_.submit(session::CommandEvent{"redo", nlohmann::json::object(), nowMs()});
  }
}

void InputController::setPaperMode(bool on, double clockMs) {
  if (on == paper_.enabled() || drag_ != Drag::None) {
    return;
  }
  if (on) {
    paper_.enter(camera_, document_, clockMs);
    const std::vector<ToolChoice> choices = toolChoices();
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (choices[i].tool == "auto") {
        selectChoice(i, choices);  // gestures and ink on the page
        break;
      }
    }
  } else {
    paper_.leave(camera_, document_, clockMs);
  }
}

void InputController::turnPage(PageAction action) {
  if (paper_.enabled() && drag_ == Drag::None) {
    paper_.startTurn(action, camera_, document_, lastInputMs_);
  }
}

void InputController::openPage(int number) {
  if (drag_ == Drag::None && !paper_.busy() &&
      document_.submit(session::CommandEvent{"page_leaf", {{"page", number}}, nowMs()})) {
    showOpenedPage(camera_, document_, lastInputMs_);
  }
}

void InputController::tick(double clockMs) {
  if (drag_ != Drag::None) {
    return;
  }
  if (!tumblePath_.empty()) {
    // One camera of the path a frame, recorded as it is shown.
    camera_ = tumblePath_.front();
    tumblePath_.pop_front();
    if (!syncCamera(document_.sessionTime(clockMs))) {
      tumblePath_.clear();
    }
    return;
  }
  paper_.tick(clockMs, camera_, document_);
  settleInk(clockMs);
}

void InputController::settleInk(double clockMs) {
  const session::Session& s = document_.session();
  const document::EngineDataPtr state = s.document().toolState.find(tools::ink::kWetCurveKey);
  const auto* wet = s.document().toolState.get<tools::ink::WetCurve>(tools::ink::kWetCurveKey);
  if (wet == nullptr || wet->connectable.empty() || state == settleChecked_ || s.canRedo()) {
    return;
  }
  const double at = document_.sessionTime(clockMs);
  if (!tools::ink::wetCurveDriedBy(s.document(), at)) {
    return;
  }
  settleChecked_ = state;  // checked once: it connects or it does not
  if (tools::ink::settleWetCurve(s.document())) {
    document_.submit(session::CommandEvent{"ink_dry", nlohmann::json::object(), at});
  }
}

void InputController::tumbleToNewMethod(const document::EngineDataPtr& before) {
  const document::EngineDataPtr now =
      document_.session().document().toolState.find(tools::gestures::kMethodKey);
  if (now == before || now == nullptr) {
    return;
  }
  const auto* m = document_.session().document().toolState.get<tools::gestures::Method>(
      tools::gestures::kMethodKey);
  if (m != nullptr) {
    startAutoTumble(m->tool, m->options);
  }
}

void InputController::appendLift(const InputEvent& e) {
  if (!live_ || live_->event().stroke.points.empty()) {
    return;
  }
  const document::StrokePoint& last = live_->event().stroke.points.back();
  const double t = std::max(0.0, e.timeMs - strokeStartMs_);
  // A release with no motion since the last sample is a sample of its own only after a rest:
  // within kLiftWithMotionMs it is the end of that motion (a flick leaves the paper moving).
  if (e.position == last.position && t - last.timeMs < kLiftWithMotionMs) {
    return;
  }
  const document::StrokePoint lift{e.position, std::max(t, last.timeMs), e.pressure, e.tilt};
  live_->extend(std::span(&lift, 1));
}

bool InputController::skipTool() const {
  return choice().tool == "skip";
}

bool InputController::skipWheelWhileDrawing(double scroll) {
  if (!live_ || live_->event().tool != "skip" || live_->event().stroke.points.empty() ||
      scroll == 0.0) {
    return false;
  }
  nlohmann::json options = live_->event().options;
  if (!options.is_object()) {
    options = nlohmann::json::object();
  }
  nlohmann::json& steps = options["depth_steps"];
  if (!steps.is_array()) {
    steps = nlohmann::json::array();
  }
  steps.push_back({live_->event().stroke.points.size() - 1, scroll > 0.0 ? 1 : -1});
  try {
    return live_->setOptions(options);
  } catch (const InputError&) {
    return false;
  }
}

bool InputController::skipClick(const Vec2& pixel, const Modifiers& modifiers, double inputMs) {
  const double at = document_.sessionTime(inputMs);
  const session::Session& s = document_.session();
  if (modifiers.shift) {
    // Shift-click on a transient (or a curve's tube) removes it.
    if (!tools::skip::scaffoldAt(s.toolContext(camera_), pixel)) {
      return false;
    }
    return syncCamera(at) && document_.submit(session::CommandEvent{
                                 "remove_transient", {{"at", {pixel.x(), pixel.y()}}}, at});
  }
  if (modifiers.ctrl) {
    // Ctrl-click on a surface (or anywhere in an empty scene) places a transient sphere.
    const bool empty = s.rayScene().bounds().empty();
    if (!empty && !s.rayScene().firstHit(camera_.rayThroughPixel(pixel))) {
      return false;
    }
    return syncCamera(at) && document_.submit(session::CommandEvent{
                                 "add_transient", {{"at", {pixel.x(), pixel.y()}}}, at});
  }
  const std::optional<tools::skip::SegmentPick> pick =
      tools::skip::pickSegment(s.document(), camera_, pixel);
  if (!pick) {
    return false;
  }
  return document_.submit(session::CommandEvent{
      "skip_depth", {{"curve", pick->curve}, {"segment", pick->segment}, {"step", 1}}, at});
}

std::vector<InputController::ScaffoldItem> InputController::scaffolds() const {
  std::vector<ScaffoldItem> out;
  for (const document::Layer& layer : document_.session().document().layers) {
    for (const document::Volume& v : layer.volumes) {
      if (!tools::skip::isScaffold(v)) {
        continue;
      }
      ScaffoldItem item{v.id, *v.data.get<std::string>(tools::skip::kScaffoldKey), v.id};
      item.label += "  " + item.type;
      if (const auto* source = v.data.get<std::string>("skip.transient_source")) {
        item.label += " " + *source;
      }
      if (const auto* tube = v.data.get<tools::skip::TubeRecord>("skip.tube")) {
        item.label += " of " + tube->curve;
      }
      out.push_back(std::move(item));
    }
  }
  return out;
}

std::vector<InputController::CurveItem> InputController::curves() const {
  std::vector<CurveItem> out;
  for (const document::Layer& layer : document_.session().document().layers) {
    for (const document::Curve& c : layer.curves) {
      out.push_back({c.id, c.id + "  " + c.tool});
    }
  }
  return out;
}

bool InputController::removeScaffold(const document::Id& id, double inputMs) {
  return document_.submit(
      session::CommandEvent{"remove_transient", {{"id", id}}, document_.sessionTime(inputMs)});
}

bool InputController::tubeFromCurve(const document::Id& curve, double radius, double inputMs) {
  nlohmann::json args = {{"curve", curve}};
  if (radius > 0.0) {
    args["radius"] = radius;
  }
  return document_.submit(
      session::CommandEvent{"curve_to_geometry", std::move(args), document_.sessionTime(inputMs)});
}

bool InputController::skipWheelOverTransient(const Vec2& pixel, double scroll, double inputMs) {
  if (scroll == 0.0 || !skipTool()) {
    return false;
  }
  const session::Session& s = document_.session();
  const std::optional<document::Id> id = tools::skip::scaffoldAt(s.toolContext(camera_), pixel);
  const document::Volume* v = id ? s.document().findVolume(*id) : nullptr;
  const auto* type = v == nullptr ? nullptr : v->data.get<std::string>(tools::skip::kScaffoldKey);
  if (type == nullptr || *type != tools::skip::kTransientType) {
    return false;
  }
  const double at = document_.sessionTime(inputMs);
  return document_.submit(session::CommandEvent{
      "scale_transient", {{"id", *id}, {"factor", std::pow(1.1, scroll)}}, at});
}

bool InputController::navigating() const {
  return tumbling() || drag_ == Drag::Tumble || drag_ == Drag::DollyZoom || drag_ == Drag::Pan;
}

void InputController::handle(std::span<const InputEvent> events) {
  std::vector<document::StrokePoint> run;
  std::size_t i = 0;
  while (i < events.size()) {
    if (drag_ != Drag::Stroke || !live_ || events[i].kind != InputEvent::Kind::MouseMove) {
      handle(events[i]);
      ++i;
      continue;
    }
    // The same as handle() of each MouseMove while drawing, with one extend() for them all.
    run.clear();
    for (; i < events.size() && events[i].kind == InputEvent::Kind::MouseMove; ++i) {
      const InputEvent& e = events[i];
      lastInputMs_ = std::max(lastInputMs_, e.timeMs);
      last_ = e.position;
      run.push_back({e.position, std::max(0.0, e.timeMs - strokeStartMs_), e.pressure, e.tilt});
    }
    live_->extend(run);
  }
}

void InputController::handle(const InputEvent& e) {
  using Kind = InputEvent::Kind;
  lastInputMs_ = std::max(lastInputMs_, e.timeMs);
  if (drag_ == Drag::None) {
    if (e.kind == Kind::MouseDown || e.kind == Kind::Scroll) {
      tumblePath_.clear();  // the user takes over: the tumble stops where it is
    }
    if (e.kind == Kind::Key && e.key == 'p' && !e.modifiers.ctrl) {
      setPaperMode(!paper_.enabled(), e.timeMs);
      return;
    }
    if (paper_.handle(e, camera_, document_)) {
      return;  // paper navigation, a page turn, or a paper key
    }
  }
  switch (e.kind) {
    case Kind::MouseDown:
      if (drag_ != Drag::None) {
        return;
      }
      last_ = e.position;
      ctrlClickAt_.reset();
      leftPressAt_.reset();
      if (e.button == MouseButton::Left) {
        leftPressAt_ = e.position;
      }
      if (e.button == MouseButton::Left && e.modifiers.ctrl && !e.modifiers.alt) {
        ctrlClickAt_ = e.position;
      }
      if (e.button == MouseButton::Left && !e.modifiers.alt) {
        drag_ = Drag::Stroke;
        strokeStartMs_ = e.timeMs;
        strokeSessionMs_ = document_.sessionTime(e.timeMs);
        // The tool previews the stroke as it is drawn, seen by the camera the user looks through.
        session::StrokeEvent header = strokeHeader(strokeModifiers(e.modifiers));
        header.atMs = strokeSessionMs_;
        // Ctrl + a drag from a surface extrudes it along the stroke (a click makes its volume).
        if (ctrlClickAt_ &&
            tools::solid::surfaceAt(document_.session().document(), camera_, e.position)) {
          header.tool = "extrude";
          header.options = nlohmann::json::object();
        }
        if (!document_.beginStroke(header, camera_, live_)) {
          drag_ = Drag::None;  // the tool cannot start here; the status line says why
          break;
        }
        const document::StrokePoint first{e.position, 0.0, e.pressure, e.tilt};
        live_->extend(std::span(&first, 1));
      } else if (e.button == MouseButton::Middle ||
                 (e.button == MouseButton::Right && e.modifiers.shift)) {
        drag_ = Drag::Pan;
      } else if (e.modifiers.ctrl) {
        drag_ = Drag::DollyZoom;
      } else {
        drag_ = Drag::Tumble;
      }
      break;
    case Kind::MouseMove: {
      const Vec2 from = last_;
      const Vec2 delta = e.position - last_;
      last_ = e.position;
      if (drag_ == Drag::Stroke && live_) {
        const document::StrokePoint p{e.position, std::max(0.0, e.timeMs - strokeStartMs_),
                                      e.pressure, e.tilt};
        live_->extend(std::span(&p, 1));
      } else if (drag_ == Drag::Tumble) {
        camera_ = view::trackball(camera_, from, e.position);
      } else if (drag_ == Drag::DollyZoom) {
        camera_ = view::dollyZoomDrag(camera_, delta.y());
      } else if (drag_ == Drag::Pan) {
        camera_ = view::pan(camera_, delta.x(), delta.y());
      }
      break;
    }
    case Kind::MouseUp:
      // A click (no motion) with the skip tool: a segment's depth, or a transient.
      if (drag_ == Drag::Stroke && leftPressAt_ && live_ && live_->event().tool == "skip" &&
          isClick(live_->event().stroke, *leftPressAt_, e.position) &&
          skipClick(*leftPressAt_, e.modifiers, e.timeMs)) {
        drag_ = Drag::None;
        live_.reset();
        ctrlClickAt_.reset();
        leftPressAt_.reset();
        break;
      }
      // A Ctrl-click (no motion) on a surface makes its volume instead of a stroke.
      if (ctrlClickAt_ && (drag_ == Drag::Stroke || drag_ == Drag::None) &&
          (e.position - *ctrlClickAt_).norm() < 1.0 &&
          (!live_ || live_->event().stroke.distinctPositions().size() <= 1) &&
          makeVolumeAt(*ctrlClickAt_, e.timeMs)) {
        drag_ = Drag::None;
        live_.reset();
        ctrlClickAt_.reset();
        break;
      }
      if (drag_ == Drag::Stroke) {
        drag_ = Drag::None;
        appendLift(e);
        // A stroke is drawn in the camera the user sees, or not at all.
        // The camera was set before the stroke began: its event takes the stroke's time.
        // A click is no curve; it is a stroke only for a tool that reads taps.
        if (live_ && live_->event().stroke.distinctPositions().size() >= minStrokePositions() &&
            syncCamera(strokeSessionMs_)) {
          const session::StrokeEvent event = live_->event();
          const document::EngineDataPtr method =
              document_.session().document().toolState.find(tools::gestures::kMethodKey);
          document_.submit(event, live_.get());
          tumbleToNewMethod(method);
        }
        live_.reset();
      } else if (drag_ != Drag::None) {
        drag_ = Drag::None;
        syncCamera(document_.sessionTime(e.timeMs));
      }
      break;
    case Kind::Scroll:
      // With the skip tool the wheel steps the depth while drawing, and scales a transient.
      if (drag_ == Drag::Stroke && live_ && live_->event().tool == "skip") {
        skipWheelWhileDrawing(e.scroll);
        break;
      }
      if (drag_ == Drag::None && skipWheelOverTransient(last_, e.scroll, e.timeMs)) {
        break;
      }
      camera_ = view::dolly(camera_, e.scroll);
      syncCamera(document_.sessionTime(e.timeMs));
      break;
    case Kind::Key:
      if (e.modifiers.ctrl && (e.key == 'y' || (e.key == 'z' && e.modifiers.shift))) {
        redo();
      } else if (e.modifiers.ctrl && e.key == 'z') {
        undo();
      } else if (e.modifiers.ctrl && e.key == 's') {
        document_.save();
      } else if (!e.modifiers.ctrl && e.key == 'e') {
        autoEpipolar_ = !autoEpipolar_;
      } else if (!e.modifiers.ctrl && (e.key == ']' || e.key == '[')) {
        // The next or previous choice (beyond the nine of the number keys), wrapping around.
        const std::size_t n = toolChoices().size();
        if (n > 0) {
          selectChoice((std::min(choiceIndex(), n - 1) + (e.key == ']' ? 1 : n - 1)) % n,
                       toolChoices());
        }
      } else if (!e.modifiers.ctrl && e.key >= '1' && e.key <= '9') {
        setChoice(static_cast<std::size_t>(e.key - '1'));
      } else if (!e.modifiers.ctrl && e.key == 'a') {
        setAutoTumble(!autoTumble_);
      } else if (!e.modifiers.ctrl && e.key == 'l') {
        addLayer();
      }
      break;
  }
}

}  // namespace skein::app
