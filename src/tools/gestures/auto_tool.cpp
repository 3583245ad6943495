#include "skein/tools/gestures/auto_tool.h"

#include "skein/tools/ink/ink_service.h"
#include "skein/tools/methods3d/epipolar_tool.h"
#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/methods3d/symmetric_tool.h"
#include "skein/tools/sketchbook/sketchbook.h"
#include "skein/view/symmetric_reconstruction.h"

#include <chrono>
#include <limits>

namespace skein::tools::gestures {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

nlohmann::json vec(const Vec2& v) {
  return {v.x(), v.y()};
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
  // The selection's axis widget is scratched out too when it lies in the region.
  if (const auto* sel = context.document.toolState.get<Selection>(kSelectionKey)) {
    const std::optional<Vec2> px = seen(context.camera, sel->point);
    if (px && inside(scratch.region, *px)) {
      edit.stateChanges.push_back({kSelectionKey, nullptr});
      edit.stateChanges.push_back({kSurfaceChoiceKey, nullptr});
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

// Small lasso: select the curve nearest the lasso and its point nearest the lasso's centre.
document::Edit lasso(const ToolContext& context, const LassoData& data,
                     const AutoToolOptions& options, StrokeOutcome& outcome) {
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
  edit.stateChanges.push_back({kSurfaceChoiceKey, nullptr});
  return edit;
}

}  // namespace

nlohmann::json toJson(const Selection& s) {
  return {{"curve", s.curve},
          {"point_index", s.pointIndex},
          {"point", {s.point.x(), s.point.y(), s.point.z()}}};
}

std::vector<document::Id> referencesOf(const Selection& s) {
  return {s.curve};
}

nlohmann::json toJson(const SurfaceChoice& c) {
  return {{"gesture", c.gesture},
          {"start_px", vec(c.start)},
          {"end_px", vec(c.end)},
          {"curve", c.curve}};
}

std::vector<document::Id> referencesOf(const SurfaceChoice& c) {
  return {c.curve};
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

}  // namespace

document::Edit AutoTool::apply(const ToolContext& context, const ToolRequest& request,
                               StageTimes& stages) const {
  const auto start = Clock::now();
  StrokeOutcome ignored;
  StrokeOutcome& outcome = request.outcome != nullptr ? *request.outcome : ignored;
  const auto* selection = context.document.toolState.get<Selection>(kSelectionKey);
  GestureContext gc;
  gc.afterLasso = selection != nullptr;
  gc.viewportSize = Vec2(context.camera.width, context.camera.height);
  const Gesture g = recognizeGesture(request.stroke, gc, options.gestures);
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
    case GestureKind::Flick: {
      SurfaceChoice choice;
      choice.gesture = outcome.gesture;
      choice.start = request.stroke.points.front().position;
      choice.end = request.stroke.points.back().position;
      choice.curve = selection->curve;
      document::Edit edit;
      edit.label = "choose sketch surface";
      edit.stateChanges.push_back(
          {kSurfaceChoiceKey, document::makeData(kSurfaceChoiceKey, choice)});
      return edit;
    }
    case GestureKind::None:
      break;
  }
  if (optionsAs<AutoStrokeOptions>(request.options).epipolar) {
    return epipolarStroke(context, request, name(), outcome);
  }
  return ink_.apply(context, request, stages);
}

}  // namespace skein::tools::gestures
