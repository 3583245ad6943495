#include "skein/tools/ink/ink_service.h"

#include "skein/error.h"
#include "skein/geometry/bounding_box.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/plane/plane_tool.h"
#include "skein/tools/sketchbook/sketchbook.h"
#include "skein/view/paper_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skein::tools::ink {
namespace {

geometry::Polyline2 pixelsOf(const std::vector<Vec2>& pixels) {
  return {pixels.begin(), pixels.end()};
}

std::vector<Vec2> polylineOf(const geometry::BSpline2& spline, double tolerance) {
  const geometry::Polyline2 p = spline.polyline(tolerance);
  return {p.begin(), p.end()};
}

// A world-space cubic B-spline through the curve's points, within `relative` of its size.
geometry::BSpline3 worldSpline(const Polyline3& points, double relative) {
  geometry::BoundingBox box;
  for (const Vec3& p : points) {
    box.extend(p);
  }
  geometry::CurveFitOptions fit;
  const double size = std::max(box.diagonal(), 1e-9);
  fit.tolerance = relative * size;
  fit.errorWindow = 0.02 * size;
  fit.cornerWindow = 0.01 * size;
  fit.duplicateDistance = 1e-9 * size;
  geometry::PolylineN<3> samples(points.begin(), points.end());
  return geometry::fitCurve<3>(samples, fit).curve;
}

// The curve (with its world B-spline, unless options.worldSpline is off) through points already
// projected by the tool.
document::Curve curveThrough(Polyline3 points, const InkOptions& options) {
  document::Curve c;
  c.points = std::move(points);
  if (!options.worldSpline) {
    return c;
  }
  c.data.set(
      kSplineKey,
      document::makeData(kSplineKey, WorldSpline{worldSpline(c.points, options.splineTolerance)}));
  return c;
}

// Whether two planes are one (normals parallel either way round, each point on the other), to
// rounding: a plane given by another point or a normal computed from another camera is the same.
bool samePlane(const geometry::Plane& a, const geometry::Plane& b) {
  const Vec3 na = a.normal.normalized();
  const Vec3 nb = b.normal.normalized();
  const double offset = 1e-9 * (1.0 + a.point.norm() + b.point.norm());
  return std::abs(na.dot(nb)) >= 1.0 - 1e-12 && std::abs(na.dot(b.point - a.point)) <= offset &&
         std::abs(nb.dot(a.point - b.point)) <= offset;
}

// Whether `camera` sees the plane well at the world points: each in front of it, its viewing ray
// within maxAngleDeg of the plane's normal (see InkOptions::maxPlaneViewAngleDeg).
bool seesPlaneWell(const view::Camera& camera, const geometry::Plane& plane,
                   const Polyline3& points, double maxAngleDeg) {
  const double minCos = std::cos(maxAngleDeg * std::numbers::pi / 180.0);
  const Vec3 n = plane.normal.normalized();
  const bool perspective = camera.projection == view::Projection::Perspective;
  return std::all_of(points.begin(), points.end(), [&](const Vec3& p) {
    if (perspective && !(camera.viewDepth(p) > 0.0)) {
      return false;  // behind the eye
    }
    const Vec3 d = perspective ? Vec3((p - camera.eye).normalized()) : camera.forward();
    return std::abs(d.dot(n)) >= minCos;
  });
}

// The sketch surface a stroke is drawn on: the tool's name for it, and the plane when it is one.
struct Surface {
  const std::string& name;
  const std::optional<geometry::Plane>& plane;
};

// The wet curve a stroke would refine, and whether its pixels must be mapped into the wet
// curve's camera first (drawn in another view of the same plane).
struct Refinable {
  const WetCurve* wet = nullptr;
  bool mapped = false;
};

// The wet curve of the document, when it is the one a stroke of (tool, surface, camera) at
// `atMs` would refine: the same tool, layer and surface (on a plane: the same plane; otherwise the
// same name and camera), not dry yet; from another camera only on a plane both cameras see well
// at the stroke's points `world`.
Refinable refinable(const ToolContext& context, const std::string& layer, std::string_view tool,
                    const Surface& surface, const Polyline3& world, const InkOptions& options) {
  const auto* wet = context.document.toolState.get<WetCurve>(kWetCurveKey);
  if (wet == nullptr || wet->tool != tool || wet->plane.has_value() != surface.plane.has_value()) {
    return {};
  }
  if (surface.plane ? !samePlane(*wet->plane, *surface.plane) : wet->surface != surface.name) {
    return {};
  }
  const document::Layer* on = context.document.layerOf(wet->curve);
  if (on == nullptr || on->name != layer) {
    return {};
  }
  if (!context.atMs ||
      *context.atMs > dryAtMs(wet->spans, wetCurveDrying(context.document, *wet, options))) {
    return {};  // dried before this stroke began (an untimed stroke comes long after)
  }
  if (wet->camera == context.camera) {
    return {wet, false};
  }
  if (!surface.plane ||
      !seesPlaneWell(context.camera, *surface.plane, world, options.maxPlaneViewAngleDeg) ||
      !seesPlaneWell(wet->camera, *surface.plane, world, options.maxPlaneViewAngleDeg)) {
    return {};  // another view of a surface that is no plane, or a plane seen near edge-on
  }
  return {wet, true};
}

// The stroke's pixels as the wet curve's camera sees the same points of the plane (`world`, the
// stroke's points on it): between two paper cameras the page mapping, otherwise the projection of
// the points.
std::vector<Vec2> intoWetCamera(const view::Camera& camera, const WetCurve& wet,
                                const std::vector<Vec2>& pixels, const Polyline3& world) {
  if (view::isPaperCamera(camera) && view::isPaperCamera(wet.camera)) {
    return view::transferPaperPixels(camera, wet.camera, pixels);
  }
  std::vector<Vec2> out;
  out.reserve(world.size());
  for (const Vec3& p : world) {
    out.emplace_back(wet.camera.project(p).head<2>());
  }
  return out;
}

// The wet curve made dry: the same curve without its faint stroke curves.
document::Curve driedCurve(const document::Curve& wet) {
  document::Curve c = wet;
  c.data.set(kStrokeCurvesKey, nullptr);
  return c;
}

double lengthOf(const Polyline3& p) {
  double sum = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    sum += (p[i] - p[i - 1]).norm();
  }
  return sum;
}

