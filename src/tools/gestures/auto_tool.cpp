#include "skein/tools/gestures/auto_tool.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"
#include "skein/geometry/local_displacement.h"
#include "skein/geometry/polyline_closest_points.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/methods3d/epipolar_tool.h"
#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/methods3d/symmetric_tool.h"
#include "skein/tools/sketchbook/sketchbook.h"
#include "skein/tools/tool_registry.h"
#include "skein/view/stroke_projection.h"
#include "skein/view/symmetric_reconstruction.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <tuple>

namespace skein::tools::gestures {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

nlohmann::json vec(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  std::array<char, 160> buffer{};
  std::snprintf(buffer.data(), buffer.size(), format, a, b, c);
  return buffer.data();
}

// Even-odd point-in-polygon test (the polygon closes implicitly).
bool inside(const std::vector<Vec2>& polygon, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

// The pixel where the camera sees p, or nullopt behind the eye.
std::optional<Vec2> seen(const view::Camera& camera, const Vec3& p) {
  if (camera.projection == view::Projection::Perspective && camera.viewDepth(p) <= 0.0) {
    return std::nullopt;
  }
  return Vec2(camera.project(p).head<2>());
}

// Tool-state changes that clear whatever refers to the given ids.
void clearStateFor(const document::Document& doc, const std::vector<document::Id>& ids,
                   document::Edit& edit) {
  for (document::StateChange& c : document::clearStateReferring(doc, ids)) {
    edit.stateChanges.push_back(std::move(c));
  }
}

// Scratch-out: delete the curves it mostly covers, trim those it covers a little of.
document::Edit scratchOut(const ToolContext& context, const ScratchOutData& scratch,
                          const AutoToolOptions& options, StrokeOutcome& outcome) {
  document::Edit edit;
  edit.label = "scratch-out";
  // Over the selection's axis widget (its origin in the region): erases the widget, and with it
  // the chosen method, and nothing else (the paper's escape from the selection-and-action
  // phrase, Fig. 15c).
  const bool hasMethod = context.document.toolState.find(kMethodKey) != nullptr;
  if (const auto* sel = context.document.toolState.get<Selection>(kSelectionKey)) {
    const std::optional<Vec2> px = seen(context.camera, sel->point);
    if (px && inside(scratch.region, *px)) {
      edit.label = "erase the axis widget";
      edit.stateChanges.push_back({kSelectionKey, nullptr});
      edit.stateChanges.push_back({kMethodKey, nullptr});
      outcome.detail += hasMethod ? "; erased the axis widget: back to the default method"
                                  : "; erased the axis widget";
      return edit;
    }
  }
  std::vector<document::Id> removed;
  std::vector<document::Id> replaced;
  std::vector<document::PlacedItem> pieces;
  for (const document::Layer& layer : context.document.layers) {
    for (const document::Curve& c : layer.curves) {
      if (!sketchbook::onCurrentPage(context.document, c)) {
        continue;  // on another page of the sketchbook: out of sight
      }
      std::vector<bool> covered(c.points.size(), false);
      std::size_t count = 0;
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        const std::optional<Vec2> px = seen(context.camera, c.points[i]);
        covered[i] = px && inside(scratch.region, *px);
        count += covered[i] ? 1 : 0;
      }
      if (count == 0) {
        continue;
      }
      const double share = static_cast<double>(count) / static_cast<double>(c.points.size());
      // The uncovered runs of at least 2 points are what a trim keeps.
      std::vector<Polyline3> runs;
      Polyline3 run;
      for (std::size_t i = 0; i <= c.points.size(); ++i) {
        if (i < c.points.size() && !covered[i]) {
          run.push_back(c.points[i]);
        } else {
          if (run.size() >= 2) {
            runs.push_back(run);
          }
          run.clear();
        }
      }
      if (share >= options.deleteCoverage || scratch.cusps > options.trimMaxCusps || runs.empty()) {
        removed.push_back(c.id);
        continue;
      }
      document::Curve kept = c;
      kept.points = runs.front();
      kept.closed = false;
      kept.data = {};  // a trimmed curve is its polyline: the engine data no longer fits it
      edit.replacements.emplace_back(kept);
      replaced.push_back(c.id);
      for (std::size_t r = 1; r < runs.size(); ++r) {
        document::Curve piece = kept;
        piece.id.clear();
        piece.points = runs[r];
        pieces.push_back({layer.name, 0, std::move(piece)});
      }
    }
  }
  // Over the global axes at the world origin, covering no curve: erases the chosen method.
  if (removed.empty() && replaced.empty() && hasMethod) {
    const std::optional<Vec2> px = seen(context.camera, Vec3::Zero());
    if (px && inside(scratch.region, *px)) {
      edit.label = "erase the sketch method";
      edit.stateChanges.push_back({kMethodKey, nullptr});
      outcome.detail += "; erased the global axes' method: back to the default method";
      return edit;
    }
  }
  edit.removals = document::withDependents(context.document, removed);
  std::vector<document::Id> gone = edit.removals;
  gone.insert(gone.end(), replaced.begin(), replaced.end());
  clearStateFor(context.document, gone, edit);
  edit.additions = std::move(pieces);
  outcome.detail += "; deleted " + std::to_string(removed.size()) + ", trimmed " +
                    std::to_string(replaced.size()) + " curve(s)";
  return edit;
}

// A curve as the camera sees it, and its segments near the lasso.
struct SeenCurve {
  const document::Curve* curve = nullptr;
  std::vector<Vec2> px;
  std::vector<std::size_t> near;  // segments whose pixel bounds meet the lasso's
  geometry::SegmentRange range;   // [first near, last near + 1)
};

// Small lasso over curves whose projections cross inside it: the tightening edit, or nullopt
// when fewer than two curves cross there.
std::optional<document::Edit> tighten(const ToolContext& context, const LassoData& data,
                                      const AutoToolOptions& options, StrokeOutcome& outcome) {
  Vec2 lo = data.centre;
  Vec2 hi = data.centre;
  for (const Vec2& p : data.polygon) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<SeenCurve> seenCurves;
  for (const document::Layer& layer : context.document.layers) {
    for (const document::Curve& c : layer.curves) {
      if (c.points.size() < 2 || !sketchbook::onCurrentPage(context.document, c)) {
        continue;
      }
      SeenCurve sc;
      sc.curve = &c;
      bool front = true;
      for (const Vec3& p : c.points) {
        const std::optional<Vec2> px = seen(context.camera, p);
        front = front && px.has_value();
        sc.px.push_back(px.value_or(Vec2::Zero()));
      }
      if (!front) {
        continue;  // partly behind the eye: its crossings are not seen
      }
      for (std::size_t i = 0; i + 1 < sc.px.size(); ++i) {
        const Vec2 a = sc.px[i].cwiseMin(sc.px[i + 1]);
        const Vec2 b = sc.px[i].cwiseMax(sc.px[i + 1]);
        if ((a.array() <= hi.array()).all() && (b.array() >= lo.array()).all()) {
          sc.near.push_back(i);
        }
      }
      if (!sc.near.empty()) {
        sc.range = {sc.near.front(), sc.near.back() + 1};
        seenCurves.push_back(std::move(sc));
      }
    }
  }
  // Pairs of curves whose images cross inside the lasso.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < seenCurves.size(); ++i) {
    for (std::size_t j = i + 1; j < seenCurves.size(); ++j) {
      const SeenCurve& a = seenCurves[i];
      const SeenCurve& b = seenCurves[j];
      bool crosses = false;
      for (std::size_t si : a.near) {
        for (std::size_t sj : b.near) {
          const auto x = segmentCrossing(a.px[si], a.px[si + 1], b.px[sj], b.px[sj + 1]);
          if (x && inside(data.polygon, a.px[si] + x->first * (a.px[si + 1] - a.px[si]))) {
            crosses = true;
            break;
          }
        }
        if (crosses) {
          break;
        }
      }
      if (crosses) {
        pairs.emplace_back(i, j);
      }
    }
  }
  std::set<std::size_t> involved;
  for (const auto& [i, j] : pairs) {
    involved.insert(i);
    involved.insert(j);
  }
  if (involved.size() < 2) {
    return std::nullopt;
  }
  // Each curve's point: with two curves their closest points (near the lasso); with more, the
  // point of each nearest the mean of every crossing pair's closest-point midpoint.
  std::map<std::size_t, geometry::PolylinePoint> anchor;
  if (involved.size() == 2) {
    const auto [i, j] = pairs.front();
    const geometry::PolylineClosest closest =
        geometry::closestPointsBetween(seenCurves[i].curve->points, seenCurves[i].range,
                                       seenCurves[j].curve->points, seenCurves[j].range);
    anchor[i] = closest.a;
    anchor[j] = closest.b;
  } else {
    Vec3 mean = Vec3::Zero();
    for (const auto& [i, j] : pairs) {
      const geometry::PolylineClosest closest =
          geometry::closestPointsBetween(seenCurves[i].curve->points, seenCurves[i].range,
                                         seenCurves[j].curve->points, seenCurves[j].range);
      mean += 0.5 * (closest.a.point + closest.b.point);
    }
    mean /= static_cast<double>(pairs.size());
    for (std::size_t i : involved) {
      anchor[i] = geometry::closestPointOn(seenCurves[i].curve->points, seenCurves[i].range, mean);
    }
  }
  Vec3 target = Vec3::Zero();
  for (const auto& [i, at] : anchor) {
    target += at.point;
  }
  target /= static_cast<double>(anchor.size());

