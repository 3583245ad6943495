// The desktop app's window, input callbacks, panel and frame loop. The only translation unit
// that includes GLFW and ImGui.
#include "app.h"

#include "axis_widget_view.h"
#include "document_controller.h"
#include "input_controller.h"
#include "input_script.h"
#include "patch_command.h"
#include "x11_event_times.h"

#include "skein/error.h"
#include "skein/io/model_export.h"
#include "skein/render/renderer.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/sketchbook/sketchbook.h"

#include <epoxy/gl.h>
// epoxy first: it replaces the system GL header that GLFW would include.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_internal.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <future>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace skein::app {
namespace {

struct WindowState {
  InputController* input = nullptr;
  GLFWwindow* window = nullptr;
  DocumentController* document = nullptr;
  UnsavedOnQuit unsavedOnQuit = UnsavedOnQuit::Ask;
  bool askingToQuit = false;  // the quit prompt is up: the window stays open until it is answered
  // Each pointer event's own position and time, from the X server (x11_event_times.h); null
  // without X11, where the events' times are those of the poll.
  X11EventTimes* eventTimes = nullptr;
  // Where the last pointer event put the cursor (window coordinates).
  std::optional<Vec2> cursor;
  double lastPointerMs = -std::numeric_limits<double>::infinity();
  // The input events the callbacks took, in order, for the frame loop to hand to the input
  // controller (not handled inside the callbacks: the document may be busy then).
  std::vector<InputEvent> queue;
  bool closeWhenIdle = false;  // the close button while the document was busy
};

// The modal prompts: at most one is open at a time.
struct Prompts {
  std::optional<std::filesystem::path> replace;  // confirm replacing this file on save
  bool quitAfterSave = false;                    // the replace prompt came from the quit prompt
};

// A position in window coordinates in framebuffer pixels (they differ on HiDPI screens).
Vec2 framebufferPixels(GLFWwindow* window, const Vec2& at) {
  int ww = 1;
  int wh = 1;
  int fw = 1;
  int fh = 1;
  glfwGetWindowSize(window, &ww, &wh);
  glfwGetFramebufferSize(window, &fw, &fh);
  return {at.x() * fw / std::max(ww, 1), at.y() * fh / std::max(wh, 1)};
}

// True when `at` (window coordinates) is over one of the panels or prompts the last frame drew,
// or a modal prompt is up: the pointer's events there are the panel's, not the sketch's. Decided
// by the event's own position, not by where the pointer was at the last frame.
bool overPanel(const Vec2& at) {
  if (ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel)) {
    return true;
  }
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  const ImVec2 p(static_cast<float>(at.x()), static_cast<float>(at.y()));
  return std::any_of(g.Windows.begin(), g.Windows.end(), [&p](const ImGuiWindow* w) {
    return w->WasActive && !w->Hidden && (w->Flags & ImGuiWindowFlags_NoInputs) == 0 &&
           w->Rect().Contains(p);
  });
}

Modifiers modifiersOf(int mods) {
  return {(mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_ALT) != 0};
}

Modifiers currentModifiers(GLFWwindow* w) {
  auto down = [w](int a, int b) {
    return glfwGetKey(w, a) == GLFW_PRESS || glfwGetKey(w, b) == GLFW_PRESS;
  };
  return {down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT),
          down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL),
          down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT), glfwGetKey(w, GLFW_KEY_SPACE) == GLFW_PRESS};
}

double nowMs() {
  return glfwGetTime() * 1000.0;
}

WindowState& stateOf(GLFWwindow* w) {
  return *static_cast<WindowState*>(glfwGetWindowUserPointer(w));
}

// A pointer event as the X server recorded it (its own position and time), or nullopt.
std::optional<PointerEventTime> recorded(GLFWwindow* w, PointerEventTime::Kind kind, int button,
                                         double x = 0.0, double y = 0.0) {
  X11EventTimes* times = stateOf(w).eventTimes;
  return times != nullptr ? times->next(kind, button, x, y) : std::nullopt;
}

// The time of a pointer event: the server's, or now (the poll's) when it has none; never before
// the pointer event before.
double pointerTime(GLFWwindow* w, const std::optional<PointerEventTime>& event) {
  WindowState& s = stateOf(w);
  s.lastPointerMs = std::max(s.lastPointerMs, event ? event->timeMs : nowMs());
  return s.lastPointerMs;
}

// Where a button or wheel event happened: its own position when recorded, else the last motion's
// (asked of the window system only before the first).
Vec2 eventPosition(GLFWwindow* w, const std::optional<PointerEventTime>& event) {
  WindowState& s = stateOf(w);
  if (event) {
    s.cursor = Vec2(event->x, event->y);
  } else if (!s.cursor) {
    double x = 0;
    double y = 0;
    glfwGetCursorPos(w, &x, &y);
    s.cursor = Vec2(x, y);
  }
  return *s.cursor;
}

// GLFW's pointer callbacks run when the frame polls; each is given its event's own position and
// the server's time of it (recorded()), so a slow frame delays a sample but never moves it or
// restamps it. A press over a panel, by its own position, is the panel's. The events are queued
// (WindowState::queue) and handed over by the frame loop, in order.
void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  InputEvent e;
  e.kind = action == GLFW_PRESS ? InputEvent::Kind::MouseDown : InputEvent::Kind::MouseUp;
  const int xButton = button == GLFW_MOUSE_BUTTON_RIGHT    ? 3
                      : button == GLFW_MOUSE_BUTTON_MIDDLE ? 2
                                                           : 1;
  const auto event = recorded(
      w, action == GLFW_PRESS ? PointerEventTime::Kind::Press : PointerEventTime::Kind::Release,
      xButton);
  const Vec2 at = eventPosition(w, event);
  const double t = pointerTime(w, event);
  if (e.kind == InputEvent::Kind::MouseDown && overPanel(at)) {
    return;
  }
  e.button = button == GLFW_MOUSE_BUTTON_RIGHT    ? MouseButton::Right
             : button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::Middle
                                                  : MouseButton::Left;
  e.position = framebufferPixels(w, at);
  e.modifiers = modifiersOf(mods);
  e.modifiers.space = glfwGetKey(w, GLFW_KEY_SPACE) == GLFW_PRESS;
  e.timeMs = t;
  e.pressure = event ? event->pressure : 1.0;
  e.tilt = event ? Vec2(event->tiltX, event->tiltY) : Vec2::Zero();
  stateOf(w).queue.push_back(e);
}

void onCursor(GLFWwindow* w, double x, double y) {
  WindowState& s = stateOf(w);
  s.cursor = Vec2(x, y);
  InputEvent e;
  e.kind = InputEvent::Kind::MouseMove;
  e.position = framebufferPixels(w, *s.cursor);
  e.modifiers = currentModifiers(w);
  const auto event = recorded(w, PointerEventTime::Kind::Motion, 0, x, y);
  e.timeMs = pointerTime(w, event);
  e.pressure = event ? event->pressure : 1.0;
  e.tilt = event ? Vec2(event->tiltX, event->tiltY) : Vec2::Zero();
  s.queue.push_back(e);
}

