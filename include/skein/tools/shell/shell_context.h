#pragma once
// SecondSkin's stroke context (secondskin.txt, Sec. 4.1.1): stroke end points snap to anchors,
// the end points or edges of existing 3D curves within a screen tolerance, and inherit their
// heights above the base layer; an end without an adjacent anchor gets its height from a
// breadth-first search through the curve graph, the average of the anchors it reaches weighted
// inversely by the number of edges traversed to reach them.

#include "skein/document/document.h"
#include "skein/scene/ray_scene.h"
#include "skein/tools/solid/curve_graph.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace skein::tools::shell {

struct ContextOptions {
  // Screen tolerance of snapping, px: a stroke end within this distance of a curve's end point
  // (preferred) or edge, as seen by the stroke's camera, snaps to it.
  double snapPixels = 10.0;
};

// A 3D point a stroke end is anchored to, with its height above the base layer.
struct Anchor {
  Vec3 point = Vec3::Zero();  // world
  double height = 0.0;        // world units above the base layer (>= 0)
  document::Id curve;         // the curve it lies on
  bool atEnd = false;         // an end point of the curve (else a point on one of its edges)
  double pixels = 0.0;        // px between the stroke end and the anchor seen in the camera
};

// The height of the point at `index + fraction` along a curve: its "shell.heights" data
// (one per point) interpolated when present, else its "shell.height", else the distance of the
// point to `base` (0 when base is empty). Precondition: index + 1 < curve.points.size() or
// fraction == 0.
double curveHeightAt(const document::Curve& curve, std::size_t index, double fraction,
                     const scene::RayScene& base);

// The anchor `pixel` (camera's pixel frame) snaps to among `curves`: the nearest end point in
// view within options.snapPixels, else the nearest point on an edge in view within it (the
// pixel's foot on the projected edge, taken back to the 3D edge at the same fraction), else
// nullopt. Points behind the camera are ignored. Ties go to the earlier curve. Deterministic.
std::optional<Anchor> snapToCurves(const Vec2& pixel,
                                   const std::vector<const document::Curve*>& curves,
                                   const view::Camera& camera, const scene::RayScene& base,
                                   const ContextOptions& options = {});

// The height a breadth-first search from node `start` of a graph finds: the nodes with a known
// height (`known[i]`) are anchors, the search does not pass through them, and the result is the
// average of the anchors reached weighted by 1 / (edges traversed); nullopt when none is reached
// (or `start` itself is known: then its own height). `adjacency[i]` lists the neighbours of node
// i (each edge listed at both ends); known.size() == adjacency.size().
std::optional<double> graphHeight(const std::vector<std::vector<std::size_t>>& adjacency,
                                  const std::vector<std::optional<double>>& known,
                                  std::size_t start);

// A curve of the document as the curve graph's heights see it: whether its height is settled at
// its first and its last point (its 3D point there was fixed without a guessed height: a curve of
// another tool, a shell contour, a normal plane or planar curve, or an end that snapped).
struct GraphCurve {
  const document::Curve* curve = nullptr;
  bool settledStart = true;
  bool settledEnd = true;
};

// The heights of a curve graph, for graphHeight.
struct HeightGraph {
  solid::CurveGraph graph;  // solid::buildCurveGraph of the curves (nodes = joined end points)
  std::vector<std::vector<std::size_t>> adjacency;  // per node, the other end of each edge there
  std::vector<std::optional<double>> heights;       // per node: an anchor's height, else nullopt
};

// The curve graph of `curves` (world polylines of >= 2 points; ends joined within `tolerance`
// world units, solid::buildCurveGraph) with the heights of its anchors: a node is an anchor when a
// curve is settled at an end there; its height is that curve's height at that end (curveHeightAt
// on `base`; the first such curve in order). Nodes where only unsettled ends meet have no height:
// the breadth-first search passes through them. A curve closed on itself adds no adjacency.
HeightGraph curveHeightGraph(const std::vector<GraphCurve>& curves, double tolerance,
                             const scene::RayScene& base);

}  // namespace skein::tools::shell
