#pragma once
// The graph of curves and their connections (SecondSkin section 4.1: "the system uses a graph
// structure to maintain connections between primitives"): nodes are curve end points merged
// within a tolerance, edges are curves. A closed loop of curves bounds a patch.

#include "skein/document/document.h"
#include "skein/geometry/bspline.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace skein::tools::solid {

// One curve of a loop, and whether the loop runs along it from its last point to its first.
struct LoopCurve {
  document::Id id;
  bool reversed = false;

  bool operator==(const LoopCurve&) const = default;
};

// A closed loop of curves in order: each ends (as oriented) where the next starts, the last where
// the first starts. A single curve closed on itself is a loop of one.
struct CurveLoop {
  std::vector<LoopCurve> curves;

  bool operator==(const CurveLoop&) const = default;
};

// Curves as edges between end-point nodes.
struct CurveGraph {
  struct Edge {
    document::Id id;
    std::size_t start = 0;  // node of the curve's first point
    std::size_t end = 0;    // node of its last point
  };
  std::vector<Vec3> nodes;  // the first end point that made each node
  std::vector<Edge> edges;  // in the order the curves were given

  // The edges at a node (a curve closed on itself counts twice), in edge order.
  std::vector<std::size_t> edgesAt(std::size_t node) const;
};

// The graph of `curves` (world polylines of >= 2 points): each end point joins the first node
// within `tolerance` (world units), in the order start, end of each curve in turn, or makes a
// new node. A curve with `closed` set joins its ends.
CurveGraph buildCurveGraph(const std::vector<const document::Curve*>& curves, double tolerance);

// The default tolerance for curves to connect: 1 % of the diagonal of their bounding box.
double defaultTolerance(const std::vector<const document::Curve*>& curves);

// The loop that the curves `ids` (all in the document, distinct) form, starting with ids[0]
// forward. Throws InputError naming what is wrong: an unknown or repeated id, no curves, a curve
// end that meets no other curve of the set (with the gap to the nearest end), a junction of
// more than two curves, or curves that make more than one loop.
CurveLoop loopOf(const document::Document& doc, const std::vector<document::Id>& ids,
                 std::optional<double> tolerance = std::nullopt);

// The loop a new curve (not necessarily in the document yet) closes: itself when it is closed or
// its ends are within `tolerance`; otherwise the new curve forward followed by the fewest
// document curves (other than it) that lead from its end back to its start (ties: the path
// found first in document order). nullopt when there is none. Default tolerance: as
// defaultTolerance over the new curve and the document's curves.
std::optional<CurveLoop> loopClosedBy(const document::Document& doc,
                                      const document::Curve& newCurve,
                                      std::optional<double> tolerance = std::nullopt);

// The loop's curves as world polylines, each oriented along the loop. `extra` is a curve not in
// the document yet (the new curve of loopClosedBy), or nullptr. Throws InputError for an id
// that names no curve.
std::vector<Polyline3> loopPolylines(const document::Document& doc, const CurveLoop& loop,
                                     const document::Curve* extra = nullptr);

// The 2D preview of a loop about to close, for the app: its polylines joined into one closed
// pixel polyline (first point repeated at the end) as `camera` sees them.
geometry::Polyline2 loopPreview(const std::vector<Polyline3>& polylines,
                                const view::Camera& camera);

}  // namespace skein::tools::solid