void onScroll(GLFWwindow* w, double /*dx*/, double dy) {
  if (dy == 0.0) {
    return;  // sideways
  }
  const auto event = recorded(w, PointerEventTime::Kind::Wheel, dy > 0.0 ? 4 : 5);
  const Vec2 at = eventPosition(w, event);
  const double t = pointerTime(w, event);
  if (overPanel(at)) {
    return;  // the panel scrolls
  }
  InputEvent e;
  e.kind = InputEvent::Kind::Scroll;
  e.scroll = dy;
  e.position = framebufferPixels(w, at);
  e.timeMs = t;
  stateOf(w).queue.push_back(e);
}

void onKey(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
  if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard ||
      ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel)) {
    return;  // a prompt is up: no undo, redo or save behind its back
  }
  char c = 0;
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) {
    c = static_cast<char>('a' + (key - GLFW_KEY_A));
  } else if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) {
    c = static_cast<char>('0' + (key - GLFW_KEY_0));
  } else if (key == GLFW_KEY_LEFT_BRACKET || key == GLFW_KEY_RIGHT_BRACKET) {
    c = key == GLFW_KEY_LEFT_BRACKET ? '[' : ']';
  } else {
    return;
  }
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.key = c;
  e.modifiers = modifiersOf(mods);
  e.timeMs = nowMs();
  stateOf(w).queue.push_back(e);
}

// Closing the window (the close button, or the end of an input script): a document with unsaved
// changes asks first when the policy is Ask. Otherwise the window closes, and runApp() applies
// the policy after the last frame.
void requestClose(GLFWwindow* w) {
  WindowState& s = stateOf(w);
  if (s.unsavedOnQuit == UnsavedOnQuit::Ask && s.document->dirty()) {
    glfwSetWindowShouldClose(w, GLFW_FALSE);
    s.askingToQuit = true;
    return;
  }
  glfwSetWindowShouldClose(w, GLFW_TRUE);
}

void onClose(GLFWwindow* w) {
  WindowState& s = stateOf(w);
  if (s.document == nullptr || s.document->busy()) {  // asked again once the work is done
    glfwSetWindowShouldClose(w, GLFW_FALSE);
    s.closeWhenIdle = true;
    return;
  }
  requestClose(w);
}

// Centres the next popup in the window.
void centreNextPopup() {
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, {0.5F, 0.5F});
}

bool modalButton(const char* label) {
  return ImGui::Button(label, {150, 0});
}

