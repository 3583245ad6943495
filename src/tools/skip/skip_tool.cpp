#include "skein/tools/skip/skip_tool.h"

#include "skein/error.h"
#include "skein/tools/skip/scaffolds.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>
#include <utility>

namespace skein::tools::skip {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

int wrap(int value, int count) {
  return ((value % count) + count) % count;
}

// The rays of resampled stroke points, cast once: a later call with the same leading pixels
// reuses their samples (a ray depends only on its pixel, the camera and the scene).
class RayCache {
 public:
  std::vector<RaySample> cast(const SkipScene& scene, const view::Camera& camera,
                              const std::vector<Vec2>& pixels, const SkipOptions& options) {
    std::size_t keep = 0;
    while (keep < pixels.size() && keep < samples_.size() && samples_[keep].pixel == pixels[keep]) {
      ++keep;
    }
    std::vector<RaySample> out(samples_.begin(), samples_.begin() + static_cast<long>(keep));
    if (keep < pixels.size()) {
      const std::vector<Vec2> rest(pixels.begin() + static_cast<long>(keep), pixels.end());
      std::vector<RaySample> cast = castRays(scene, camera, rest, options);
      out.insert(out.end(), cast.begin(), cast.end());
    }
    // Keep the longest list seen, so a shorter prefix (a depth step) does not drop the rest.
    if (out.size() >= samples_.size() || keep < out.size()) {
      samples_ = out;
    }
    return out;
  }