double lengthOf(const std::vector<Vec2>& p) {
  double sum = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    sum += (p[i] - p[i - 1]).norm();
  }
  return sum;
}

// A dry curve a stroke may oversketch, repair or connect to, as the stroke's camera sees it.
struct Candidate {
  const document::Curve* curve = nullptr;
  geometry::BSpline3 spline;
  SeenCurve seen;
};

// The pixel box a stroke (or a wet curve) reaches, and how far beyond it a curve may lie and
// still be oversketched, repaired or connected to.
struct PixelWindow {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = Vec2::Constant(-std::numeric_limits<double>::infinity());
  double margin = 0.0;  // px
};

PixelWindow pixelWindow(const std::vector<Vec2>& px, const InkOptions& options) {
  PixelWindow w;
  for (const Vec2& p : px) {
    w.lo = w.lo.cwiseMin(p);
    w.hi = w.hi.cwiseMax(p);
  }
  w.margin = std::max(options.join.nearDistance, options.join.connectDistance);
  return w;
}

// The pixels of points of `spline` at evenly spaced parameters, about 2 px apart; nullopt when a
// point is behind the eye, or when the curve's polyline `points` is not within the window's
// margin of its box (checked first: far curves cost one projection of their polyline).
std::optional<SeenCurve> seenBy(const view::Camera& camera, const geometry::BSpline3& spline,
                                const Polyline3& points, const PixelWindow& window) {
  const Vec2& lo = window.lo;
  const Vec2& hi = window.hi;
  const double margin = window.margin;
  const auto visible = [&camera](const Vec3& p) {
    return camera.projection != view::Projection::Perspective || camera.viewDepth(p) > 0.0;
  };
  double px = 0.0;
  Vec2 clo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 chi = -clo;
  Vec2 previous = Vec2::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!visible(points[i])) {
      return std::nullopt;
    }
    const Vec2 q = camera.project(points[i]).head<2>();
    px += i > 0 ? (q - previous).norm() : 0.0;
    previous = q;
    clo = clo.cwiseMin(q);
    chi = chi.cwiseMax(q);
  }
  if (!((clo.array() <= hi.array() + margin).all() && (lo.array() <= chi.array() + margin).all())) {
    return std::nullopt;
  }
  const int n = std::clamp(static_cast<int>(px / 2.0), 16, 1000);
  SeenCurve seen;
  const double t0 = spline.startParameter();
  const double t1 = spline.endParameter();
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + (t1 - t0) * i / n;
    const Vec3 p = spline.evaluate(t);
    if (!visible(p)) {
      return std::nullopt;
    }
    seen.pixels.emplace_back(camera.project(p).head<2>());
    seen.parameters.push_back(t);
  }
  return seen;
}