  document::Edit edit;
  edit.label = "tighten";
  Selection sel;
  sel.point = target;
  double moved = 0.0;
  std::vector<document::Id> replaced;
  for (const auto& [i, at] : anchor) {
    const document::Curve& c = *seenCurves[i].curve;
    auto [points, index] = geometry::withVertexAt(c.points, at);
    const Vec3 offset = target - points[index];
    const std::vector<double> arc = geometry::cumulativeArcLength(points);
    const double radius = std::max(options.tightenRadiusFactor * offset.norm(),
                                   options.tightenMinRadius * arc.back());
    const bool moves = offset.norm() > 0.0;
    if (moves && radius > 0.0) {
      // Vertices every twentieth of the radius where the curve moves, so that the bump is drawn
      // smoothly however sparse the curve's vertices are.
      std::tie(points, index) = geometry::subdividedNear(points, index, radius, radius / 20.0);
      points = geometry::displaceLocally(points, index, offset, radius);
    }
    points[index] = target;  // exactly
    moved = std::max(moved, offset.norm());
    if (moves || points.size() != c.points.size()) {  // else already through it (a junction)
      document::Curve kept = c;
      kept.points = std::move(points);
      if (moves) {
        kept.data.set(ink::kSplineKey, nullptr);  // the fitted spline no longer matches it
      }
      edit.replacements.emplace_back(std::move(kept));
      replaced.push_back(c.id);
    }
    if (sel.tightened.empty()) {
      sel.curve = c.id;
      sel.pointIndex = index;
    }
    sel.tightened.push_back(c.id);
  }
  clearStateFor(context.document, replaced, edit);
  edit.stateChanges.push_back({kSelectionKey, document::makeData(kSelectionKey, sel)});
  std::string names;
  for (const document::Id& id : sel.tightened) {
    names += (names.empty() ? "" : ", ") + id;
  }
  outcome.detail += "; tightened " + names + " to (" +
                    fmt("%.6g, %.6g, %.6g", target.x(), target.y(), target.z()) +
                    fmt(") (moved at most %.6g)", moved);
  return edit;
}