 private:
  std::vector<RaySample> samples_;
};

// The stroke's options with its modifiers applied.
SkipOptions effectiveOptions(const SkipToolOptions& options, const document::Stroke& stroke) {
  SkipOptions out = options;
  if (std::find(stroke.modifiers.begin(), stroke.modifiers.end(), kNoIntersectModifier) !=
      stroke.modifiers.end()) {
    out.noIntersect = true;
  }
  return out;
}

std::vector<Vec2> positionsOf(const document::Stroke& stroke, std::size_t count) {
  document::Stroke prefix;
  prefix.points.assign(
      stroke.points.begin(),
      stroke.points.begin() + static_cast<long>(std::min(count, stroke.points.size())));
  return prefix.distinctPositions();
}

bool hasTwoDistinct(const std::vector<Vec2>& positions) {
  return positions.size() >= 2;
}

// The resampled sample under each depth step's stroke point (by arc length along the distinct
// positions up to it), for the steps within the first `count` stroke points.
std::vector<SampleStep> sampleSteps(const document::Stroke& stroke,
                                    const std::vector<DepthStep>& steps, double spacingPx,
                                    std::size_t count) {
  std::vector<SampleStep> out;
  for (const DepthStep& step : steps) {
    if (step.point >= count) {
      break;
    }
    const std::vector<Vec2> positions = positionsOf(stroke, step.point + 1);
    double length = 0.0;
    for (std::size_t i = 1; i < positions.size(); ++i) {
      length += (positions[i] - positions[i - 1]).norm();
    }
    out.push_back({static_cast<std::size_t>(std::floor(length / spacingPx + 0.5)), step.step});
  }
  return out;
}

// The nearest vertex of `points` to `pixel` in the camera's view.
std::size_t nearestOnScreen(const view::Camera& camera, const Polyline3& points,
                            const Vec2& pixel) {
  std::size_t best = 0;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 p = camera.project(points[i]);
    const double d = (p.head<2>() - pixel).norm();
    if (p.z() > 0.0 && d < bestDistance) {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}

// Where a redraw stroke meets the curve it redraws.
struct RedrawSplice {
  const document::Curve* curve = nullptr;
  std::size_t lo = 0;  // curve vertices lo..hi are replaced; the new part runs lo -> hi
  std::size_t hi = 0;
  bool reversed = false;  // the stroke runs from hi to lo
};

RedrawSplice redrawSplice(const ToolContext& context, const document::Id& id,
                          const std::vector<Vec2>& positions) {
  RedrawSplice out;
  out.curve = context.document.findCurve(id);
  if (out.curve == nullptr) {
    throw InputError("redraw: expected the id of a curve, found '" + id + "'");
  }
  if (out.curve->points.size() < 2) {
    throw InputError("redraw: curve '" + id + "' has fewer than 2 points");
  }
  const std::size_t a = nearestOnScreen(context.camera, out.curve->points, positions.front());
  const std::size_t b = nearestOnScreen(context.camera, out.curve->points, positions.back());
  if (a == b) {
    throw InputError("redraw: expected the stroke's ends near two different vertices of curve '" +
                     id + "', found both nearest vertex " + std::to_string(a));
  }
  out.lo = std::min(a, b);
  out.hi = std::max(a, b);
  out.reversed = a > b;
  return out;
}

// The whole inference of a finished stroke, the same for apply(), finish() and skip_depth.
struct StrokeInference {
  SkipInference inference;
  std::vector<int> forced;
  std::optional<RedrawSplice> splice;
};

StrokeInference inferStroke(const ToolContext& context, const SkipScene& scene,
                            const document::Stroke& stroke, const SkipToolOptions& options,
                            RayCache& rays, StageTimes* stages) {
  const SkipOptions opts = effectiveOptions(options, stroke);
  StrokeInference out;
  for (std::size_t i = 0; i < options.depthSteps.size(); ++i) {
    const DepthStep& step = options.depthSteps[i];
    if (step.point >= stroke.points.size()) {
      throw InputError("depth_steps[" + std::to_string(i) + "]: expected a stroke point index < " +
                       std::to_string(stroke.points.size()) + ", found " +
                       std::to_string(step.point));
    }
  }
  const std::vector<SampleStep> steps =
      sampleSteps(stroke, options.depthSteps, opts.sampleSpacingPx, stroke.points.size());
  const std::vector<Vec2> positions = stroke.distinctPositions();
  std::optional<Vec3> pinFirst;
  std::optional<Vec3> pinLast;
  if (options.redraw) {
    out.splice = redrawSplice(context, *options.redraw, positions);
    const Polyline3& pts = out.splice->curve->points;
    pinFirst = pts[out.splice->reversed ? out.splice->hi : out.splice->lo];
    pinLast = pts[out.splice->reversed ? out.splice->lo : out.splice->hi];
  }
  const auto start = Clock::now();
  const std::vector<Vec2> pixels = resampleStroke(positions, opts.sampleSpacingPx);
  std::vector<RaySample> samples = rays.cast(scene, context.camera, pixels, opts);
  const double castMs = msSince(start);
  out.inference = inferCurve(scene, context.camera, std::move(samples), opts, {}, steps, false,
                             pinFirst, pinLast, stages);
  out.forced = out.inference.forced;
  if (stages != nullptr && !stages->empty()) {
    stages->at(stages->size() - 3).second += castMs;  // vertex_estimation includes the rays
  }
  return out;
}

// The on segment of each curve vertex: that of its nearest resampled sample (-1 off).
std::vector<int> vertexSegments(const SkipInference& inference) {
  const std::vector<int>& segment = inference.path.segment;
  std::vector<int> out;
  out.reserve(inference.curve.sampleParameter.size());
  for (const double t : inference.curve.sampleParameter) {
    if (segment.empty()) {
      out.push_back(-1);
      continue;
    }
    const auto i = static_cast<std::size_t>(std::max(0.0, std::floor(t + 0.5)));
    out.push_back(segment[i % segment.size()]);  // a loop's wrap (t = n) is sample 0
  }
  return out;
}

SkipCurveRecord recordOf(const SkipToolOptions& options, const document::Stroke& stroke,
                         const StrokeInference& result) {
  SkipCurveRecord r;
  r.options = options.written;
  r.noIntersect = effectiveOptions(options, stroke).noIntersect;
  r.forced = result.forced;
  const SkipPath& path = result.inference.path;
  r.chosen = path.chosen;
  r.alternatives.assign(path.alternatives.begin(), path.alternatives.end());
  const std::size_t segments = path.alternatives.size();
  r.segmentBegin.assign(segments, -1);
  r.segmentEnd.assign(segments, -1);
  for (std::size_t i = 0; i < path.segment.size(); ++i) {
    const int k = path.segment[i];
    if (k < 0 || static_cast<std::size_t>(k) >= segments) {
      continue;
    }
    const auto ks = static_cast<std::size_t>(k);
    if (r.segmentBegin[ks] < 0) {
      r.segmentBegin[ks] = static_cast<int>(i);
    }
    r.segmentEnd[ks] = static_cast<int>(i) + 1;
  }
  r.vertexSegment = vertexSegments(result.inference);
  return r;
}

// The curve a stroke inference makes: a new curve, or the redrawn curve with its part replaced.
document::Curve curveOf(const StrokeInference& result, SkipCurveRecord record,
                        document::DrawnStroke drawn) {
  document::Curve c;
  c.tool = "skip";
  c.type = "skip";
  Polyline3 part = result.inference.curve.points;
  if (!result.splice) {
    c.points = std::move(part);
    c.closed = result.inference.path.closed;
    c.strokes.push_back(std::move(drawn));
  } else {
    const RedrawSplice& s = *result.splice;
    const document::Curve& old = *s.curve;
    if (s.reversed) {
      std::reverse(part.begin(), part.end());
    }
    record.before.assign(old.points.begin(), old.points.begin() + static_cast<long>(s.lo));
    record.after.assign(old.points.begin() + static_cast<long>(s.hi) + 1, old.points.end());
    record.reversed = s.reversed;
    c.id = old.id;
    c.closed = old.closed;
    c.points = record.before;
    c.points.insert(c.points.end(), part.begin(), part.end());
    c.points.insert(c.points.end(), record.after.begin(), record.after.end());
    c.strokes = old.strokes;
    c.strokes.push_back(std::move(drawn));
  }
  c.data.set("skip.inference", document::makeData("skip.inference", std::move(record)));
  return c;
}

document::Edit editOf(const std::string& layer, const StrokeInference& result,
                      const SkipToolOptions& options, const document::Stroke& stroke,
                      document::DrawnStroke drawn) {
  document::Edit edit;
  document::Curve c = curveOf(result, recordOf(options, stroke, result), std::move(drawn));
  if (result.splice) {
    edit.label = "skip redraw";
    edit.replacements.emplace_back(std::move(c));
  } else {
    edit.label = "skip stroke";
    edit.additions.push_back({layer, 0, std::move(c)});
  }
  return edit;
}

class SkipOperation final : public StrokeOperation {
 public:
  SkipOperation(const ToolContext& context, StrokeStart start)
      : StrokeOperation(context, std::move(start)), scene_(scaffoldedScene(this->context())) {}

  document::Edit finish(StageTimes& stages) override {
    const ToolRequest req = request();
    const StrokeInference result =
        inferStroke(context(), scene_, req.stroke, options(), rays_, &stages);
    return editOf(req.layer, result, options(), req.stroke, drawnStroke(context(), req));
  }

 private:
  // The options as they are now (the wheel's depth steps replace them while drawing).
  const SkipToolOptions& options() const { return optionsAs<SkipToolOptions>(*start().options); }
  bool acceptsOptions() const override { return true; }

  void extended(std::size_t /*firstNew*/) override {
    try {
      const document::Stroke& s = stroke();
      const SkipToolOptions& current = options();
      const SkipOptions opts = effectiveOptions(current, s);
      const std::vector<Vec2> positions = s.distinctPositions();
      if (!hasTwoDistinct(positions)) {
        return;
      }
      const std::vector<Vec2> pixels = resampleStroke(positions, opts.sampleSpacingPx);
      if (pixels.size() < 2) {
        return;
      }
      const SkipInference live = inferCurve(
          scene_, context().camera, rays_.cast(scene_, context().camera, pixels, opts), opts, {},
          sampleSteps(s, current.depthSteps, opts.sampleSpacingPx, s.points.size()), true,
          std::nullopt, std::nullopt, nullptr);
      preview_.curves = {PreviewCurve{live.curve.points, PreviewRole::Result}};
      preview_.message = std::to_string(live.path.alternatives.size()) + " on segments";
      if (current.redraw) {
        preview_.changes = {*current.redraw};
      }
    } catch (const InputError&) {
      preview_.curves.clear();  // a partial stroke that cannot be inferred yet
    }
  }

  SkipScene scene_;
  RayCache rays_;
};

}  // namespace

nlohmann::json toJson(const SkipCurveRecord& record) {
  const auto points = [](const Polyline3& p) {
    nlohmann::json out = nlohmann::json::array();
    for (const Vec3& v : p) {
      out.push_back({v.x(), v.y(), v.z()});
    }
    return out;
  };
  return {{"options", record.options},
          {"no_intersect", record.noIntersect},
          {"forced", record.forced},
          {"chosen", record.chosen},
          {"alternatives", record.alternatives},
          {"segment_begin", record.segmentBegin},
          {"segment_end", record.segmentEnd},
          {"vertex_segment", record.vertexSegment},
          {"before", points(record.before)},
          {"after", points(record.after)},
          {"reversed", record.reversed}};
}

SkipToolOptions parseSkipToolOptions(const json::JsonReader& options) {
  options.requireKnownKeys({"spacing", "ignored_rays", "redraw", "depth_steps"}, "tool 'skip'",
                           "option");
  SkipToolOptions out;
  if (options.has("spacing")) {
    out.sampleSpacingPx = options["spacing"].number();
    out.written["spacing"] = out.sampleSpacingPx;
  }
  if (options.has("ignored_rays")) {
    const int n = options["ignored_rays"].integer();
    if (n < 0) {
      options["ignored_rays"].fail("a number of rays >= 0");
    }
    out.ignoredRays = static_cast<std::size_t>(n);
    out.written["ignored_rays"] = n;
  }
  if (options.has("redraw")) {
    out.redraw = options["redraw"].string();
  }
  if (options.has("depth_steps")) {
    const json::JsonReader steps = options["depth_steps"];
    steps.requireArray();
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const json::JsonReader s = steps.at(i);
      s.requireArray();
      if (s.size() != 2) {
        s.fail("[stroke point index, step]");
      }
      const int point = s.at(0).integer();
      const int step = s.at(1).integer();
      if (point < 0) {
        s.at(0).fail("a stroke point index >= 0");
      }
      if (step == 0) {
        s.at(1).fail("a non-zero step (+1 or -1)");
      }
      if (!out.depthSteps.empty() &&
          static_cast<std::size_t>(point) < out.depthSteps.back().point) {
        s.at(0).fail("indices in stroke order (not decreasing)");
      }
      out.depthSteps.push_back({static_cast<std::size_t>(point), step});
    }
  }
  try {
    out.validate();
  } catch (const InputError& err) {
    throw InputError(options.path() + ": " + err.what());
  }
  return out;
}

