#include "paper_mode.h"

#include "skein/error.h"
#include "skein/json/json_reader.h"
#include "skein/tools/sketchbook/sketchbook.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skein::app {
namespace {

constexpr render::Color kInk{0.30f, 0.33f, 0.42f, 0.9f};             // crosshair
constexpr render::Color kIndicator{0.52f, 0.52f, 0.54f, 0.9f};       // the grey triangle
constexpr render::Color kDogEar{0.78f, 0.76f, 0.72f, 0.55f};         // corners to grab
constexpr render::Color kPageBeneath{0.985f, 0.978f, 0.955f, 1.0f};  // a blank page
constexpr render::Color kPageBack{0.88f, 0.86f, 0.82f, 1.0f};        // the back of a sheet
constexpr render::Color kTornBack{0.91f, 0.87f, 0.83f, 1.0f};
constexpr render::Color kShadow{0.0f, 0.0f, 0.0f, 0.18f};
const render::RenderStyle
    kCurveStyle;  // the curves of the page beneath, drawn as the renderer does

double smooth(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// The camera showing `view`, with `like`'s eye height and clip range.
view::Camera cameraFor(const view::PaperView& view, const view::Camera& like,
                       view::PaperNavigationOptions navigation) {
  navigation.eyeHeight = like.eye.z() > 0.0 ? like.eye.z() : navigation.eyeHeight;
  view::Camera c = view::paperCamera(view, navigation);
  c.nearClip = like.nearClip;
  c.farClip = like.farClip;
  return c;
}

std::vector<Vec2> circle(const Vec2& centre, double radius, int n = 28) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    out.emplace_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

// The error the command would give now, or nullopt when it would apply.
std::optional<std::string> wouldFail(const session::Session& s, const session::CommandEvent& c) {
  try {
    const tools::Tool* owner = s.tools().commandOwner(c.name);
    if (owner == nullptr) {
      return "unknown command " + c.name;
    }
    owner->command(s.toolContext(), c.name, json::JsonReader(c.args, "args"));
    return std::nullopt;
  } catch (const InputError& e) {
    return std::string(e.what());
  }
}

}  // namespace

PageFold foldPage(const Vec2& lo, const Vec2& hi, const Vec2& corner, const Vec2& pointer) {
  PageFold out;
  const Vec2 d = corner - pointer;
  if (d.norm() < 1e-9) {
    return out;
  }
  const Vec2 n = d.normalized();
  const Vec2 m = 0.5 * (corner + pointer);
  const std::vector<Vec2> page = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  auto side = [&n, &m](const Vec2& p) { return (p - m).dot(n); };
  // Sutherland-Hodgman against the half-plane on the corner's side of the fold.
  for (std::size_t i = 0; i < page.size(); ++i) {
    const Vec2& a = page[i];
    const Vec2& b = page[(i + 1) % page.size()];
    const double sa = side(a);
    const double sb = side(b);
    if (sa > 0.0) {
      out.lifted.push_back(a);
    }
    if ((sa > 0.0) != (sb > 0.0)) {
      const Vec2 x = a + (sa / (sa - sb)) * (b - a);
      out.lifted.push_back(x);
      out.fold.push_back(x);
    }
  }
  for (const Vec2& p : out.lifted) {
    out.flap.emplace_back(p - 2.0 * side(p) * n);
  }
  return out;
}

std::vector<std::vector<Vec2>> clipToConvex(const std::vector<Vec2>& line,
                                            const std::vector<Vec2>& convex) {
  std::vector<std::vector<Vec2>> out;
  if (convex.size() < 3 || line.size() < 2) {
    return out;
  }
  // The polygon's turn: positive when counter-clockwise (y up), so "inside" is on its left.
  double area = 0.0;
  for (std::size_t i = 0; i < convex.size(); ++i) {
    const Vec2& a = convex[i];
    const Vec2& b = convex[(i + 1) % convex.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  const double turn = area >= 0.0 ? 1.0 : -1.0;
  std::vector<Vec2> run;
  const auto flush = [&out, &run] {
    if (run.size() >= 2) {
      out.push_back(run);
    }
    run.clear();
  };
  for (std::size_t k = 1; k < line.size(); ++k) {
    // The segment's parameter range [t0, t1] inside every edge's half-plane (Cyrus-Beck).
    const Vec2 p = line[k - 1];
    const Vec2 d = line[k] - p;
    double t0 = 0.0;
    double t1 = 1.0;
    for (std::size_t i = 0; i < convex.size() && t0 <= t1; ++i) {
      const Vec2& a = convex[i];
      const Vec2 e = convex[(i + 1) % convex.size()] - a;
      const auto side = [&](const Vec2& q) {
        return turn * (e.x() * (q - a).y() - e.y() * (q - a).x());
      };
      const double s0 = side(p);
      const double ds = side(p + d) - s0;
      if (ds == 0.0) {
        if (s0 < 0.0) {
          t0 = 2.0;  // parallel and outside
        }
        continue;
      }
      const double t = -s0 / ds;
      if (ds > 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
    }
    if (t0 > t1) {
      flush();
      continue;
    }
    const Vec2 from = p + t0 * d;
    if (run.empty() || t0 > 0.0) {
      flush();
      run.push_back(from);
    }
    run.emplace_back(p + t1 * d);
    if (t1 < 1.0) {
      flush();
    }
  }
  flush();
  return out;
}

session::CommandEvent pageCommand(PageAction action, double atMs) {
  switch (action) {
    case PageAction::Flip:
      return {"page_flip", nlohmann::json::object(), atMs};
    case PageAction::Tear:
      return {"page_tear", nlohmann::json::object(), atMs};
    case PageAction::LeafBack:
      return {"page_leaf", {{"direction", "back"}}, atMs};
    case PageAction::LeafForward:
      return {"page_leaf", {{"direction", "forward"}}, atMs};
  }
  return {"page_flip", nlohmann::json::object(), atMs};
}

void PaperMode::enter(view::Camera& camera, DocumentController& doc, double clockMs) {
  enabled_ = true;
  clockMs_ = clockMs;
  if (!view::isPaperCamera(camera)) {
    view::PaperView v;
    v.centre = camera.target.head<2>();
    v.width = camera.width;
    v.height = camera.height;
    v.scale = camera.height / 2.5;
    camera = cameraFor(v, camera, options_.navigation);
  }
  submitCamera(camera, doc, clockMs);
}

void PaperMode::leave(view::Camera& camera, DocumentController& doc, double clockMs) {
  if (rotation_) {
    finishRotation(camera, doc, clockMs);
  }
  turn_.reset();
  drag_ = Drag::None;
  enabled_ = false;
}

void showOpenedPage(view::Camera& camera, DocumentController& doc, double clockMs) {
  if (const auto page = tools::sketchbook::currentPageCamera(doc.session().document(), camera)) {
    camera = *page;
    submitCamera(camera, doc, clockMs);
  }
}

bool PaperMode::busy() const {
  return drag_ != Drag::None || turn_.has_value() || rotation_.has_value();
}

void submitCamera(const view::Camera& camera, DocumentController& doc, double clockMs) {
  const session::Session& s = doc.session();
  if (!s.hasCamera() || !(s.camera() == camera)) {
    doc.submit(session::CameraEvent{camera, doc.sessionTime(clockMs)});
  }
}

void PaperMode::finishRotation(view::Camera& camera, DocumentController& doc, double clockMs) {
  camera = rotation_->target.camera;
  rotation_.reset();
  submitCamera(camera, doc, clockMs);
}

Vec2 cornerOf(PageAction action, const view::Camera& camera) {
  const auto w = static_cast<double>(camera.width);
  const auto h = static_cast<double>(camera.height);
  switch (action) {
    case PageAction::Tear:
      return {w, 0.0};
    case PageAction::LeafBack:
      return {0.0, h};
    case PageAction::Flip:
    case PageAction::LeafForward:
      return {w, h};
  }
  return {w, h};
}

Vec2 farPoint(const Vec2& corner, const view::Camera& camera) {
  const Vec2 opposite = Vec2(camera.width, camera.height) - corner;
  return corner + 2.1 * (opposite - corner);  // the fold passes beyond the opposite corner
}

void PaperMode::startTurn(PageAction action, const view::Camera& camera, DocumentController& doc,
                          double clockMs) {
  if (turn_) {
    return;
  }
  const session::CommandEvent c = pageCommand(action, doc.sessionTime(clockMs));
  if (wouldFail(doc.session(), c)) {
    doc.submit(c);  // refused: the status line says why
    return;
  }
  Turn t;
  t.action = action;
  t.corner = cornerOf(action, camera);
  t.pointer = t.corner;
  t.from = t.corner;
  t.to = farPoint(t.corner, camera);
  t.startMs = clockMs;
  t.durationMs = options_.turnMs;
  t.animating = true;
  t.commit = true;
  turn_ = t;
}

bool PaperMode::handle(const InputEvent& e, view::Camera& camera, DocumentController& doc) {
  using Kind = InputEvent::Kind;
  clockMs_ = std::max(clockMs_, e.timeMs);
  if (!enabled_ || !view::isPaperCamera(camera)) {
    return false;
  }
  const Vec2 pin = view::pinPixel(camera.width, camera.height, options_.navigation);
  switch (e.kind) {
    case Kind::MouseDown: {
      if (drag_ != Drag::None) {
        return true;
      }
      if (turn_) {
        return true;  // a page is turning
      }
      if (rotation_) {
        finishRotation(camera, doc, e.timeMs);  // the pen is back: the paper stops turning
      }
      last_ = e.position;
      if (e.button == MouseButton::Left && !e.modifiers.alt) {
        for (const PageAction a : {PageAction::Flip, PageAction::Tear, PageAction::LeafBack}) {
          const Vec2 corner = cornerOf(a, camera);
          if ((e.position - corner).cwiseAbs().maxCoeff() <= options_.cornerPx) {
            const session::CommandEvent c = pageCommand(a, doc.sessionTime(e.timeMs));
            if (wouldFail(doc.session(), c)) {
              doc.submit(c);  // refused: the status line says why
              return true;
            }
            Turn t;
            t.action = a;
            t.corner = corner;
            t.pointer = e.position;
            turn_ = t;
            drag_ = Drag::Turn;
            return true;
          }
        }
        return false;  // a stroke
      }
      const bool pan = e.button == MouseButton::Middle || e.modifiers.shift;
      drag_ = pan ? Drag::Pan : Drag::ZoomRotate;
      return true;
    }
    case Kind::MouseMove: {
      if (drag_ == Drag::None) {
        return false;
      }
      const view::PaperView v = view::paperViewOf(camera);
      if (drag_ == Drag::Turn && turn_) {
        turn_->pointer = e.position;
      } else if (drag_ == Drag::ZoomRotate) {
        camera = cameraFor(view::zoomRotateAboutPin(v, pin, last_, e.position, options_.navigation),
                           camera, options_.navigation);
      } else if (drag_ == Drag::Pan) {
        const Vec2 d = e.position - last_;
        camera = cameraFor(view::panPaper(v, d.x(), d.y()), camera, options_.navigation);
      }
      last_ = e.position;
      return true;
    }
    case Kind::MouseUp: {
      if (drag_ == Drag::None) {
        return false;
      }
      if (drag_ == Drag::Turn && turn_) {
        const double diagonal = std::hypot(camera.width, camera.height);
        turn_->commit =
            (turn_->pointer - turn_->corner).norm() > options_.commitFraction * diagonal;
        turn_->from = turn_->pointer;
        turn_->to = turn_->commit ? farPoint(turn_->corner, camera) : turn_->corner;
        turn_->startMs = e.timeMs;
        turn_->durationMs = options_.settleMs;
        turn_->animating = true;
      } else {
        submitCamera(camera, doc, e.timeMs);
      }
      drag_ = Drag::None;
      return true;
    }
    case Kind::Scroll: {
      const view::PaperView v = view::paperViewOf(camera);
      camera = cameraFor(view::zoomAboutPixel(v, pin, std::pow(options_.zoomPerStep, -e.scroll),
                                              options_.navigation),
                         camera, options_.navigation);
      submitCamera(camera, doc, e.timeMs);
      return true;
    }
    case Kind::Key: {
      if (e.modifiers.ctrl) {
        return false;
      }
      switch (e.key) {
        case 'f':
          startTurn(PageAction::Flip, camera, doc, e.timeMs);
          return true;
        case 't':
          startTurn(PageAction::Tear, camera, doc, e.timeMs);
          return true;
        case 'b':
          startTurn(PageAction::LeafBack, camera, doc, e.timeMs);
          return true;
        case 'n':
          startTurn(PageAction::LeafForward, camera, doc, e.timeMs);
          return true;
        case 'r': {
          const bool on = tools::sketchbook::sketchbookOf(doc.session().document()).autoRotate;
          doc.submit(
              session::CommandEvent{"paper_auto_rotate", {{"on", !on}}, doc.sessionTime(e.timeMs)});
          return true;
        }
        case 'o': {  // upright again, about the viewport's centre, animated
          if (rotation_ || turn_) {
            return true;
          }
          Rotation r;
          r.target.from = view::paperViewOf(camera);
          r.target.turn.pivotPx = {0.5 * camera.width, 0.5 * camera.height};
          r.target.turn.radians = -r.target.from.angle;
          r.target.to =
              view::rotateAboutPixel(r.target.from, r.target.turn.pivotPx, r.target.turn.radians);
          r.target.camera = cameraFor(r.target.to, camera, options_.navigation);
          r.startMs = e.timeMs;
          rotation_ = r;
          return true;
        }
        default:
          return false;
      }
    }
  }
  return false;
}

void PaperMode::tick(double clockMs, view::Camera& camera, DocumentController& doc) {
  clockMs_ = std::max(clockMs_, clockMs);
  if (!enabled_) {
    return;
  }
  if (turn_ && turn_->animating) {
    const double t = turn_->durationMs > 0 ? (clockMs_ - turn_->startMs) / turn_->durationMs : 1;
    turn_->pointer = turn_->from + smooth(t) * (turn_->to - turn_->from);
    if (t >= 1.0) {
      const Turn done = *turn_;
      turn_.reset();
      if (done.commit && doc.submit(pageCommand(done.action, doc.sessionTime(clockMs_)))) {
        showOpenedPage(camera, doc, clockMs_);
      }
    }
  }
  if (rotation_) {
    const double t = (clockMs_ - rotation_->startMs) / options_.rotateMs;
    if (t >= 1.0) {
      finishRotation(camera, doc, clockMs_);
    } else {
      const session::AutoRotation& r = rotation_->target;
      camera = cameraFor(view::interpolatePaperView(r.from, r.to, r.turn.pivotPx, smooth(t)),
                         camera, options_.navigation);
    }
    return;
  }
  if (busy() || !view::isPaperCamera(camera)) {
    return;
  }
  const session::Session& s = doc.session();
  if (!s.hasCamera() || !(s.camera() == camera)) {
    return;  // the view moved and is not recorded yet
  }
  if (auto due = session::dueAutoRotation(s, doc.sessionTime(clockMs_), options_.autoRotation)) {
    if (due->from.width == camera.width && due->from.height == camera.height) {
      rotation_ = Rotation{*due, clockMs_};
    }
  }
}

PaperOverlay PaperMode::overlay(const view::Camera& camera, const DocumentController& doc) const {
  PaperOverlay out;
  if (!enabled_ || !view::isPaperCamera(camera)) {
    return out;
  }
  const view::PaperView v = view::paperViewOf(camera);
  const auto w = static_cast<double>(camera.width);
  const auto h = static_cast<double>(camera.height);
  // The corners to grab: small dog-ears.
  constexpr double kEar = 26.0;
  for (const PageAction a : {PageAction::Flip, PageAction::Tear, PageAction::LeafBack}) {
    const Vec2 c = cornerOf(a, camera);
    const Vec2 inward(c.x() > 0 ? -kEar : kEar, c.y() > 0 ? -kEar : kEar);
    out.shapes.push_back({{c, c + Vec2(inward.x(), 0), c + Vec2(0, inward.y())}, kDogEar, true});
  }
  // The pin: a crosshair.
  const Vec2 pin = view::pinPixel(camera.width, camera.height, options_.navigation);
  out.shapes.push_back({{pin - Vec2(16, 0), pin + Vec2(16, 0)}, kInk, false, false, 1.5f});
  out.shapes.push_back({{pin - Vec2(0, 16), pin + Vec2(0, 16)}, kInk, false, false, 1.5f});
  out.shapes.push_back({circle(pin, 7), kInk, false, true, 1.5f});
  // The orientation indicator: a grey triangle in the corner, pointing to the page's up.
  const Vec2 corner(40, 40);
  const std::array<Vec2, 3> tri = view::orientationIndicator(v, corner, 44);
  out.shapes.push_back({circle(corner, 27), {0.6f, 0.6f, 0.62f, 0.5f}, false, true, 1.0f});
  out.shapes.push_back({{tri[0], tri[1], tri[2]}, kIndicator, true});
  // The page being turned.
  if (turn_) {
    const PageFold fold = foldPage({0, 0}, {w, h}, turn_->corner, turn_->pointer);
    if (!fold.lifted.empty()) {
      out.shapes.push_back({fold.lifted, kPageBeneath, true});
      // The page beneath, where the sheet is lifted: its curves as it will open (the view it was
      // left in, else this one). A flip or tear off the last page uncovers a new blank page.
      const document::Document& d = doc.session().document();
      const tools::sketchbook::Sketchbook book = tools::sketchbook::sketchbookOf(d);
      const std::optional<int> beneath = turn_->action == PageAction::LeafBack
                                             ? tools::sketchbook::pageBefore(book)
                                             : tools::sketchbook::pageAfter(book);
      if (beneath) {
        const view::Camera seen =
            tools::sketchbook::pageCamera(d, *beneath, camera).value_or(camera);
        for (const document::Curve* c : tools::sketchbook::pageCurves(d, *beneath)) {
          std::vector<Vec2> px;
          px.reserve(c->points.size());
          for (const Vec3& p : c->points) {
            px.emplace_back(seen.project(p).head<2>());
          }
          for (std::vector<Vec2>& part : clipToConvex(px, fold.lifted)) {
            out.shapes.push_back(
                {std::move(part), kCurveStyle.curveColor, false, false, kCurveStyle.curveWidth});
          }
        }
      }
      const bool tear = turn_->action == PageAction::Tear;
      out.shapes.push_back({fold.flap, tear ? kTornBack : kPageBack, true, false, 1.5f, true});
      out.shapes.push_back({fold.flap, {0.45f, 0.43f, 0.40f, 0.6f}, false, true, 1.0f, true});
      if (fold.fold.size() == 2) {
        std::vector<Vec2> crease;
        const Vec2 a = fold.fold[0];
        const Vec2 b = fold.fold[1];
        const int teeth = tear ? std::max(2, static_cast<int>((b - a).norm() / 14.0)) : 1;
        const Vec2 across = Vec2(-(b - a).y(), (b - a).x()).normalized() * 5.0;
        for (int i = 0; i <= teeth; ++i) {  // a torn edge is ragged
          crease.emplace_back(a + (b - a) * i / teeth +
                              (tear && i % 2 == 1 ? across : Vec2::Zero()));
        }
        out.shapes.push_back({crease, kShadow, false, false, tear ? 2.0f : 4.0f, true});
      }
    }
  }
  const tools::sketchbook::Sketchbook book =
      tools::sketchbook::sketchbookOf(doc.session().document());
  out.label = "page " + std::to_string(book.position(book.current) + 1) + " of " +
              std::to_string(book.pages.size()) + (book.autoRotate ? "" : "   (auto-rotate off)");
  out.labelPx = {0.5 * w - 40.0, h - 28.0};
  return out;
}

}  // namespace skein::app
