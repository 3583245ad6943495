#pragma once
// The "skip" tool (Skippy, Krs et al. 2017): a stroke drawn in front of, onto and behind the
// scene becomes a 3D curve that weaves around the geometry, through the three stages of the
// paper (vertex_estimation, segment_graph, curve_construction). It infers while the stroke is
// drawn (the preview is the curve growing) and reuses that work when the stroke ends. Commands:
// skip_depth (cycle an on segment through its depths), add_transient, remove_transient and
// curve_to_geometry (scaffolds, tools/skip/scaffolds.h). A stroke with option "redraw" replaces
// the part of that curve it covers.

#include "skein/tools/skip/curve_construction.h"
#include "skein/tools/skip/segment_graph.h"
#include "skein/tools/skip/skip_options.h"
#include "skein/tools/skip/vertex_estimation.h"
#include "skein/tools/tool.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace skein::tools::skip {

// The stage name in the model's per-event stage times.
inline constexpr const char* kCurveConstructionStage = "curve_construction";
// The modifier that makes a stroke ignore the geometry (every ray off).
inline constexpr const char* kNoIntersectModifier = "no_intersect";

// A depth step while drawing (the mouse wheel): when the stroke had `point` + 1 points, the on
// segment under that point, or the last one before it (the last inferred segment), moves `step`
// alternatives (its choice in the best path, plus step, modulo its alternatives). Steps are
// applied in order on the whole stroke's graph; recorded in the event's options, so replay
// makes the same curve. A segment with one alternative is not moved.
struct DepthStep {
  std::size_t point = 0;
  int step = 0;
  bool operator==(const DepthStep&) const = default;
};

// Options of the "skip" tool: {"spacing": px, "ignored_rays": n, "redraw": curve id,
// "depth_steps": [[point, step], ...]}; the rest of SkipOptions keeps the paper's values.
struct SkipToolOptions final : SkipOptions {
  std::optional<document::Id> redraw;  // replace the part of this curve the stroke covers
  std::vector<DepthStep> depthSteps;   // in stroke order
  nlohmann::json written = nlohmann::json::object();  // spacing and ignored_rays as written
};

// Parses the tool's options (known names only); throws InputError naming the field.
SkipToolOptions parseSkipToolOptions(const json::JsonReader& options);

// What a skip curve keeps (Curve::data "skip.inference") so that skip_depth can infer its last
// stroke again with a forced choice: the forced choices, the path's choices and alternative
// counts per on segment, their sample ranges, and for a redrawn curve the parts kept around it.
struct SkipCurveRecord {
  nlohmann::json options = nlohmann::json::object();  // SkipToolOptions::written
  bool noIntersect = false;
  std::vector<int> forced;        // per on segment: forced alternative, -1 = free
  std::vector<int> chosen;        // per on segment: the path's alternative (-1 = bridged)
  std::vector<int> alternatives;  // per on segment: how many
  std::vector<int> segmentBegin;  // per on segment: first resampled sample
  std::vector<int> segmentEnd;    // per on segment: one past the last
  // Per vertex of the inferred part (in inference order, before `reversed`): the on segment of
  // its nearest resampled sample, -1 off (for picking a segment on the screen).
  std::vector<int> vertexSegment;
  Polyline3 before;       // vertices of the redrawn curve kept before the new part
  Polyline3 after;        // ... and after it
  bool reversed = false;  // the new part runs against the stroke
  bool operator==(const SkipCurveRecord&) const = default;
};
nlohmann::json toJson(const SkipCurveRecord& record);

// One inference: the three stages' results.
struct SkipInference {
  VertexEstimate estimate;
  SegmentGraph graph;
  SkipPath path;
  ConstructedCurve curve;
  std::vector<int> forced;  // the forced choices the path was found with (after the steps)
};

// A depth step located on the resampled samples: the sample under the stroke point.
struct SampleStep {
  std::size_t sample = 0;
  int step = 0;
};

// The smoothing options of SkipOptions (weights, iteration counts; the settle tolerance scaled
// by the workspace size `unitScale`).
SmoothingOptions smoothingOptions(const SkipOptions& options, double unitScale);

// Infers the curve of cast rays (see castRays): estimate, graph, best path with `forced` after
// applying `steps` in order (DepthStep), and curve construction (`drawing`: 32 iterations, else
// until settled). An empty `forced` (the automatic choice) forces the first on segment to its
// nearest alternative, in front (Sec. 4.2.1). `pinFirst` / `pinLast` fix the curve's ends (a
// redraw). Stage times are appended to `stages` when given.
SkipInference inferCurve(const SkipScene& scene, const view::Camera& camera,
                         std::vector<RaySample> samples, const SkipOptions& options,
                         std::vector<int> forced, const std::vector<SampleStep>& steps,
                         bool drawing, const std::optional<Vec3>& pinFirst,
                         const std::optional<Vec3>& pinLast, StageTimes* stages);

class SkipTool final : public Tool {
 public:
  std::string_view name() const override { return "skip"; }
  std::string label() const override { return "Skip"; }
  std::vector<std::string> optionNames() const override {
    return {"spacing", "ignored_rays", "redraw", "depth_steps"};
  }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  // Infers while drawing (rays cast once per sample, the curve growing); finish() = apply().
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;
  std::vector<CommandSpec> commands() const override;
  document::Edit command(const ToolContext& context, const std::string& name,
                         const json::JsonReader& args) const override;
};

}  // namespace skein::tools::skip