// Whether the curve lies on the stroke's sketch surface: the surface points under 5 of its pixels
// are within `tolerance` (world units) of the curve's points there.
bool onSurface(const Candidate& c, const Projector& project, double tolerance) {
  std::vector<Vec2> px;
  std::vector<Vec3> world;
  const std::size_t n = c.seen.pixels.size();
  for (std::size_t k = 0; k < 5; ++k) {
    const std::size_t i = (n - 1) * k / 4;
    px.push_back(c.seen.pixels[i]);
    world.push_back(c.spline.evaluate(c.seen.parameters[i]));
  }
  try {
    const Polyline3 q = project(px);
    for (std::size_t k = 0; k < q.size(); ++k) {
      if (!((q[k] - world[k]).norm() <= tolerance)) {
        return false;
      }
    }
  } catch (const InputError&) {
    return false;  // a ray misses the surface: the curve is not on it
  }
  return true;
}

// The dry curves of `tool` in the layer near the stroke's pixels that lie on its surface. The
// wet curve counts dry (`dried` holds its dried copy).
std::vector<Candidate> candidates(const ToolContext& context, const std::string& layer,
                                  std::string_view tool, const std::vector<Vec2>& strokePx,
                                  const Projector& project, double worldPerPixel,
                                  const InkOptions& options,
                                  std::optional<document::Curve>& dried) {
  std::vector<Candidate> out;
  const PixelWindow window = pixelWindow(strokePx, options);
  const auto* wet = context.document.toolState.get<WetCurve>(kWetCurveKey);
  for (const document::Curve& c : context.document.layer(layer).curves) {
    const auto* spline = c.data.get<WorldSpline>(kSplineKey);
    if (c.tool != tool || spline == nullptr || spline->spline.degree != 3 ||
        !sketchbook::onCurrentPage(context.document, c)) {
      continue;  // not a curve of this tool, or on another page of the sketchbook
    }
    std::optional<SeenCurve> seen = seenBy(context.camera, spline->spline, c.points, window);
    if (!seen) {
      continue;
    }
    Candidate k{&c, spline->spline, std::move(*seen)};
    if (!onSurface(k, project, options.onSurfaceDistance * worldPerPixel)) {
      continue;
    }
    if (wet != nullptr && wet->curve == c.id) {
      dried = driedCurve(c);
      k.curve = &*dried;
    }
    out.push_back(std::move(k));
  }
  return out;
}

std::vector<SeenCurve> seenCurves(const std::vector<Candidate>& cs) {
  std::vector<SeenCurve> out;
  out.reserve(cs.size());
  for (const Candidate& c : cs) {
    out.push_back(c.seen);
  }
  return out;
}

// The splice options in world units.
geometry::CurveSpliceOptions worldSplice(const InkOptions& options, double worldPerPixel) {
  geometry::CurveSpliceOptions o = options.splice;
  o.blendLength *= worldPerPixel;
  o.sampleSpacing *= worldPerPixel;
  o.spanLength *= worldPerPixel;
  o.tolerance *= worldPerPixel;
  return o;
}

// `base` with a new spline (and its polyline) and more strokes; dry (no stroke curves).
document::Curve withSpline(const document::Curve& base, geometry::BSpline3 spline,
                           const std::vector<document::DrawnStroke>& strokes,
                           double polylineTolerance) {
  document::Curve c = base;
  const std::vector<Vec3> p = spline.polyline(polylineTolerance);
  c.points.assign(p.begin(), p.end());
  c.strokes.insert(c.strokes.end(), strokes.begin(), strokes.end());
  c.data.set(kStrokeCurvesKey, nullptr);
  c.data.set(kSplineKey, document::makeData(kSplineKey, WorldSpline{std::move(spline)}));
  return c;
}

