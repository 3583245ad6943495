#pragma once
// Skippy's second stage (skippy.txt, Sec. 5-6.1): on segments (the nodes) from the candidate
// vertices, off segments (the edges) between them by depth interpolation (linear, or Eq. 1's
// sigmoid at a corner), extrapolation at the stroke's ends (Eq. 2) with zero-length end nodes,
// bridge edges across depth discontinuities, weights K = integral of |kappa'| ds (Eq. 3), and the
// best path by relaxation on the topologically sorted graph.

#include "skein/tools/skip/skip_options.h"
#include "skein/tools/skip/skip_scene.h"
#include "skein/tools/skip/vertex_estimation.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <cstddef>
#include <vector>

namespace skein::tools::skip {

// The stage name in the model's per-event stage times.
inline constexpr const char* kSegmentGraphStage = "segment_graph";

// A node: one alternative of an on sequence (an on segment), or a zero-length end node.
struct SegmentNode {
  int segment = -1;             // the on segment (index among the on sequences); -1 = end node
  std::size_t alternative = 0;  // the paper's upper index: order of extraction in its segment
  std::size_t begin = 0;        // first sample it covers (end nodes: 0 or the sample count)
  std::size_t end = 0;          // one past the last sample (end nodes: begin == end)
  Polyline3 points;             // one vertex per sample of [begin, end)
  double weight = 0.0;          // K of its vertices
};

// An edge: an off segment from the last vertex of `from` to the first of `to`, with a vertex for
// every sample strictly between them (off samples, or a bridged on sequence's samples).
struct SegmentEdge {
  std::size_t from = 0;  // node indices
  std::size_t to = 0;
  Polyline3 points;      // samples nodes[from].end .. nodes[to].begin - 1
  double weight = 0.0;   // K over its vertices plus up to 3 vertices of each adjacent node
  bool bridge = false;   // it skips an on sequence at a depth discontinuity (Sec. 5.3)
  bool sigmoid = false;  // interpolated by Eq. 1 (a single corner in the 2D stroke)
};

// How the graph came out (sizes, and what the limits dropped).
struct SegmentGraphStats {
  std::size_t droppedAlternatives = 0;  // on segments beyond maxAlternativesPerSegment
  std::size_t droppedNodes = 0;         // beyond maxNodes
  std::size_t droppedEdges = 0;         // beyond maxEdges or crossing geometry
};

// The segment graph of one stroke; self-contained (bestPath needs nothing else).
struct SegmentGraph {
  std::vector<SegmentNode> nodes;  // in topological order: by begin sample, then alternative
  std::vector<SegmentEdge> edges;  // sorted by from, then to
  std::size_t sampleCount = 0;
  std::size_t segmentCount = 0;  // on segments (on sequences)
  std::vector<double> heights;   // per sample, from the estimate
  bool closed = false;           // first and last segments are weighted as one
  // A closed stroke that starts and ends off: the off segments from each node of the last on
  // segment round the seam to each node of the first (points: samples from.end .. last, then
  // 0 .. to.begin - 1), used instead of the extrapolated end edges.
  std::vector<SegmentEdge> wrapEdges;
  SegmentGraphStats stats;
};

// Builds the graph of an estimate. Every node and edge satisfies the paper's tests (no segment
// crosses geometry; consecutive on vertices at similar camera distance and gradient); when no
// on segment spans an on sequence, its nearest candidates form one, so a path always exists.
// Throws InputError when the estimate has fewer than 2 samples.
SegmentGraph buildSegmentGraph(const SkipScene& scene, const view::Camera& camera,
                               const VertexEstimate& estimate, const SkipOptions& options);

// K = integral of |kappa'| ds of a polyline (Eq. 3): the total variation of the discrete
// (Menger) curvature along its interior vertices; 0 for fewer than 4 vertices. 1 / world units.
double curvatureVariation(const Polyline3& points);

// The inferred path, for curve construction.
struct SkipPath {
  Polyline3 points;             // one 3D point per resampled sample, in stroke order
  std::vector<double> heights;  // per sample, world units
  std::vector<int> segment;     // per sample: the on segment it belongs to, -1 for off samples
  std::vector<int> chosen;      // per on segment: the chosen alternative, -1 when bridged
  std::vector<std::size_t> alternatives;  // per on segment: how many it has
  double cost = 0.0;                      // total weight of the path
  bool closed = false;
};

// The lightest path from a start node (covering sample 0) to an end node (covering the last
// sample), by relaxation in topological order; ties go to the lower alternative. forcedChoices[k]
// >= 0 forces on segment k's alternative (modulo its count); -1 or missing = free. A forced
// alternative that no path can use is ignored (the nearest feasible path wins).
// Throws InputError for an empty graph.
SkipPath bestPath(const SegmentGraph& graph, const std::vector<int>& forcedChoices = {});

}  // namespace skein::tools::skip