// The recovery, replace-file and quit prompts, as ImGui modals. Returns true when the document
// was just recovered (its session replaced).
bool drawPrompts(DocumentController& doc, WindowState& window, Prompts& prompts) {
  bool recovered = false;
  if (auto refused = doc.takeRefusedOverwrite()) {
    prompts.replace = std::move(refused);
  }
  constexpr const char* kRecover = "Recover unsaved work?";
  constexpr const char* kReplace = "Replace the file?";
  constexpr const char* kQuit = "Unsaved changes";
  if (doc.pendingRecovery()) {
    if (!ImGui::IsPopupOpen(kRecover)) {
      ImGui::OpenPopup(kRecover);
    }
  } else if (prompts.replace) {
    if (!ImGui::IsPopupOpen(kReplace)) {
      ImGui::OpenPopup(kReplace);
    }
  } else if (window.askingToQuit && !ImGui::IsPopupOpen(kQuit)) {
    ImGui::OpenPopup(kQuit);
  }

  centreNextPopup();
  if (ImGui::BeginPopupModal(kRecover, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (!doc.pendingRecovery()) {
      ImGui::CloseCurrentPopup();
    } else {
      ImGui::TextUnformatted(recoveryQuestion(*doc.pendingRecovery(), doc.documentPath()).c_str());
      ImGui::Spacing();
      if (modalButton("Recover")) {
        recovered = doc.resolveRecovery(RecoveryChoice::Recover);
      }
      ImGui::SameLine();
      if (modalButton("Keep as backup")) {
        doc.resolveRecovery(RecoveryChoice::KeepAsBackup);
      }
      ImGui::SameLine();
      if (modalButton("Discard (to backup)")) {
        doc.resolveRecovery(RecoveryChoice::Discard);
      }
      if (doc.pendingRecovery() && doc.status().rfind("cannot recover", 0) == 0) {
        ImGui::PushTextWrapPos(560);
        ImGui::TextColored({0.75F, 0.1F, 0.1F, 1}, "%s", doc.status().c_str());
        ImGui::PopTextWrapPos();
      }
    }
    ImGui::EndPopup();
  }

  centreNextPopup();
  if (ImGui::BeginPopupModal(kReplace, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (!prompts.replace) {
      ImGui::CloseCurrentPopup();
    } else {
      ImGui::Text("%s already exists, and this document did not open or save it.",
                  prompts.replace->string().c_str());
      ImGui::TextUnformatted("Replace it?");
      ImGui::Spacing();
      if (modalButton("Replace")) {
        const bool saved = doc.saveAs(*prompts.replace, true);
        prompts.replace.reset();
        if (saved && prompts.quitAfterSave) {
          glfwSetWindowShouldClose(window.window, GLFW_TRUE);
        }
        prompts.quitAfterSave = false;
      }
      ImGui::SameLine();
      if (modalButton("Cancel")) {
        prompts.replace.reset();
        prompts.quitAfterSave = false;
      }
    }
    ImGui::EndPopup();
  }

  centreNextPopup();
  if (ImGui::BeginPopupModal(kQuit, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (!window.askingToQuit) {
      ImGui::CloseCurrentPopup();
    } else {
      ImGui::Text("Save the changes to %s before closing?",
                  doc.documentPath().filename().string().c_str());
      ImGui::TextDisabled("Discard keeps them in a backup of the journal.");
      ImGui::Spacing();
      if (modalButton("Save")) {
        window.askingToQuit = false;
        if (doc.save()) {
          glfwSetWindowShouldClose(window.window, GLFW_TRUE);
        } else {
          prompts.quitAfterSave = doc.refusedOverwrite().has_value();
        }
      }
      ImGui::SameLine();
      if (modalButton("Discard")) {
        window.askingToQuit = false;
        doc.discardUnsaved();
        glfwSetWindowShouldClose(window.window, GLFW_TRUE);
      }
      ImGui::SameLine();
      if (modalButton("Cancel")) {
        window.askingToQuit = false;
      }
    }
    ImGui::EndPopup();
  }
  return recovered;
}

// Paper mode's shapes (pixels) over the frame, under the panel or, for a turning sheet, over it;
// ImGui works in window units.
void drawPaperOverlay(const PaperOverlay& overlay, int framebufferWidth) {
  ImDrawList* under = ImGui::GetBackgroundDrawList();
  ImDrawList* over = ImGui::GetForegroundDrawList();
  const float k = ImGui::GetIO().DisplaySize.x / static_cast<float>(std::max(framebufferWidth, 1));
  auto at = [k](const Vec2& p) {
    return ImVec2(k * static_cast<float>(p.x()), k * static_cast<float>(p.y()));
  };
  for (const PaperShape& shape : overlay.shapes) {
    std::vector<ImVec2> points;
    for (const Vec2& p : shape.points) {
      points.push_back(at(p));
    }
    const ImU32 colour = ImGui::ColorConvertFloat4ToU32(
        {shape.color[0], shape.color[1], shape.color[2], shape.color[3]});
    ImDrawList* draw = shape.onTop ? over : under;
    if (shape.filled) {
      draw->AddConvexPolyFilled(points.data(), static_cast<int>(points.size()), colour);
    } else {
      draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour,
                        shape.closed ? ImDrawFlags_Closed : ImDrawFlags_None, k * shape.width);
    }
  }
  if (!overlay.label.empty()) {
    under->AddText(at(overlay.labelPx), IM_COL32(90, 90, 96, 255), overlay.label.c_str());
  }
}

// The panel's paper-mode section: the mode, the page buttons and automatic rotation.
// The layer panel, like an image editor's: the layers top first, each with the drawing-layer and
// base-layer choice, show and lock, and moves up and down; every click is a command event.
void drawLayerPanel(DocumentController& doc, InputController& input) {
  const session::Session& s = doc.session();
  if (!ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen)) {
    return;
  }
  const std::vector<document::Layer>& layers = s.document().layers;
  const std::string drawing = s.drawingLayer();
  const std::string base = s.baseLayer();
  ImGui::TextDisabled("draw base show lock");
  std::optional<session::CommandEvent> clicked;  // submitted after the loop: it edits `layers`
  for (std::size_t k = layers.size(); k-- > 0;) {
    const document::Layer& l = layers[k];
    ImGui::PushID(static_cast<int>(k));
    if (ImGui::RadioButton("##draw", l.name == drawing)) {
      clicked = session::CommandEvent{"set_drawing_layer", {{"layer", l.name}}};
    }
    ImGui::SameLine();
    if (ImGui::RadioButton("##base", l.name == base)) {
      clicked = session::CommandEvent{"set_base_layer", {{"layer", l.name}}};
    }
    ImGui::SameLine();
    bool visible = l.visible;
    if (ImGui::Checkbox("##show", &visible)) {
      clicked =
          session::CommandEvent{"set_layer_visible", {{"layer", l.name}, {"visible", visible}}};
    }
    ImGui::SameLine();
    bool locked = l.locked;
    if (ImGui::Checkbox("##lock", &locked)) {
      clicked = session::CommandEvent{"set_layer_locked", {{"layer", l.name}, {"locked", locked}}};
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(k + 1 == layers.size());
    if (ImGui::ArrowButton("##up", ImGuiDir_Up)) {
      clicked = session::CommandEvent{"move_layer", {{"layer", l.name}, {"index", k + 1}}};
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(k == 0);
    if (ImGui::ArrowButton("##down", ImGuiDir_Down)) {
      clicked = session::CommandEvent{"move_layer", {{"layer", l.name}, {"index", k - 1}}};
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Text("%s  (%zu curves)", l.name.c_str(), l.curves.size());
    ImGui::PopID();
  }
  if (ImGui::Button("Add layer  [L]")) {
    input.addLayer();
  }
  if (!s.explicitBaseLayer().empty()) {
    ImGui::SameLine();
    if (ImGui::Button("Base: the layer below")) {
      clicked = session::CommandEvent{"set_base_layer", nlohmann::json::object()};
    }
  }
  if (clicked) {
    doc.submit(*clicked);
  }
}

void drawPaperPanel(DocumentController& doc, InputController& input, double clockMs) {
  ImGui::Separator();
  bool paper = input.paperMode();
  if (ImGui::Checkbox("Paper (2D sketchbook)  [P]", &paper)) {
    input.setPaperMode(paper, clockMs);
  }
  if (!input.paperMode()) {
    return;
  }
  const tools::sketchbook::Sketchbook book =
      tools::sketchbook::sketchbookOf(doc.session().document());
  ImGui::Text("page %d of %zu:", book.position(book.current) + 1, book.pages.size());
  for (std::size_t i = 0; i < book.pages.size(); ++i) {  // open any page of the book
    const int number = book.pages[i];
    ImGui::SameLine();
    ImGui::BeginDisabled(number == book.current);
    const std::string label = std::to_string(i + 1) + "##page" + std::to_string(number);
    if (ImGui::SmallButton(label.c_str())) {
      input.openPage(number);
    }
    ImGui::EndDisabled();
  }
  if (ImGui::Button("Flip [F]")) {
    input.turnPage(PageAction::Flip);
  }
  ImGui::SameLine();
  if (ImGui::Button("Tear [T]")) {
    input.turnPage(PageAction::Tear);
  }
  ImGui::SameLine();
  if (ImGui::Button("Back [B]")) {
    input.turnPage(PageAction::LeafBack);
  }
  ImGui::SameLine();
  if (ImGui::Button("Forward [N]")) {
    input.turnPage(PageAction::LeafForward);
  }
  bool autoRotate = book.autoRotate;
  if (ImGui::Checkbox("Automatic paper rotation  [R]", &autoRotate)) {
    doc.submit(
        session::CommandEvent{"paper_auto_rotate", {{"on", autoRotate}}, doc.sessionTime(clockMs)});
  }
  ImGui::TextDisabled("drag a page corner: bottom right flips, top right");
  ImGui::TextDisabled("tears, bottom left leafs back; right drag: zoom and");
  ImGui::TextDisabled("rotate about the pin; shift+right: pan; O: upright");
}

// Markers at world points (where curves cross the sketch surface): a diamond 7 px across each
// way, in the view plane through the point, for Overlay::tinted.
std::vector<Polyline3> markerDiamonds(const view::Camera& camera, const std::vector<Vec3>& points) {
  constexpr double kRadiusPx = 7.0;
  std::vector<Polyline3> out;
  for (const Vec3& p : points) {
    const double depth = camera.viewDepth(p);
    if (camera.projection == view::Projection::Perspective && !(depth > 0.0)) {
      continue;
    }
    const Vec2 q = camera.project(p).head<2>();
    Polyline3 d;
    for (const Vec2& o : {Vec2(kRadiusPx, 0), Vec2(0, kRadiusPx), Vec2(-kRadiusPx, 0),
                          Vec2(0, -kRadiusPx), Vec2(kRadiusPx, 0)}) {
      d.push_back(camera.unproject(q + o, depth));
    }
    out.push_back(std::move(d));
  }
  return out;
}

// `placedFor`: the mode the panel was last placed for; a change of mode places it again (in paper
// mode on the right, since the pin and the indicator are in the upper-left corner).
// The export menu: a button per format writing beside the document, and a chosen path whose
// extension names the format.
void drawExportMenu(DocumentController& doc, std::array<char, 512>& exportAs) {
  if (!ImGui::CollapsingHeader("Export")) {
    return;
  }
  constexpr std::array<std::pair<const char*, io::ExportFormat>, 6> kFormats{
      {{"OBJ", io::ExportFormat::Obj},
       {"PLY", io::ExportFormat::Ply},
       {"GLB", io::ExportFormat::Glb},
       {"STEP", io::ExportFormat::Step},
       {"IGES", io::ExportFormat::Iges},
       {"VTU", io::ExportFormat::Vtu}}};
  for (std::size_t i = 0; i < kFormats.size(); ++i) {
    if (i > 0) {
      ImGui::SameLine();
    }
    if (ImGui::Button(kFormats[i].first)) {
      doc.exportTo(doc.exportPath(kFormats[i].second));
    }
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%s", doc.exportPath(kFormats[i].second).string().c_str());
    }
  }
  ImGui::InputText("##exportas", exportAs.data(), exportAs.size());
  ImGui::SameLine();
  if (ImGui::Button("Export as") && exportAs[0] != '\0') {
    doc.exportTo(exportAs.data());
  }
  ImGui::TextDisabled("buttons: beside the document (hover for the path)");
}

// "Make patch": the drawing layer's curves outside a patch, when they close one loop.
void drawPatchButton(DocumentController& doc) {
  const session::Session& s = doc.session();
  const std::string layer = s.drawingLayer();
  if (!s.document().hasLayer(layer)) {
    return;
  }
  const PatchCommand patch = layerPatchCommand(s.document(), layer);
  ImGui::BeginDisabled(!patch.event);
  if (ImGui::Button("Make patch from the layer's loose curves") && patch.event) {
    doc.submit(*patch.event);
  }
  ImGui::EndDisabled();
  if (!patch.event && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("%s", patch.reason.c_str());
  }
}

// The skip tool's scaffolds (docs/skippy.md "In the app"): each transient and tube with a
// remove button (remove_transient), and "Tube from curve" (curve_to_geometry). Every click is a
// command event.
void drawSkipPanel(InputController& input, double clockMs) {
  if (input.choice().tool != "skip") {
    return;
  }
  ImGui::Separator();
  const std::vector<InputController::ScaffoldItem> items = input.scaffolds();
  ImGui::Text("Scaffolds (%zu)", items.size());
  for (const InputController::ScaffoldItem& item : items) {
    ImGui::PushID(item.id.c_str());
    if (ImGui::SmallButton("remove")) {
      input.removeScaffold(item.id, clockMs);
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(item.label.c_str());
    ImGui::PopID();
  }
  // The curve to turn into a tube: picked from the document's curves; a newly drawn curve (or
  // the newest, when the picked one is gone) is picked until another is.
  const std::vector<InputController::CurveItem> curves = input.curves();
  static document::Id picked;
  static document::Id newest;  // the newest curve at the last frame: a new one is picked
  const auto isPicked = [&](const InputController::CurveItem& c) { return c.id == picked; };
  if (!curves.empty() &&
      (curves.back().id != newest || std::none_of(curves.begin(), curves.end(), isPicked))) {
    picked = curves.back().id;
  }
  newest = curves.empty() ? document::Id{} : curves.back().id;
  const auto current = std::find_if(curves.begin(), curves.end(), isPicked);
  ImGui::SetNextItemWidth(120);
  if (ImGui::BeginCombo("curve",
                        current == curves.end() ? "(no curves)" : current->label.c_str())) {
    for (const InputController::CurveItem& c : curves) {
      if (ImGui::Selectable(c.label.c_str(), c.id == picked)) {
        picked = c.id;
      }
    }
    ImGui::EndCombo();
  }
  static float radius = 0.0F;
  ImGui::SetNextItemWidth(80);
  ImGui::InputFloat("radius (0: auto)", &radius, 0.0F, 0.0F, "%.3f");
  ImGui::BeginDisabled(current == curves.end());
  if (ImGui::Button("Tube from curve") && current != curves.end()) {
    input.tubeFromCurve(current->id, radius, clockMs);
  }
  ImGui::EndDisabled();
}

// How long frames take and how late the ink is, for the overlay (the panel's checkbox).
struct FrameTimes {
  bool show = false;
  bool scripted = false;  // input from a script: its times are the script's, no latency to show
  double frameMs = 0.0;   // the last frame's, buffer swap to buffer swap
  double inkMs =
      0.0;  // the last frame that drew new stroke samples: its swap less the newest's time
  double lastSwapMs = 0.0;
  std::size_t strokeSamples = 0;         // the stroke being drawn, at the last frame
  std::vector<double> drawingFrames;     // frame times while a stroke was drawn, ms
  std::vector<double> navigatingFrames;  // while the view moved (navigation, auto-tumble)
  std::vector<double> otherFrames;       // and the rest
  std::vector<double> inkLatencies;      // inkMs of every frame that drew new stroke samples

  // After a frame's buffer swap at `swapMs` (app clock), which drew `samples` samples of the
  // stroke being drawn, the newest from `newestInputMs`, while the view moved or not.
  void swapped(double swapMs, std::size_t samples, double newestInputMs, bool navigating) {
    if (lastSwapMs > 0.0) {
      frameMs = swapMs - lastSwapMs;
      (samples > 0  ? drawingFrames
       : navigating ? navigatingFrames
                    : otherFrames)
          .push_back(frameMs);
    }
    lastSwapMs = swapMs;
    if (samples > strokeSamples) {
      inkMs = swapMs - newestInputMs;
      if (!scripted) {
        inkLatencies.push_back(inkMs);
      }
    }
    strokeSamples = samples;
  }

  // "median M ms, p95 P ms (N)" of `v`, or "none".
  static std::string summary(std::vector<double> v) {
    if (v.empty()) {
      return "none";
    }
    std::sort(v.begin(), v.end());
    const auto at = [&v](double q) {
      return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
    };
    std::array<char, 96> text{};
    std::snprintf(text.data(), text.size(), "median %.1f ms, p95 %.1f ms (%zu)", at(0.5), at(0.95),
                  v.size());
    return text.data();
  }
  // The log's lines about them, at exit.
  void report(std::ostream& out) const {
    out << "frame time while drawing: " << summary(drawingFrames)
        << "\nframe time while navigating: " << summary(navigatingFrames)
        << "\nframe time otherwise: " << summary(otherFrames)
        << "\ninput to ink: " << (scripted ? "- (scripted input)" : summary(inkLatencies)) << '\n';
  }
};

// The frame-time overlay, in the bottom-right corner.
void drawFrameTimes(const FrameTimes& times) {
  if (!times.show) {
    return;
  }
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({size.x - 12.0f, size.y - 12.0f}, ImGuiCond_Always, {1.0f, 1.0f});
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("##frame times", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  if (times.scripted) {
    ImGui::Text("frame %.1f ms   input to ink: - (scripted input)", times.frameMs);
  } else {
    ImGui::Text("frame %.1f ms   input to ink %.1f ms", times.frameMs, times.inkMs);
  }
  ImGui::End();
}

void drawPanel(DocumentController& doc, InputController& input, std::array<char, 512>& saveAs,
               std::array<char, 512>& exportAs, double clockMs, std::optional<bool>& placedFor,
               FrameTimes& times) {
  const session::Session& s = doc.session();
  if (placedFor != input.paperMode()) {
    placedFor = input.paperMode();
    ImGui::SetNextWindowPos(
        {input.paperMode() ? ImGui::GetIO().DisplaySize.x - 392 : 12.0f,
         input.paperMode() ? 110.0f : 12.0f},  // below the top-right corner, which tears
        ImGuiCond_Always);
  }
  ImGui::SetNextWindowSize({380, 0}, ImGuiCond_FirstUseEver);
  ImGui::Begin("Skein");
  ImGui::TextWrapped("%s%s", doc.documentPath().filename().string().c_str(),
                     doc.dirty() ? "  (unsaved)" : "");
  if (ImGui::Button("Save  [Ctrl+S]")) {
    doc.save();
  }
  ImGui::InputText("##saveas", saveAs.data(), saveAs.size());
  ImGui::SameLine();
  if (ImGui::Button("Save as") && saveAs[0] != '\0') {
    doc.saveAs(saveAs.data());
  }
  drawExportMenu(doc, exportAs);

  ImGui::Separator();
  ImGui::TextUnformatted("Sketch with  [1-9, ] next, [ previous]");
  const std::vector<ToolChoice> choices = input.toolChoices();
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (ImGui::RadioButton(choices[i].label.c_str(), input.choiceIndex() == i)) {
      input.setChoice(i);
    }
  }
  ImGui::TextDisabled("planes pass through the scene centre");
  if (input.choice().tool == "auto") {  // what the axis widget chose
    ImGui::TextWrapped("%s", methodLabel(s.document()).c_str());
  }
  const SketchSurfaceView surface = input.sketchSurface();
  if (surface.sketchability) {
    ImGui::Text("sketchability %.2f%s", *surface.sketchability,
                *surface.sketchability < 0.2 ? "  (poor view)" : "");
  } else {
    ImGui::TextDisabled("sketchability: no sketch surface");
  }
  bool tumble = input.autoTumble();
  if (ImGui::Checkbox("Auto-tumble to a sketchable view  [A]", &tumble)) {
    input.setAutoTumble(tumble);
  }
  ImGui::Checkbox("Frame time and input-to-ink latency", &times.show);
  if (input.choice().tool == "auto") {
    // The auto tool's strokes that are not gestures: ink, or epipolar pairs (symmetric about
    // x = 0 in one view, two-view after a view change), sent as the stroke's "method" option.
    ImGui::TextUnformatted("Auto strokes  [E]");
    ImGui::SameLine();
    if (ImGui::RadioButton("ink", !input.autoEpipolar())) {
      input.setAutoEpipolar(false);
    }
    ImGui::SameLine();
    if (ImGui::RadioButton("epipolar pair", input.autoEpipolar())) {
      input.setAutoEpipolar(true);
    }
  }

  ImGui::Separator();
  ImGui::BeginDisabled(!s.canUndo());
  if (ImGui::Button("Undo  [Ctrl+Z]")) {
    input.undo();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.canRedo());
  if (ImGui::Button("Redo  [Ctrl+Y]")) {
    input.redo();
  }
  ImGui::EndDisabled();

  drawLayerPanel(doc, input);
  drawPatchButton(doc);
  ImGui::Text("%zu curves, %zu events", s.document().curveCount(), s.events().size());
  drawPaperPanel(doc, input, clockMs);
  drawSkipPanel(input, clockMs);

  ImGui::Separator();
  if (const std::vector<document::Id> building = doc.fieldsInProgress(); !building.empty()) {
    std::string names;
    for (const document::Id& id : building) {
      names += (names.empty() ? "" : ", ") + id;
    }
    ImGui::TextWrapped("building the distance fields of %s (in the background)...", names.c_str());
  }
  ImGui::TextWrapped("%s", doc.status().c_str());
  ImGui::Separator();
  ImGui::TextDisabled("left drag: draw   right drag / alt+left: tumble");
  ImGui::TextDisabled("ctrl+right drag: dolly-zoom (up: more perspective)");
  ImGui::TextDisabled("middle / shift+right drag: pan   wheel: zoom");
  if (input.choice().tool == "skip") {
    ImGui::TextDisabled("skip: space+drag: ignore geometry   wheel: depth");
    ImGui::TextDisabled("ctrl+click: guide   shift+click: remove it");
  }
  ImGui::End();
}

}  // namespace

// Samples per pixel of the window: 4, or SKEIN_GL_SAMPLES (0 to 16) from the environment. The
// test suite sets 0: Mesa's software renderer (llvmpipe, under Xvfb) draws 4 samples at about
// three times the CPU of one, and no window test looks at the anti-aliasing.
int windowSamples() {
  const char* text = std::getenv("SKEIN_GL_SAMPLES");
  if (text == nullptr || *text == '\0') {
    return 4;
  }
  char* end = nullptr;
  const long samples = std::strtol(text, &end, 10);
  if (*end != '\0' || samples < 0 || samples > 16) {
    throw InputError(
        std::string("SKEIN_GL_SAMPLES must be a whole number of samples from 0 to 16, not '") +
        text + "'");
  }
  return static_cast<int>(samples);
}

// SIGTERM or SIGINT: the window closes at the next frame, keeping unsaved work in the journal.
volatile std::sig_atomic_t gQuitSignal = 0;
extern "C" void onQuitSignal(int /*signal*/) {
  gQuitSignal = 1;
}

namespace {

// The strokes in `queue` (left drags, pressed outside the panels), in viewport pixels: what the
// pen drew while the document was busy.
std::vector<std::vector<Vec2>> queuedStrokes(const std::vector<InputEvent>& queue) {
  std::vector<std::vector<Vec2>> out;
  bool drawing = false;
  for (const InputEvent& e : queue) {
    if (e.kind == InputEvent::Kind::MouseDown && e.button == MouseButton::Left &&
        !e.modifiers.alt) {
      out.push_back({e.position});
      drawing = true;
    } else if (drawing &&
               (e.kind == InputEvent::Kind::MouseMove || e.kind == InputEvent::Kind::MouseUp)) {
      out.back().push_back(e.position);
      drawing = e.kind == InputEvent::Kind::MouseMove;
    }
  }
  return out;
}

// The frames drawn while the document is busy: the scene the renderer kept (Renderer::drawKept)
// with the strokes drawn since over it, and a progress bar in an ImGui context of its own (the
// app's may be in the middle of its frame: a panel button started the work). The document is not
// read.
class BusyFrames {
 public:
  BusyFrames(GLFWwindow* window, WindowState& state, render::Renderer& renderer,
             const render::RenderStyle& style, X11EventTimes* eventTimes, int frameDelayMs)
      : window_(window),
        state_(state),
        renderer_(renderer),
        style_(style),
        eventTimes_(eventTimes),
        frameDelayMs_(frameDelayMs),
        app_(ImGui::GetCurrentContext()),
        own_(ImGui::CreateContext()) {
    ImGui::SetCurrentContext(own_);
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsLight();
    ImGui_ImplOpenGL3_Init("#version 330");
    ImGui::SetCurrentContext(app_);
  }
  ~BusyFrames() {
    ImGui::SetCurrentContext(own_);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(own_);
    ImGui::SetCurrentContext(app_);
  }
  BusyFrames(const BusyFrames&) = delete;
  BusyFrames& operator=(const BusyFrames&) = delete;

  void draw(const DocumentController::WorkProgress& progress) {
    // How long the window went without a frame: since the last busy frame, or for the first
    // of a wait, since the work began.
    const double begun = nowMs();
    const bool newWait = frames_ == 0 || progress.elapsedMs < lastElapsedMs_;
    longestGapMs_ = std::max(longestGapMs_, newWait ? progress.elapsedMs : begun - lastFrameMs_);
    waits_ += newWait ? 1 : 0;
    lastElapsedMs_ = progress.elapsedMs;
    if (eventTimes_ != nullptr) {
      eventTimes_->scan();
    }
    glfwPollEvents();  // into the queue; the app's ImGui context takes its own events
    if (gQuitSignal != 0) {
      return;  // the loop closes once the work is done
    }
    int fw = 0;
    int fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    if (fw <= 0 || fh <= 0) {
      return;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // A wait after frames of the app: what the window showed last is the picture of this wait
    // (where the app drew its scene in full, no scene is kept).
    if (newWait && appFrameShown_) {
      renderer_.keepWindowPicture(fw, fh);
      appFrameShown_ = false;
    }
    const std::vector<std::vector<Vec2>> strokes = queuedStrokes(state_.queue);
    renderer_.drawKept(strokes, style_, fw, fh);
    ImGui::SetCurrentContext(own_);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(fw), static_cast<float>(fh));
    const double now = nowMs();
    io.DeltaTime = static_cast<float>(std::max(1e-3, (now - lastMs_) / 1000.0));
    lastMs_ = now;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0.5f * static_cast<float>(fw), static_cast<float>(fh) - 90.0f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(560.0f, 0.0f), ImGuiCond_Always);
    ImGui::Begin("##busy", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoNav);
    if (progress.fraction) {
      ImGui::Text("%s: %.0f %%", progress.message.c_str(), 100.0 * *progress.fraction);
      ImGui::ProgressBar(static_cast<float>(*progress.fraction), ImVec2(-1.0f, 0.0f), "");
    } else {
      ImGui::Text("%s (%.1f s)", progress.message.c_str(), progress.elapsedMs / 1000.0);
      // No fraction known: a bar that sweeps, so the window is seen to be alive.
      ImGui::ProgressBar(static_cast<float>(std::fmod(progress.elapsedMs / 1500.0, 1.0)),
                         ImVec2(-1.0f, 0.0f), "");
    }
    if (!strokes.empty()) {
      ImGui::Text("%zu stroke%s drawn meanwhile: applied when this is done", strokes.size(),
                  strokes.size() == 1 ? "" : "s");
    }
    ImGui::End();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ImGui::SetCurrentContext(app_);
    glfwSwapBuffers(window_);
    lastFrameMs_ = nowMs();
    ++frames_;
    if (frameDelayMs_ > 0) {  // as the app's frames (--frame-delay-ms)
      std::this_thread::sleep_for(std::chrono::milliseconds(frameDelayMs_));
    }
  }
  // Says that the app has presented a frame of its own (so the window shows the document).
  void appFrameShown() { appFrameShown_ = true; }
  // One log line: the busy frames, the waits they filled and the longest time without a frame.
  void report(std::ostream& out) const {
    out << "busy frames: " << frames_ << " in " << waits_ << " waits";
    if (frames_ > 0) {
      out << ", longest without a frame " << static_cast<int>(std::lround(longestGapMs_)) << " ms";
    }
    out << '\n';
  }

 private:
  GLFWwindow* window_;
  WindowState& state_;
  render::Renderer& renderer_;
  const render::RenderStyle& style_;
  X11EventTimes* eventTimes_;
  int frameDelayMs_;
  ImGuiContext* app_;
  ImGuiContext* own_;
  double lastMs_ = nowMs();
  double lastFrameMs_ = 0.0;
  double lastElapsedMs_ = 0.0;
  double longestGapMs_ = 0.0;
  std::size_t waits_ = 0;
  std::size_t frames_ = 0;
  bool appFrameShown_ = false;  // the app presented a frame since the last window picture
};

// Opens the document of `options` on a thread of its own (loading its meshes and building their
// ray scene can take seconds), drawing busy frames meanwhile; rethrows what opening threw.
std::unique_ptr<DocumentController> openWhileDrawing(const AppOptions& options,
                                                     BusyFrames& frames) {
  const std::string name =
      options.file ? options.file->filename().string() : std::string("the default scene");
  Progress progress;
  std::future<std::unique_ptr<DocumentController>> opening =
      std::async(std::launch::async, [&options, &progress] {
        return std::make_unique<DocumentController>(
            options.file, findDefaultScene("/proc/self/exe"), options.journal, &progress);
      });
  const double start = nowMs();
  while (opening.wait_for(std::chrono::milliseconds(16)) != std::future_status::ready) {
    frames.draw({"Opening " + name, progress.fraction(), nowMs() - start});
  }
  return opening.get();
}

}  // namespace

int runApp(const AppOptions& options) {
  std::vector<ScriptFrame> script;
  if (options.inputScript) {
    script = readInputScript(*options.inputScript);
  }
  const int samples = windowSamples();
  // The window system first: without one, no document (and no journal) is opened.
  if (glfwInit() == GLFW_FALSE) {
    const char* display = std::getenv("DISPLAY");
    throw Error(
        std::string("cannot open a window: ") +
        (display == nullptr ? "no display (DISPLAY is not set)" : "GLFW failed to start") +
        ". Run it under a display (e.g. xvfb-run -s '-screen 0 1600x1000x24' skein), or use "
        "the headless verbs: skein render SESSION --out FILE.png");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, samples);
  // The window first, the document opened while it draws (a big mesh takes seconds to load).
  GLFWwindow* window = glfwCreateWindow(1600, 1000, "Skein", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    throw Error("cannot create an OpenGL 3.3 core window (is Mesa's libgl1-mesa-dri installed?)");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);

  std::exception_ptr failure;  // opening the document failed: rethrown once the window is gone
  {
    WindowState state{nullptr, window, nullptr,
                      options.unsavedOnQuit.value_or(options.inputScript ? UnsavedOnQuit::Keep
                                                                         : UnsavedOnQuit::Ask)};
    glfwSetWindowUserPointer(window, &state);
    std::signal(SIGTERM, onQuitSignal);
    std::signal(SIGINT, onQuitSignal);
    std::string noTimes;
    const std::unique_ptr<X11EventTimes> eventTimes = X11EventTimes::open(window, &noTimes);
    state.eventTimes = eventTimes.get();
    std::cout << "pointer: each event's own position, "
              << (eventTimes ? "and the X server's time of it; pen pressure: " +
                                   eventTimes->pressureSource()
                             : "and the time it is handled (" + noTimes + ")")
              << '\n'
              << std::flush;  // tests wait for this line
    // Ours first: ImGui's GLFW backend chains to callbacks installed before it.
    glfwSetMouseButtonCallback(window, onMouseButton);
    glfwSetCursorPosCallback(window, onCursor);
    glfwSetScrollCallback(window, onScroll);
    glfwSetKeyCallback(window, onKey);
    glfwSetWindowCloseCallback(window, onClose);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsLight();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330");
    {
      render::Renderer renderer;
      renderer.setOcclusionInBackground(true);  // a big scene's takes seconds: drawn open till then
      const render::RenderStyle style;
      render::RenderStyle paperStyle;  // paper mode: a whiter sheet
      paperStyle.background = {0.985f, 0.978f, 0.955f, 1.0f};
      paperStyle.showMeshes = false;  // the sketchbook is 2D: only the page's curves
      paperStyle.showSurfaces = false;
      std::array<char, 512> saveAs{};
      std::array<char, 512> exportAs{};
      std::optional<bool> panelPlacedFor;
      FrameTimes frameTimes;
      frameTimes.scripted = options.inputScript.has_value();
      Prompts prompts;
      std::deque<ScriptFrame> pending(script.begin(), script.end());
      // Stand-ins while navigating: when a frame that drew the full scene took longer than this
      // (ms), big meshes are drawn by stand-ins of this many triangles while the view moves.
      constexpr double kSlowSceneMs = 50.0;
      // The scene kept offscreen (Renderer::drawCached) when a full frame took longer than this.
      constexpr double kKeepSceneAboveMs = 60.0;
      constexpr std::size_t kStandInTriangles = 100'000;
      double fullSceneMs = 0.0;
      bool backgroundDone = false;  // logged once, when it is
      // The frames while work on the document outlasts a frame (DocumentController::submit):
      // the window keeps drawing (the kept scene, the strokes drawn meanwhile, a progress bar)
      // and its input is queued, in order, for afterwards.
      BusyFrames busyFrames(window, state, renderer, style, eventTimes.get(), options.frameDelayMs);
      std::unique_ptr<DocumentController> document;
      const double openingMs = nowMs();
      try {
        document = openWhileDrawing(options, busyFrames);
        std::cout << "opened " << document->documentPath().filename().string() << " in "
                  << std::lround(nowMs() - openingMs) << " ms\n"
                  << std::flush;  // measure_live.py waits for this line
      } catch (...) {
        failure = std::current_exception();
      }
      if (document) {
        DocumentController& doc = *document;
        doc.setWhileBusy(
            [&busyFrames](const DocumentController::WorkProgress& p) { busyFrames.draw(p); });
        state.document = &doc;
        std::filesystem::path titled = doc.documentPath();
        glfwSetWindowTitle(window, ("Skein - " + titled.filename().string()).c_str());
        if (options.recovery && doc.pendingRecovery()) {  // answered in advance: no prompt
          doc.resolveRecovery(*options.recovery);
        }
        auto input = std::make_unique<InputController>(doc);
        state.input = input.get();
        int framesAfterScript = 0;
        int frames = 0;
        for (int frame = 1; glfwWindowShouldClose(window) == GLFW_FALSE; ++frame) {
          frames = frame;
          if (gQuitSignal != 0) {  // killed politely: close, the journal keeps unsaved work
            state.unsavedOnQuit = options.unsavedOnQuit.value_or(UnsavedOnQuit::Keep);
            glfwSetWindowShouldClose(window, GLFW_TRUE);
            break;
          }
          if (eventTimes) {
            eventTimes->scan();  // the pointer events GLFW is about to report, with their times
          }
          if (options.inputScript) {
            glfwPollEvents();
            if (!pending.empty()) {
              for (const InputEvent& e : pending.front()) {
                input->handle(e);
              }
              pending.pop_front();
            } else if (++framesAfterScript > 2 && !state.askingToQuit) {
              requestClose(window);  // as the close button would; --frames N may end it first
            }
          } else {
            glfwWaitEventsTimeout(1.0 / 60.0);
          }
          // The input the callbacks queued, in order (events that arrive while this batch's work
          // keeps the document busy are queued for the next frame).
          // Under an input script the script is the only input: the window system's own events
          // (the pointer entering the window as it maps, at the server's clock) are dropped, so
          // that a run does not depend on where the pointer happened to be.
          if (options.inputScript) {
            state.queue.clear();
          } else if (!state.queue.empty()) {
            const std::vector<InputEvent> batch = std::exchange(state.queue, {});
            input->handle(batch);
          }
          if (std::exchange(state.closeWhenIdle, false)) {
            requestClose(window);
          }
          int fw = 0;
          int fh = 0;
          glfwGetFramebufferSize(window, &fw, &fh);
          if (fw <= 0 || fh <= 0) {
            continue;  // minimised
          }
          input->setViewport(fw, fh);
          // The input clock; under a script, frames advance it as its events do (16 ms a frame).
          const double clock =
              options.inputScript ? std::max(input->latestInputMs(), 16.0 * frame) : nowMs();
          input->tick(clock);

          ImGui_ImplOpenGL3_NewFrame();
          ImGui_ImplGlfw_NewFrame();
          ImGui::NewFrame();
          drawPaperOverlay(input->paperOverlay(), fw);
          const bool autoTool = !input->paperMode() && input->choice().tool == "auto";
          if (autoTool) {  // the axis widget and the global axes
            drawPaperOverlay(axisWidgetOverlay(doc.session().document(), input->viewCamera()), fw);
          }
          drawPanel(doc, *input, saveAs, exportAs, clock, panelPlacedFor, frameTimes);
          drawFrameTimes(frameTimes);
          if (drawPrompts(doc, state, prompts)) {
            // A recovered document: look at it through its own camera, with the same tool.
            const std::size_t choice = input->choiceIndex();
            input = std::make_unique<InputController>(doc);
            input->setChoice(choice, false);
            input->setViewport(fw, fh);
            state.input = input.get();
          }
          if (doc.documentPath() != titled) {  // saved under a new name
            titled = doc.documentPath();
            glfwSetWindowTitle(window, ("Skein - " + titled.filename().string()).c_str());
          }
          ImGui::Render();

          render::Overlay overlay;
          SketchSurfaceView surface = input->sketchSurface();
          overlay.guides = std::move(surface.guides);
          overlay.guideOpacity = surface.opacity;
          if (!surface.fill.vertices.empty()) {
            overlay.fills.push_back({std::move(surface.fill), surface.fillColor});
          }
          overlay.hiddenItems = tools::sketchbook::hiddenItems(doc.session().document());
          // The wet curve dries from pale violet-red to the ink colour; its strokes show faintly.
          if (const auto wet =
                  tools::ink::wetCurveDisplay(doc.session().document(), doc.sessionTime(clock))) {
            const auto w = static_cast<float>(wet->wetness);
            constexpr render::Color kWetInk{0.86f, 0.44f, 0.58f, 1.0f};  // pale violet-red
            render::Color ink = style.curveColor;
            for (int k = 0; k < 3; ++k) {
              ink[k] = (1.0f - w) * ink[k] + w * kWetInk[k];
            }
            overlay.tinted.push_back(
                {wet->strokeCurves, {kWetInk[0], kWetInk[1], kWetInk[2], 0.3f * w}});
            overlay.tinted.push_back({{wet->curve}, ink});
          }
          // Where the curves cross the sketch surface (strokes ending there snap to them).
          constexpr render::Color kMarker{0.95f, 0.45f, 0.05f, 1.0f};  // orange
          std::vector<Vec3> markers = input->sketchMarkers();
          if (std::vector<Vec2> pixels = input->strokePixels(); !pixels.empty()) {
            overlay.strokes2d.push_back(std::move(pixels));
            const tools::Preview preview = input->strokePreview();
            if (!preview.markers.empty()) {
              markers = preview.markers;  // the same crossings, as the stroke's tool sees them
            }
            overlay.previewCurves = preview.curvesOf(tools::PreviewRole::Result);
            for (Polyline3& c : preview.curvesOf(tools::PreviewRole::Construction)) {
              overlay.previewCurves.push_back(std::move(c));
            }
            for (Polyline3& c : preview.curvesOf(tools::PreviewRole::Guide)) {
              overlay.guides.push_back(std::move(c));
            }
            // The loop the stroke would close (the shell tool), over the view in the loop colour,
            // and the patch it would make, translucent in the patch preview colour.
            for (const geometry::Polyline2& loop : preview.loops) {
              overlay.loops2d.emplace_back(loop.begin(), loop.end());
            }
            for (const tools::PreviewPatch& patch : preview.patches) {
              overlay.fills.push_back(
                  {mesh::TriangleMesh{patch.vertices, patch.triangles}, style.patchPreviewColor});
            }
          }
          if (!markers.empty()) {
            overlay.tinted.push_back({markerDiamonds(input->viewCamera(), markers), kMarker});
          }
          glBindFramebuffer(GL_FRAMEBUFFER, 0);
          // Full frames are timed with draw(); on a scene where they are slow (software GL), the
          // frames while the view rests keep the scene offscreen and draw it again only when the
          // document, the camera or the style changed (while a stroke is drawn over a still
          // view, a frame is a copy of the kept scene and the overlay), and the frames while it
          // moves draw big meshes by decimated stand-ins (made in the background). On a quick
          // scene a full frame costs less than the copy (software GL copies every sample).
          const bool navigating = input->navigating();
          renderer.setStandIns(navigating && fullSceneMs > kSlowSceneMs ? kStandInTriangles : 0);
          const bool standIns = renderer.drawsStandIns();
          const bool keepScene = !navigating && fullSceneMs > kKeepSceneAboveMs;
          const double drawStart = nowMs();
          if (keepScene) {
            renderer.drawCached(doc.session().document(), doc.changes(), input->viewCamera(),
                                input->paperMode() ? paperStyle : style, overlay);
          } else {
            renderer.forgetKeptScene();  // the busy frames then show no stale scene
            renderer.draw(doc.session().document(), input->viewCamera(),
                          input->paperMode() ? paperStyle : style, overlay);
          }
          ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

          const bool last = options.maxFrames > 0 && frame >= options.maxFrames;
          if (options.screenshot && (last || glfwWindowShouldClose(window) != GLFW_FALSE)) {
            render::writePng(render::readFramebuffer(fw, fh), *options.screenshot);
          }
          glfwSwapBuffers(window);
          busyFrames.appFrameShown();
          if (!keepScene && !standIns) {
            fullSceneMs = nowMs() - drawStart;  // a full frame, drawn and shown
          }
          if (!backgroundDone && doc.fieldsInProgress().empty() && !renderer.occlusionPending()) {
            backgroundDone = true;  // once: the scene's distance fields and ambient occlusion
            std::cout << "background work (distance fields, ambient occlusion) done "
                      << std::lround(nowMs() - openingMs) << " ms after opening began\n"
                      << std::flush;
          }
          frameTimes.swapped(nowMs(), input->strokePixels().size(), input->latestInputMs(),
                             input->navigating());
          if (last) {
            break;
          }
          if (options.frameDelayMs > 0) {  // a slow machine on purpose (--frame-delay-ms)
            std::this_thread::sleep_for(std::chrono::milliseconds(options.frameDelayMs));
          }
        }
        frameTimes.report(std::cout);
        busyFrames.report(std::cout);
        std::cout << "scene drawn " << renderer.sceneDraws() << " times in " << frames
                  << " frames\n";
        doc.setWhileBusy({});  // the busy frames end with the renderer
        if (doc.dirty()) {     // closed without a prompt, or at --frames N
          if (state.unsavedOnQuit == UnsavedOnQuit::Save) {
            doc.save();
          } else if (state.unsavedOnQuit == UnsavedOnQuit::Discard) {
            doc.discardUnsaved();
          }
        }
        std::cout << doc.status() << "\njournal: " << doc.journalPath().string() << '\n';
      }  // the document
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwSetWindowUserPointer(window, nullptr);
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  if (failure) {
    std::rethrow_exception(failure);
  }
  return 0;
}

}  // namespace skein::app