// Whether anything in the document is built on the curve (a surface it bounds, engine data naming
// it): such a curve is kept, never removed by a join.
bool referenced(const document::Document& doc, const document::Id& id) {
  return document::withDependents(doc, {id}).size() > 1;
}

// A splice of dry curves (`cs`) and `part` (world points in the stroke's direction; reversed here
// when join.reverseStroke): the target replaced by the kept parts and the part between them, C1,
// gaining the strokes `added` (a repair's target also the other curve's, before them); a repair's
// other curve removed, with the tool state naming it but the wet curve's. `what` says what was
// done. Nullopt when a repair would remove a curve something is built on (both curves are).
std::optional<document::Edit> spliceEdit(const document::Document& doc, const StrokeJoin& join,
                                         const std::vector<Candidate>& cs, Polyline3 part,
                                         double worldPerPixel, const InkOptions& options,
                                         const std::vector<document::DrawnStroke>& added,
                                         std::string& what) {
  if (join.reverseStroke) {
    std::reverse(part.begin(), part.end());
  }
  // Kept parts, each curve run the way the stroke goes.
  std::vector<geometry::BSpline3> turned;  // reversed splines, kept alive for the splice
  turned.reserve(2);
  const auto kept =
      [&cs, &turned](const std::optional<JoinEnd>& end) -> std::optional<geometry::KeptPart<3>> {
    if (!end) {
      return std::nullopt;
    }
    const geometry::BSpline3& s = cs[end->curve].spline;
    if (end->forward) {
      return geometry::KeptPart<3>{&s, end->parameter};
    }
    turned.push_back(geometry::reversed(s));
    return geometry::KeptPart<3>{&turned.back(),
                                 s.startParameter() + s.endParameter() - end->parameter};
  };
  const std::optional<geometry::KeptPart<3>> head = kept(join.head);
  const std::optional<geometry::KeptPart<3>> tail = kept(join.tail);
  const geometry::BSpline3 spline =
      geometry::spliceCurves<3>(head, part, tail, worldSplice(options, worldPerPixel));

  document::Edit edit;
  const document::Curve* target = cs[join.target].curve;
  const document::Curve* other = nullptr;
  if (join.repair) {
    other = cs[(join.head->curve == join.target ? join.tail : join.head)->curve].curve;
    if (referenced(doc, other->id)) {
      if (referenced(doc, target->id)) {
        return std::nullopt;  // both carry surfaces: neither may go
      }
      std::swap(target, other);  // keep the curve that is built on (its id), remove the other
    }
  }
  std::vector<document::DrawnStroke> strokes;
  if (other != nullptr) {
    strokes = other->strokes;  // the joined curve keeps both curves' strokes
  }
  strokes.insert(strokes.end(), added.begin(), added.end());
  edit.replacements.emplace_back(
      withSpline(*target, spline, strokes, options.polylineTolerance * worldPerPixel));
  what = join.repair ? "joined " + target->id + " and " + other->id + " into " + target->id
                     : target->id;
  if (other != nullptr) {
    edit.removals.push_back(other->id);
    for (document::StateChange& s : document::clearStateReferring(doc, {other->id})) {
      if (s.key != kWetCurveKey) {
        edit.stateChanges.push_back(std::move(s));
      }
    }
  }
  return edit;
}