// Small lasso: tighten the curves crossing inside it, or else select the curve nearest the
// lasso and its point nearest the lasso's centre.
document::Edit lasso(const ToolContext& context, const LassoData& data,
                     const AutoToolOptions& options, StrokeOutcome& outcome) {
  if (std::optional<document::Edit> tightened = tighten(context, data, options, outcome)) {
    return std::move(*tightened);
  }
  document::Edit edit;
  edit.label = "select";
  double best = data.radius + options.lassoPickDistance;
  std::optional<Selection> pick;
  for (const document::Layer& layer : context.document.layers) {
    for (const document::Curve& c : layer.curves) {
      if (!sketchbook::onCurrentPage(context.document, c)) {
        continue;  // on another page of the sketchbook: out of sight
      }
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        const std::optional<Vec2> px = seen(context.camera, c.points[i]);
        if (px && (*px - data.centre).norm() < best) {
          best = (*px - data.centre).norm();
          pick = Selection{c.id, i, c.points[i]};
        }
      }
    }
  }
  if (!pick) {
    outcome.detail += "; no curve near the lasso";
    return edit;
  }
  outcome.detail += "; selected " + pick->curve;
  edit.stateChanges.push_back({kSelectionKey, document::makeData(kSelectionKey, *pick)});
  return edit;
}

}  // namespace