SmoothingOptions smoothingOptions(const SkipOptions& options, double unitScale) {
  SmoothingOptions s;
  s.alpha = options.alpha;
  s.beta = options.beta;
  s.gamma = options.gamma;
  s.delta = options.delta;
  s.drawingIterations = static_cast<int>(options.liveIterations);
  s.maxIterations = static_cast<int>(options.finalIterations);
  s.settleDistance = options.settleTolerance * unitScale;
  return s;
}

SkipInference inferCurve(const SkipScene& scene, const view::Camera& camera,
                         std::vector<RaySample> samples, const SkipOptions& options,
                         std::vector<int> forced, const std::vector<SampleStep>& steps,
                         bool drawing, const std::optional<Vec3>& pinFirst,
                         const std::optional<Vec3>& pinLast, StageTimes* stages) {
  SkipInference out;
  auto start = Clock::now();
  out.estimate = estimateVertices(scene, camera, std::move(samples), options);
  if (stages != nullptr) {
    stages->emplace_back(kVertexEstimationStage, msSince(start));
  }
  start = Clock::now();
  out.graph = buildSegmentGraph(scene, camera, out.estimate, options);
  // The first on sequence is not occluded (Sec. 4.2.1: "the user starts drawing either off or in
  // front of the geometry"): the automatic path takes its nearest alternative. Its others stay
  // in the graph for skip_depth and the wheel. (A stroke that starts on a surface has only that
  // one, see estimateVertices.)
  if (forced.empty()) {
    forced.push_back(0);
  }
  for (const SampleStep& step : steps) {
    const SkipPath path = bestPath(out.graph, forced);
    if (path.segment.empty()) {
      break;
    }
    // The on segment under the sample, or the last one before it.
    std::size_t i = std::min(step.sample, path.segment.size() - 1);
    while (i > 0 && path.segment[i] < 0) {
      --i;
    }
    const int k = path.segment[i];
    if (k < 0 || static_cast<std::size_t>(k) >= path.alternatives.size()) {
      continue;
    }
    const auto ks = static_cast<std::size_t>(k);
    const int count = static_cast<int>(path.alternatives[ks]);
    if (count <= 1) {
      continue;
    }
    if (forced.size() <= ks) {
      forced.resize(ks + 1, -1);
    }
    forced[ks] = wrap((path.chosen[ks] < 0 ? 0 : path.chosen[ks]) + step.step, count);
  }
  out.path = bestPath(out.graph, forced);
  out.forced = forced;
  if (stages != nullptr) {
    stages->emplace_back(kSegmentGraphStage, msSince(start));
  }
  start = Clock::now();
  CurveConstructionInput input;
  input.points = out.path.points;
  input.heights = out.path.heights;
  input.pixels.reserve(out.estimate.samples.size());
  for (const RaySample& s : out.estimate.samples) {
    input.pixels.push_back(s.pixel);
  }
  input.closed = out.path.closed;
  if (pinFirst) {
    input.points.front() = *pinFirst;
    input.pinFirst = true;
  }
  if (pinLast) {
    input.points.back() = *pinLast;
    input.pinLast = true;
  }
  const scene::DistanceFunction distance =
      scene.workspace.empty() ? scene::DistanceFunction{} : scene.distanceFunction();
  // The scene's distance and gradient in one query a vertex (not four distance queries).
  const GradientFunction gradient = scene.workspace.empty()
                                        ? GradientFunction{}
                                        : GradientFunction([&scene](const Vec3& p, double reach) {
                                            return scene.distanceAndGradient(p, reach);
                                          });
  out.curve = constructCurve(input, camera, distance, smoothingOptions(options, scene.unitScale()),
                             drawing, gradient);
  if (stages != nullptr) {
    stages->emplace_back(kCurveConstructionStage, msSince(start));
  }
  return out;
}