// The edit of an oversketch or repair: the target replaced by the splice, a repair's other curve
// removed, whatever was wet dried. Nullopt when a repair would remove a curve something is built
// on (both curves are).
std::optional<document::Edit> joinEdit(const ToolContext& context, const ToolRequest& request,
                                       const StrokeJoin& join, const std::vector<Candidate>& cs,
                                       Polyline3 part, double worldPerPixel,
                                       const InkOptions& options, StrokeOutcome* outcome) {
  const document::Document& doc = context.document;
  std::string what;
  std::optional<document::Edit> edit = spliceEdit(doc, join, cs, std::move(part), worldPerPixel,
                                                  options, {drawnStroke(context, request)}, what);
  if (!edit) {
    return std::nullopt;
  }
  edit->label = join.repair ? "repair stroke" : "oversketch";
  // Whatever was wet dries, unless it is the curve replaced or removed here (already dried).
  const document::Edit dry = dryWetCurve(doc);
  for (const document::Item& r : dry.replacements) {
    const document::Id& id = document::itemId(r);
    if (std::none_of(edit->replacements.begin(), edit->replacements.end(),
                     [&id](const document::Item& i) { return document::itemId(i) == id; }) &&
        std::find(edit->removals.begin(), edit->removals.end(), id) == edit->removals.end()) {
      edit->replacements.insert(edit->replacements.begin(), r);
    }
  }
  edit->stateChanges.insert(edit->stateChanges.begin(), dry.stateChanges.begin(),
                            dry.stateChanges.end());
  if (outcome != nullptr) {
    outcome->detail +=
        (outcome->detail.empty() ? "" : "; ") + (join.repair ? what : "oversketched " + what);
  }
  return edit;
}

// The connection of the dry curve `curve` (a new curve that has settled: dry, `part` its world
// points finely, `pixels` its pixels in the camera `cs` are seen in, `worldPerPixel` there) to
// the curves of `cs` it starts or ends tangentially at the end of: the splice, the curve removed
// and the tool state naming it cleared. Nullopt when it connects to none, or when something is
// built on the curve or on both curves it would join.
std::optional<document::Edit> connectionEdit(const document::Document& doc,
                                             const document::Curve& curve,
                                             const std::vector<Vec2>& pixels, Polyline3 part,
                                             const std::vector<Candidate>& cs, double worldPerPixel,
                                             const InkOptions& options, std::string& what) {
  const std::optional<StrokeJoin> join = findCurveConnection(pixels, seenCurves(cs), options.join);
  if (!join || referenced(doc, curve.id)) {
    return std::nullopt;
  }
  std::optional<document::Edit> edit =
      spliceEdit(doc, *join, cs, std::move(part), worldPerPixel, options, curve.strokes, what);
  if (!edit) {
    return std::nullopt;
  }
  edit->label = "connect curves";
  if (join->repair) {  // "c1 and c3": the curve kept, and the other one, joined into it
    what = document::itemId(edit->replacements.front()) + " and " + edit->removals.front();
  }
  edit->removals.push_back(curve.id);
  for (document::StateChange& s : document::clearStateReferring(doc, {curve.id})) {
    if (s.key != kWetCurveKey &&  // the curve has dried: nothing is wet
        std::none_of(edit->stateChanges.begin(), edit->stateChanges.end(),
                     [&s](const document::StateChange& t) { return t.key == s.key; })) {
      edit->stateChanges.push_back(std::move(s));
    }
  }
  return edit;
}

// The ids of the curves a connection joins.
std::vector<document::Id> joinedIds(const StrokeJoin& join, const std::vector<Candidate>& cs) {
  std::vector<document::Id> ids;
  for (const std::optional<JoinEnd>& end : {join.head, join.tail}) {
    if (end) {
      ids.push_back(cs[end->curve].curve->id);
    }
  }
  return ids;
}

// The dry curves the wet curve (its world points `points`, refined by the stroke) would connect to
// if it settled now, seen by the stroke's camera (the wet curve itself is no candidate).
std::vector<document::Id> connectableCurves(const ToolContext& context, const std::string& layer,
                                            std::string_view tool, const Polyline3& points,
                                            const Projector& project, const InkOptions& options) {
  std::vector<Vec2> px;
  px.reserve(points.size());
  for (const Vec3& p : points) {
    if (context.camera.projection == view::Projection::Perspective &&
        !(context.camera.viewDepth(p) > 0.0)) {
      return {};  // behind the eye: not seen, no connection
    }
    px.emplace_back(context.camera.project(p).head<2>());
  }
  const double pxLength = lengthOf(px);
  const double worldPerPixel = pxLength > 0.0 ? lengthOf(points) / pxLength : 1.0;
  std::optional<document::Curve> dried;
  std::vector<Candidate> cs =
      candidates(context, layer, tool, px, project, worldPerPixel, options, dried);
  if (dried) {
    const document::Id& self = dried->id;
    std::erase_if(cs, [&self](const Candidate& k) { return k.curve->id == self; });
  }
  const std::optional<StrokeJoin> link = findCurveConnection(px, seenCurves(cs), options.join);
  return link ? joinedIds(*link, cs) : std::vector<document::Id>{};
}

}  // namespace