nlohmann::json toJson(const Selection& s) {
  nlohmann::json j = {{"curve", s.curve},
                      {"point_index", s.pointIndex},
                      {"point", {s.point.x(), s.point.y(), s.point.z()}}};
  if (!s.tightened.empty()) {
    j["tightened"] = s.tightened;
  }
  return j;
}

std::vector<document::Id> referencesOf(const Selection& s) {
  std::vector<document::Id> ids = {s.curve};
  for (const document::Id& id : s.tightened) {
    if (id != s.curve) {
      ids.push_back(id);
    }
  }
  return ids;
}

nlohmann::json toJson(const Method& m) {
  const view::Camera& c = m.camera;
  return {{"tool", m.tool},
          {"options", m.options},
          {"gesture", m.gesture},
          {"camera",
           {{"eye", vec(c.eye)},
            {"target", vec(c.target)},
            {"up", vec(c.up)},
            {"projection",
             c.projection == view::Projection::Perspective ? "perspective" : "orthographic"},
            {"fov_y_deg", c.fovYDeg},
            {"ortho_height", c.orthoHeight},
            {"viewport", {c.width, c.height}}}}};
}

std::vector<document::Id> referencesOf(const Method& m) {
  if (m.options.contains("curve") && m.options["curve"].is_string()) {
    return {m.options["curve"].get<std::string>()};
  }
  return {};
}

std::string describe(const Method& m) {
  const auto triple = [](const nlohmann::json& v) {
    return v.is_array() && v.size() == 3 ? fmt("(%.4g, %.4g, %.4g)", v[0].get<double>(),
                                               v[1].get<double>(), v[2].get<double>())
                                         : v.dump();
  };
  std::string out = m.tool + " (";
  if (m.options.contains("curve")) {
    out += "curve " + m.options["curve"].get<std::string>() + ", ";
  }
  if (m.options.contains("axis")) {
    out += std::string(m.tool == "ortho_plane" ? "normal " : "along ") +
           m.options["axis"].get<std::string>();
  }
  if (m.options.contains("point")) {
    out += " through " + triple(m.options["point"]);
  }
  if (m.options.contains("direction")) {
    out += "along " + triple(m.options["direction"]);
  }
  return out + ")";
}

OptionsPtr AutoTool::parseOptions(const json::JsonReader& reader) const {
  auto out = std::make_shared<AutoStrokeOptions>();
  if (reader.has("point")) {
    out->point = reader["point"].vec3();
  }
  if (reader.has("method")) {
    const json::JsonReader method = reader["method"];
    const std::string m = method.string();
    if (m != "ink" && m != "epipolar") {
      method.fail(R"txt("ink" or "epipolar")txt");
    }
    out->epipolar = m == "epipolar";
  }
  return out;
}