OptionsPtr SkipTool::parseOptions(const json::JsonReader& options) const {
  return std::make_shared<const SkipToolOptions>(parseSkipToolOptions(options));
}

document::Edit SkipTool::apply(const ToolContext& context, const ToolRequest& request,
                               StageTimes& stages) const {
  const auto& options = optionsAs<SkipToolOptions>(request.options);
  const SkipScene scene = scaffoldedScene(context);
  RayCache rays;
  const StrokeInference result =
      inferStroke(context, scene, request.stroke, options, rays, &stages);
  return editOf(request.layer, result, options, request.stroke, drawnStroke(context, request));
}

std::unique_ptr<StrokeOperation> SkipTool::begin(const ToolContext& context,
                                                 StrokeStart start) const {
  return std::make_unique<SkipOperation>(context, std::move(start));
}

std::vector<CommandSpec> SkipTool::commands() const {
  return {{"skip_depth",
           {"curve", "segment", "step"},
           "moves an on segment of a skip curve to its next (+1) or previous (-1) depth"},
          {"add_transient",
           {"source", "at", "scale"},
           "places a transient object (a sphere by default) on the surface at a pixel"},
          {"remove_transient", {"id", "at"}, "removes a transient object or tube"},
          {"scale_transient",
           {"id", "at", "factor"},
           "scales a transient object about the point it rests on"},
          {"curve_to_geometry",
           {"curve", "radius"},
           "makes a tube around a curve that later skip strokes wrap around"}};
}