document::Edit dryWetCurve(const document::Document& doc) {
  document::Edit edit;
  const auto* wet = doc.toolState.get<WetCurve>(kWetCurveKey);
  if (wet == nullptr) {
    return edit;
  }
  edit.label = "dry ink";
  if (const document::Curve* c = doc.findCurve(wet->curve)) {
    edit.replacements.emplace_back(driedCurve(*c));
  }
  edit.stateChanges.push_back({kWetCurveKey, nullptr});
  return edit;
}

std::optional<Settling> settleWetCurve(const document::Document& doc, const InkOptions& options) {
  const auto* wet = doc.toolState.get<WetCurve>(kWetCurveKey);
  const document::Curve* curve = wet != nullptr ? doc.findCurve(wet->curve) : nullptr;
  const auto* own = curve != nullptr ? curve->data.get<WorldSpline>(kSplineKey) : nullptr;
  if (own == nullptr || wet->connectable.empty()) {
    return std::nullopt;
  }
  // The curve as its estimate is: pixels of the wet curve's camera, and the dry curves it named,
  // seen there (its strokes may have come from other views of its plane; the estimate is there).
  const std::vector<Vec2> px = polylineOf(wet->estimate.curve, options.polylineTolerance);
  const PixelWindow window = pixelWindow(px, options);
  const document::Layer* layer = doc.layerOf(curve->id);
  std::vector<Candidate> cs;
  for (const document::Id& id : wet->connectable) {
    const document::Curve* c = doc.findCurve(id);
    const auto* spline = c != nullptr ? c->data.get<WorldSpline>(kSplineKey) : nullptr;
    if (spline == nullptr || id == curve->id || doc.layerOf(id) != layer || c->tool != wet->tool ||
        spline->spline.degree != 3 || !sketchbook::onCurrentPage(doc, *c)) {
      continue;  // gone, moved or changed since the stroke that named it
    }
    if (std::optional<SeenCurve> seen = seenBy(wet->camera, spline->spline, c->points, window)) {
      cs.push_back(Candidate{c, spline->spline, std::move(*seen)});
    }
  }
  const double pxLength = lengthOf(px);
  const double worldPerPixel = pxLength > 0.0 ? lengthOf(curve->points) / pxLength : 1.0;
  const std::vector<Vec3> fine = own->spline.polyline(options.splicePartTolerance * worldPerPixel);
  Settling out;
  out.dry = dryWetCurve(doc);
  std::string what;
  std::optional<document::Edit> connect =
      connectionEdit(doc, driedCurve(*curve), px, Polyline3(fine.begin(), fine.end()), cs,
                     worldPerPixel, options, what);
  if (!connect) {
    return std::nullopt;
  }
  out.connect = std::move(*connect);
  out.detail = "settled: connected " + curve->id + " to " + what;
  return out;
}

bool wetCurveDriedBy(const document::Document& doc, std::optional<double> atMs,
                     const InkOptions& options) {
  const auto* wet = doc.toolState.get<WetCurve>(kWetCurveKey);
  return wet != nullptr &&
         (!atMs || *atMs > dryAtMs(wet->spans, wetCurveDrying(doc, *wet, options)));
}

bool editDriesWetCurve(const document::Document& doc, const document::Edit& edit) {
  const auto* wet = doc.toolState.get<WetCurve>(kWetCurveKey);
  if (wet == nullptr ||
      std::find(edit.removals.begin(), edit.removals.end(), wet->curve) != edit.removals.end()) {
    return false;
  }
  return std::any_of(
      edit.stateChanges.begin(), edit.stateChanges.end(), [wet](const document::StateChange& s) {
        if (s.key != kWetCurveKey) {
          return false;
        }
        const auto* next = dynamic_cast<const document::TypedData<WetCurve>*>(s.value.get());
        return next == nullptr || next->value().curve != wet->curve;
      });
}

DryingOptions wetCurveDrying(const document::Document& doc, const WetCurve& wet,
                             const InkOptions& options) {
  DryingOptions d = options.drying;
  if (sketchbook::autoRotationApplies(doc, wet.camera)) {
    d.firstStrokeHoldMs += options.rotationPauseMs;
  }
  return d;
}