namespace {

// The epipolar method of auto: each of the two curves multi-stroke inked (2D curves of
// "auto.epipolar"); the second gives the symmetric pair about x = 0 (no view change since the
// first curve) or the two-view curve (after one).
methods3d::TwoCurveMethod autoEpipolarMethod(std::string_view tool) {
  const view::EpipolarOptions epipolar = methods3d::withDepthSmoothing(4.0);
  methods3d::TwoCurveMethod m =
      methods3d::twoViewMethod("auto.epipolar", kAutoFirstKey, tool, epipolar, 300);
  m.refuseSecond = [](const view::Camera& /*firstCamera*/, const view::Camera& /*camera*/) {
    return std::optional<std::string>();
  };
  const methods3d::TwoCurveMethod symmetric = methods3d::symmetricMethod(
      view::defaultSymmetryPlane(), "auto.epipolar", kAutoFirstKey, tool, epipolar, 300);
  const methods3d::TwoCurveMethod twoView = m;
  m.build = [symmetric, twoView](const methods3d::FirstStroke& first,
                                 const methods3d::FirstStroke& second, StrokeOutcome* outcome) {
    return first.drawn.camera == second.drawn.camera ? symmetric.build(first, second, outcome)
                                                     : twoView.build(first, second, outcome);
  };
  return m;
}

// A stroke of the epipolar method.
document::Edit epipolarStroke(const ToolContext& context, const ToolRequest& request,
                              std::string_view tool, StrokeOutcome& outcome) {
  const ToolRequest r{request.stroke, request.options, request.layer, &outcome};
  return methods3d::twoCurveStroke(context, r, autoEpipolarMethod(tool),
                                   methods3d::twoCurveInkOptions());
}

// The tool of the method the axis widget chose and its parsed options, or nullopt (no method, or
// one whose options no longer parse: its curve is gone).
std::optional<std::pair<const Tool*, OptionsPtr>> chosenTool(const ToolContext& context) {
  const auto* method = context.document.toolState.get<Method>(kMethodKey);
  if (method == nullptr) {
    return std::nullopt;
  }
  try {
    const Tool& tool = ToolRegistry::builtin()->get(method->tool);
    return std::make_pair(&tool, parseToolOptions(tool, method->options));
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// The method a design stroke uses now: the chosen one (nullptr: the default) and what to say.
struct MethodUse {
  const Method* method = nullptr;
  bool fellBack = false;  // a method was chosen, but the view changed and it is not sketchable
  std::string detail;
};

MethodUse methodFor(const ToolContext& context, double minSketchability) {
  MethodUse use;
  const auto* method = context.document.toolState.get<Method>(kMethodKey);
  if (method == nullptr) {
    return use;
  }
  use.method = method;
  use.detail = "method " + describe(*method);
  if (method->camera == context.camera) {
    return use;
  }
  // The method's own tool measures it (nullopt: its curve is gone, or has no extent across the
  // extrusion: nothing to measure, so nothing sketchable).
  const auto chosen = chosenTool(context);
  const std::optional<double> s =
      chosen ? chosen->first->sketchability(context, *chosen->second) : std::nullopt;
  if (!s || *s < minSketchability) {
    use.method = nullptr;
    use.fellBack = true;
    use.detail += s ? fmt(": sketchability %.4f < %.4f after a view change, falls back to the "
                          "default method",
                          *s, minSketchability)
                    : ": its sketch surface is gone (no curve, or one without extent across "
                      "the extrusion), falls back to the default method";
    return use;
  }
  use.detail += fmt(" (sketchability %.4f after a view change)", *s);
  return use;
}

// A span or flick on the axis widget: the chosen method, or an empty edit saying why not.
document::Edit chooseMethod(const ToolContext& context, const Gesture& g,
                            const Selection* selection, const AutoToolOptions& options,
                            StrokeOutcome& outcome) {
  document::Edit edit;
  edit.label = "choose sketch method";
  Method m;
  m.gesture = std::string(gestureKindName(g.kind));
  m.camera = context.camera;
  std::string reason;
  if (g.kind == GestureKind::Span) {
    const auto& d = *g.dataAs<SpanData>();
    WidgetChoice c;
    Vec3 point = Vec3::Zero();
    if (selection != nullptr) {
      c = classifySpan(context.camera,
                       axisWidgetImage(context.camera, selection->point, options.widget), d.start,
                       d.end, options.widget);
      point = selection->point;
      reason = "selection widget: " + c.reason;
    }
    if (c.kind == WidgetChoiceKind::None) {
      const WidgetChoice global = classifySpan(
          context.camera, axisWidgetImage(context.camera, Vec3::Zero(), options.widget), d.start,
          d.end, options.widget);
      if (global.kind != WidgetChoiceKind::None || selection == nullptr) {
        c = global;
        point = Vec3::Zero();
        reason = "global axes: " + c.reason;
      } else {
        reason += "; global axes: " + global.reason;
      }
    }
    if (c.kind == WidgetChoiceKind::None) {
      outcome.detail += "; ignored (" + reason + ")";
      return {};
    }
    m.tool = "ortho_plane";
    m.options = {{"point", vec(point)}, {"axis", geometry::axisName(c.axis)}};
  } else {
    if (selection == nullptr) {
      outcome.detail += "; ignored (no axis widget)";
      return {};
    }
    if (!selection->tightened.empty()) {
      outcome.detail +=
          "; ignored: a flick extrudes one curve, and the selection is the common point of " +
          std::to_string(selection->tightened.size()) +
          " tightened curves (its widget offers only orthographic planes: span two axes)";
      return {};
    }
    const auto& d = *g.dataAs<FlickData>();
    const WidgetChoice c = classifyFlick(
        context.camera, axisWidgetImage(context.camera, selection->point, options.widget), d.start,
        d.start + d.length * d.direction, options.widget);
    reason = c.reason;
    if (c.kind == WidgetChoiceKind::OrthoExtrude) {
      m.tool = "ortho_extrude";
      m.options = {{"curve", selection->curve}, {"axis", geometry::axisName(c.axis)}};
    } else if (c.kind == WidgetChoiceKind::ObliqueExtrude) {
      m.tool = "oblique_extrude";
      m.options = {{"curve", selection->curve}, {"direction", vec(c.direction)}};
    } else {
      outcome.detail += "; ignored (" + reason + ")";
      return {};
    }
  }
  outcome.detail += "; chose " + describe(m) + " (" + reason + ")";
  edit.stateChanges.push_back({kMethodKey, document::makeData(kMethodKey, m)});
  return edit;
}

// The live stroke of a chosen method: the methods3d tool's own incremental preview, finished by
// the auto tool's apply() (which makes the same choice and calls that tool's apply()).
class MethodOperation final : public StrokeOperation {
 public:
  MethodOperation(const Tool& finisher, const ToolContext& context, StrokeStart start,
                  std::unique_ptr<StrokeOperation> inner)
      : StrokeOperation(context, std::move(start)), finisher_(finisher), inner_(std::move(inner)) {}

  document::Edit finish(StageTimes& stages) override {
    return finisher_.apply(context(), request(), stages);
  }

 private:
  void extended(std::size_t firstNew) override {
    inner_->extend(std::span(stroke().points).subspan(firstNew));
    preview_ = inner_->preview();
  }

  const Tool& finisher_;
  std::unique_ptr<StrokeOperation> inner_;
};

}  // namespace

std::unique_ptr<StrokeOperation> AutoTool::begin(const ToolContext& context,
                                                 StrokeStart start) const {
  const MethodUse use = methodFor(context, options.minSketchability);
  if (use.method != nullptr) {
    const Tool& tool = ToolRegistry::builtin()->get(use.method->tool);
    StrokeStart inner{parseToolOptions(tool, use.method->options), start.layer, start.modifiers};
    std::unique_ptr<StrokeOperation> op = tool.begin(context, std::move(inner));
    return std::make_unique<MethodOperation>(*this, context, std::move(start), std::move(op));
  }
  return ink::beginInkStroke(*this, context, std::move(start));
}

document::Edit AutoTool::apply(const ToolContext& context, const ToolRequest& request,
                               StageTimes& stages) const {
  const auto start = Clock::now();
  StrokeOutcome ignored;
  StrokeOutcome& outcome = request.outcome != nullptr ? *request.outcome : ignored;
  const auto* selection = context.document.toolState.get<Selection>(kSelectionKey);
  GestureContext gc;
  gc.afterLasso = selection != nullptr;
  gc.viewportSize = Vec2(context.camera.width, context.camera.height);
  Gesture g = recognizeGesture(request.stroke, gc, options.gestures);
  if (g.kind == GestureKind::None && selection == nullptr) {
    // The global axes at the world origin are always there: a span across two of them is a
    // gesture even outside a lasso phrase.
    GestureContext phrase = gc;
    phrase.afterLasso = true;
    Gesture span = recognizeGesture(request.stroke, phrase, options.gestures);
    if (span.kind == GestureKind::Span) {
      const auto& d = *span.dataAs<SpanData>();
      const WidgetChoice c = classifySpan(
          context.camera, axisWidgetImage(context.camera, Vec3::Zero(), options.widget), d.start,
          d.end, options.widget);
      if (c.kind != WidgetChoiceKind::None) {
        g = std::move(span);
        g.reason += " (across the global axes)";
      }
    }
  }
  stages.emplace_back("recognize", msSince(start));
  outcome.gesture = std::string(gestureKindName(g.kind));
  outcome.detail = g.reason;
  switch (g.kind) {
    case GestureKind::Tap:
      // Dries the wet curve; a curve of the epipolar method becomes its pending first curve.
      return methods3d::dryTwoCurveInk(context.document, autoEpipolarMethod(name()));
    case GestureKind::RollCounterClockwise:
      outcome.action = SessionAction::Undo;
      return {};
    case GestureKind::RollClockwise:
      outcome.action = SessionAction::Redo;
      return {};
    case GestureKind::ScratchOut:
      return scratchOut(context, *g.dataAs<ScratchOutData>(), options, outcome);
    case GestureKind::Lasso:
      return lasso(context, *g.dataAs<LassoData>(), options, outcome);
    case GestureKind::Span:
    case GestureKind::Flick:
      return chooseMethod(context, g, selection, options, outcome);
    case GestureKind::None:
      break;
  }
  const MethodUse use = methodFor(context, options.minSketchability);
  if (!use.detail.empty()) {
    outcome.detail += "; " + use.detail;
  }
  if (use.method != nullptr) {
    const Tool& tool = ToolRegistry::builtin()->get(use.method->tool);
    const OptionsPtr methodOptions = parseToolOptions(tool, use.method->options);
    const ToolRequest r{request.stroke, *methodOptions, request.layer, &outcome};
    return tool.apply(context, r, stages);
  }
  document::Edit edit = optionsAs<AutoStrokeOptions>(request.options).epipolar
                            ? epipolarStroke(context, request, name(), outcome)
                            : ink_.apply(context, request, stages);
  if (use.fellBack) {
    edit.stateChanges.push_back({kMethodKey, nullptr});  // the implicit mode change
  }
  return edit;
}

mesh::TriangleMesh AutoTool::surfaceFill(const ToolContext& context,
                                         const ToolOptions& /*stroke*/) const {
  const auto chosen = chosenTool(context);
  return chosen ? chosen->first->surfaceFill(context, *chosen->second) : mesh::TriangleMesh{};
}

std::vector<Vec3> AutoTool::markers(const ToolContext& context,
                                    const ToolOptions& /*stroke*/) const {
  const auto chosen = chosenTool(context);
  return chosen ? chosen->first->markers(context, *chosen->second) : std::vector<Vec3>{};
}

std::optional<double> AutoTool::sketchability(const ToolContext& context,
                                              const ToolOptions& /*stroke*/) const {
  const auto chosen = chosenTool(context);
  return chosen ? chosen->first->sketchability(context, *chosen->second) : std::nullopt;
}

std::vector<Polyline3> AutoTool::guides(const ToolContext& context,
                                        const ToolOptions& stroke) const {
  if (const auto chosen = chosenTool(context)) {
    return chosen->first->guides(context, *chosen->second);
  }
  const auto* first = context.document.toolState.get<methods3d::FirstStroke>(kAutoFirstKey);
  if (!optionsAs<AutoStrokeOptions>(stroke).epipolar || first == nullptr) {
    return {};
  }
  return methods3d::pendingPairGuides(context.camera, *first, view::defaultSymmetryPlane());
}

}  // namespace skein::tools::gestures