document::Edit SkipTool::command(const ToolContext& context, const std::string& name,
                                 const json::JsonReader& args) const {
  if (name == "add_transient") {
    return addTransient(context, args);
  }
  if (name == "remove_transient") {
    return removeTransient(context, args);
  }
  if (name == "scale_transient") {
    return scaleTransient(context, args);
  }
  if (name == "curve_to_geometry") {
    return curveToGeometry(context, args);
  }
  if (name != "skip_depth") {
    return Tool::command(context, name, args);
  }
  const std::string id = args["curve"].string();
  const document::Curve* curve = context.document.findCurve(id);
  if (curve == nullptr) {
    args["curve"].fail("the id of a curve");
  }
  const auto* record = curve->data.get<SkipCurveRecord>("skip.inference");
  if (record == nullptr || curve->strokes.empty()) {
    args["curve"].fail("a curve made by the skip tool");
  }
  const int segment = args["segment"].integer();
  if (segment < 0 || static_cast<std::size_t>(segment) >= record->alternatives.size()) {
    args["segment"].fail("an on segment index in [0, " +
                         std::to_string(record->alternatives.size()) + ")");
  }
  const int step = args["step"].integer();
  if (step == 0) {
    args["step"].fail("a non-zero step (+1 or -1)");
  }
  const auto k = static_cast<std::size_t>(segment);
  const int count = record->alternatives[k];
  if (count <= 1) {
    args["segment"].fail("an on segment with more than one depth (segment " +
                         std::to_string(segment) + " has " + std::to_string(count) + ")");
  }
  // Only this segment moves: the others keep the depths they have.
  std::vector<int> forced = record->chosen;
  if (forced.size() <= k) {
    forced.resize(k + 1, -1);
  }
  const int current = record->chosen[k] < 0 ? 0 : record->chosen[k];
  forced[k] = wrap(current + step, count);

  const document::DrawnStroke& drawn = curve->strokes.back();
  const nlohmann::json written = record->options;
  SkipOptions options = parseSkipToolOptions(json::JsonReader(written, "options"));
  options.noIntersect = record->noIntersect;
  const SkipScene scene = scaffoldedScene(context);
  const std::vector<Vec2> pixels =
      resampleStroke(drawn.stroke.distinctPositions(), options.sampleSpacingPx);
  std::optional<Vec3> pinFirst;
  std::optional<Vec3> pinLast;
  const bool redrawn =
      curve->strokes.size() > 1 || !record->before.empty() || !record->after.empty();
  const std::size_t partBegin = record->before.size();
  const std::size_t partSize = curve->points.size() - record->before.size() - record->after.size();
  if (redrawn && partSize >= 2) {
    const Vec3 a = curve->points[partBegin];
    const Vec3 b = curve->points[partBegin + partSize - 1];
    pinFirst = record->reversed ? b : a;
    pinLast = record->reversed ? a : b;
  }
  SkipInference inference =
      inferCurve(scene, drawn.camera, castRays(scene, drawn.camera, pixels, options), options,
                 forced, {}, false, pinFirst, pinLast, nullptr);
  document::Curve c = *curve;
  SkipCurveRecord r = *record;
  r.forced = forced;
  r.chosen = inference.path.chosen;
  r.alternatives.assign(inference.path.alternatives.begin(), inference.path.alternatives.end());
  r.vertexSegment = vertexSegments(inference);
  Polyline3 part = inference.curve.points;
  if (record->reversed) {
    std::reverse(part.begin(), part.end());
  }
  c.points = r.before;
  c.points.insert(c.points.end(), part.begin(), part.end());
  c.points.insert(c.points.end(), r.after.begin(), r.after.end());
  c.data.set("skip.inference", document::makeData("skip.inference", std::move(r)));
  document::Edit edit;
  edit.label = "skip depth";
  edit.replacements.emplace_back(std::move(c));
  return edit;
}

}  // namespace skein::tools::skip