double wetCurveWetness(const document::Document& doc, std::optional<double> nowMs,
                       const InkOptions& options) {
  const auto* wet = doc.toolState.get<WetCurve>(kWetCurveKey);
  return wet == nullptr ? 0.0 : wetness(wet->spans, nowMs, wetCurveDrying(doc, *wet, options));
}

std::optional<WetCurveDisplay> wetCurveDisplay(const document::Document& doc,
                                               std::optional<double> nowMs,
                                               const InkOptions& options) {
  const auto* wet = doc.toolState.get<WetCurve>(kWetCurveKey);
  const document::Curve* c = wet != nullptr ? doc.findCurve(wet->curve) : nullptr;
  if (c == nullptr) {
    return std::nullopt;
  }
  const double w = wetness(wet->spans, nowMs, wetCurveDrying(doc, *wet, options));
  if (w <= 0.0) {
    return std::nullopt;
  }
  WetCurveDisplay d;
  d.curve = c->points;
  if (const auto* strokes = c->data.get<StrokeCurves>(kStrokeCurvesKey)) {
    d.strokeCurves = strokes->curves;
  }
  d.wetness = w;
  return d;
}

namespace {

document::Edit inkStrokeOn(const ToolContext& context, const ToolRequest& request,
                           std::string_view tool, const Surface& surface, const std::string& type,
                           const Projector& project, const InkOptions& options) {
  const std::vector<Vec2> pixels = request.stroke.distinctPositions();
  // Every sample must reach the surface; the error names the one that does not.
  const Polyline3 world = project(pixels);
  const geometry::Polyline2 samples = pixelsOf(pixels);
  const StrokeSpan span{context.atMs.value_or(0.0),
                        context.atMs.value_or(0.0) + request.stroke.points.back().timeMs};
  // The stroke's own curve, for the faint display of the strokes of a wet curve.
  const geometry::StrokeEstimate<2> own = geometry::startEstimate<2>(samples, options.average);
  const Polyline3 ownCurve = project(polylineOf(own.curve, options.polylineTolerance));

  document::Edit edit;
  edit.label = std::string(tool) + " stroke";
  const Refinable r = refinable(context, request.layer, tool, surface, world, options);
  const WetCurve* wet = r.wet;
  // The stroke in the wet curve's pixels: as drawn, or, from another view of its plane, mapped
  // into its camera through the plane (and fitted there again, to be aligned with it).
  std::optional<geometry::StrokeEstimate<2>> mappedOwn;
  if (wet != nullptr && r.mapped) {
    mappedOwn = geometry::startEstimate<2>(
        pixelsOf(intoWetCamera(context.camera, *wet, pixels, world)), options.average);
  }
  if (wet != nullptr) {
    const geometry::StrokeAlignment a = geometry::alignStroke<2>(
        wet->estimate.curve, mappedOwn ? mappedOwn->curve : own.curve, options.average);
    if (!a.overlaps() || a.meanDistance > options.alongDistance) {
      wet = nullptr;  // drawn elsewhere: a new curve
    }
  }
  if (wet != nullptr) {
    // Refine the wet curve in place, in its camera's pixels, with the stroke's fit there (already
    // made: the samples are not fitted again).
    WetCurve next = *wet;
    next.estimate = geometry::refineEstimateWithCurve<2>(
        wet->estimate, mappedOwn ? mappedOwn->curve : own.curve, options.average);
    next.spans.push_back(span);
    const document::Curve& old = *context.document.findCurve(wet->curve);
    const std::vector<Vec2> estimatePx = polylineOf(next.estimate.curve, options.polylineTolerance);
    document::Curve c =
        curveThrough(mappedOwn ? plane::projectOntoPlane(wet->camera, estimatePx, *wet->plane)
                               : project(estimatePx),
                     options);
    c.id = old.id;
    c.tool = old.tool;
    c.type = old.type;
    c.closed = old.closed;
    c.strokes = old.strokes;
    c.strokes.push_back(drawnStroke(context, request));
    StrokeCurves strokes;
    if (const auto* before = old.data.get<StrokeCurves>(kStrokeCurvesKey)) {
      strokes = *before;
    }
    strokes.curves.push_back(ownCurve);
    c.data.set(kStrokeCurvesKey, document::makeData(kStrokeCurvesKey, strokes));
    // The curves it would connect to if it settled now, as this stroke's camera sees them.
    next.connectable = connectableCurves(context, request.layer, tool, c.points, project, options);
    edit.replacements.emplace_back(std::move(c));
    edit.stateChanges.push_back({kWetCurveKey, document::makeData(kWetCurveKey, next)});
    return edit;
  }
  // A dry curve it runs along: oversketch or repair.
  const std::vector<Vec2> ownPx = polylineOf(own.curve, options.polylineTolerance);
  const double pxLength = lengthOf(ownPx);
  const double worldPerPixel = pxLength > 0.0 ? lengthOf(ownCurve) / pxLength : 1.0;
  std::optional<document::Curve> dried;
  const std::vector<Candidate> cs =
      candidates(context, request.layer, tool, ownPx, project, worldPerPixel, options, dried);
  const std::vector<SeenCurve> seen = seenCurves(cs);
  const auto splicePart = [&] {
    return project(polylineOf(own.curve, options.splicePartTolerance));
  };
  if (const std::optional<StrokeJoin> join = findStrokeJoin(ownPx, seen, options.join)) {
    if (std::optional<document::Edit> joined = joinEdit(context, request, *join, cs, splicePart(),
                                                        worldPerPixel, options, request.outcome)) {
      return std::move(*joined);
    }
  }
  // A new curve: whatever was wet dries first.
  const document::Edit dry = dryWetCurve(context.document);
  edit.replacements = dry.replacements;
  document::Curve c = curveThrough(ownCurve, options);  // one stroke: the curve is its own
  c.tool = std::string(tool);
  c.type = type;
  c.strokes = {drawnStroke(context, request)};
  const document::Id newId = context.document.peekId(document::ItemKind::Curve);
  // Starting or ending tangentially at curves' ends, it connects to them when it settles: while
  // wet, the wet curve names them; an untimed stroke settles at once (long after: nothing stays
  // wet), and connects in a second edit, its own undo step.
  const std::optional<StrokeJoin> link = findCurveConnection(ownPx, seen, options.join);
  if (context.atMs) {
    // Wet until it dries: later strokes along it refine it.
    c.data.set(kStrokeCurvesKey, document::makeData(kStrokeCurvesKey, StrokeCurves{{ownCurve}}));
    WetCurve next{newId,
                  std::string(tool),
                  surface.name,
                  surface.plane,
                  context.camera,
                  {span},
                  own,
                  link ? joinedIds(*link, cs) : std::vector<document::Id>{}};
    edit.stateChanges.push_back({kWetCurveKey, document::makeData(kWetCurveKey, next)});
  } else {
    if (!dry.stateChanges.empty()) {
      edit.stateChanges = dry.stateChanges;
    }
    if (link && request.outcome != nullptr) {
      // The document after the first edit: the wet curve dried (`cs` has its dried copy).
      document::Curve added = c;
      added.id = newId;
      std::string what;
      if (std::optional<document::Edit> connect = connectionEdit(
              context.document, added, ownPx, splicePart(), cs, worldPerPixel, options, what)) {
        request.outcome->followUps.push_back(std::move(*connect));
        request.outcome->detail +=
            (request.outcome->detail.empty() ? "" : "; ") + ("connected to " + what);
      }
    }
  }
  edit.additions.push_back({request.layer, 0, std::move(c)});
  return edit;
}

}  // namespace

document::Edit inkStroke(const ToolContext& context, const ToolRequest& request,
                         std::string_view tool, const std::string& surface, const std::string& type,
                         const Projector& project, const InkOptions& options) {
  const std::optional<geometry::Plane> none;
  return inkStrokeOn(context, request, tool, Surface{surface, none}, type, project, options);
}

document::Edit inkStroke(const ToolContext& context, const ToolRequest& request,
                         std::string_view tool, const geometry::Plane& plane,
                         const std::string& type, const Projector& project,
                         const InkOptions& options) {
  static const std::string name = "plane";
  const std::optional<geometry::Plane> on = plane;
  return inkStrokeOn(context, request, tool, Surface{name, on}, type, project, options);
}

}  // namespace skein::tools::ink
