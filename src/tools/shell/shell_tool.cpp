#include "skein/tools/shell/shell_tool.h"

#include "skein/error.h"
#include "skein/geometry/coons_patch.h"
#include "skein/geometry/loop_corners.h"
#include "skein/tools/shell/shell_loops.h"
#include "skein/tools/shell/shell_scene.h"
#include "skein/tools/solid/curve_graph.h"
#include "skein/tools/stroke_operation.h"

#include <algorithm>
#include <chrono>
#include <memory>

namespace skein::tools::shell {
namespace {

using Clock = std::chrono::steady_clock;

// The grid of the shaded patch a stroke's preview shows (the patch itself is 17 x 17 by default).
constexpr geometry::PatchResolution kPatchPreviewResolution{9, 9};

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// A piece as it will be inferred: the classified piece and the type it is read as.
struct PlannedPiece {
  StrokePiece piece;
  CurveType type = CurveType::ShellProjection;
  bool swapped = false;
  bool forced = false;
};

// A closed stroke's pieces cut again at every cut of the classifier inside them (the loop is
// segmented at inflections and high-curvature points even where one reading spans a cut); a
// piece that is cut loses its contour match.
std::vector<StrokePiece> loopSegments(const Classification& classification) {
  std::vector<StrokePiece> out;
  for (const StrokePiece& p : classification.pieces) {
    std::size_t first = p.first;
    for (const std::size_t cut : classification.cuts) {
      if (cut > first && cut < p.last) {
        StrokePiece part = p;
        part.first = first;
        part.last = cut;
        part.match.reset();
        part.startOn = classification.samples[first].on;
        part.endOn = classification.samples[cut].on;
        out.push_back(std::move(part));
        first = cut;
      }
    }
    StrokePiece part = p;
    if (first != p.first) {
      part.first = first;
      part.match.reset();
      part.startOn = classification.samples[first].on;
    }
    out.push_back(std::move(part));
  }
  return out;
}

std::vector<PlannedPiece> planPieces(const Classification& classification,
                                     const ShellToolOptions& options,
                                     const ShellModifiers& modifiers, bool closedStroke) {
  std::vector<PlannedPiece> out;
  if (options.forceType) {
    // One piece of the forced type over the whole stroke; a contour match holds only when the
    // classifier saw the whole stroke as one matched piece.
    StrokePiece whole = classification.pieces.front();
    whole.last = classification.pieces.back().last;
    whole.endOn = classification.pieces.back().endOn;
    if (classification.pieces.size() != 1) {
      whole.match.reset();
    }
    out.push_back({whole, *options.forceType, false, true});
    return out;
  }
  const std::vector<StrokePiece> pieces =
      closedStroke ? loopSegments(classification) : classification.pieces;
  for (const StrokePiece& p : pieces) {
    PlannedPiece planned{p, p.type, false, false};
    if (modifiers.swap && p.type == CurveType::ShellProjection) {
      planned.type = CurveType::TangentPlane;
      planned.swapped = true;
    } else if (modifiers.swap && p.type == CurveType::TangentPlane) {
      planned.type = CurveType::ShellProjection;
      planned.swapped = true;
    }
    out.push_back(std::move(planned));
  }
  return out;
}

// What is known at a boundary between pieces (or a stroke end) before a piece is inferred.
struct Boundary {
  std::optional<Vec3> point;
  std::optional<double> height;
  std::optional<Anchor> anchor;  // a snap to an existing curve
};

EndConstraint constraintAt(const Boundary& b) {
  return EndConstraint{b.point, b.height};
}

// Whether a document curve's height is settled at one end (see GraphCurve): a curve of another
// tool, or a shell curve that is not a shell projection or tangent plane curve, or whose point
// there was known before inference (ShellInfo::settledStart / settledEnd: a snap, or the end of
// a contour or normal plane piece of its stroke).
bool settledAt(const document::Curve& curve, bool last) {
  const auto* info = curve.data.get<ShellInfo>("shell.info");
  if (info == nullptr) {
    return true;
  }
  const bool guessed =
      info->inferred == CurveType::ShellProjection || info->inferred == CurveType::TangentPlane;
  return !guessed || (last ? info->settledEnd : info->settledStart);
}

// The stroke's pieces joined to the document's curve graph, for the breadth-first heights: the
// document's nodes first, then the stroke's boundaries; a boundary that snapped to a curve's end
// point is that curve's node.
struct StrokeGraph {
  std::vector<std::vector<std::size_t>> adjacency;
  std::vector<std::optional<double>> heights;  // settled anchors only
  std::vector<std::size_t> node;               // the node of each stroke boundary
};

StrokeGraph strokeGraph(const std::vector<const document::Curve*>& curves,
                        const std::vector<std::vector<std::size_t>>& pieceAdjacency,
                        const std::vector<Boundary>& known, const scene::RayScene& base) {
  std::vector<GraphCurve> list;
  std::vector<const document::Curve*> usable;
  for (const document::Curve* c : curves) {
    if (c->points.size() >= 2) {
      list.push_back({c, settledAt(*c, false), settledAt(*c, true)});
      usable.push_back(c);
    }
  }
  const HeightGraph doc = curveHeightGraph(list, solid::defaultTolerance(usable), base);
  StrokeGraph out;
  out.adjacency = doc.adjacency;
  out.heights = doc.heights;
  for (const Boundary& b : known) {
    std::optional<std::size_t> at;
    if (const std::optional<Anchor>& a = b.anchor; a && a->atEnd) {
      for (std::size_t e = 0; e < doc.graph.edges.size() && !at; ++e) {
        if (doc.graph.edges[e].id == a->curve) {
          const bool first = a->point == list[e].curve->points.front();
          at = first ? doc.graph.edges[e].start : doc.graph.edges[e].end;
        }
      }
    }
    if (at) {
      out.node.push_back(*at);
    } else {
      out.node.push_back(out.adjacency.size());
      out.adjacency.emplace_back();
      out.heights.push_back(b.height);
    }
  }
  for (std::size_t j = 0; j < pieceAdjacency.size(); ++j) {
    for (const std::size_t i : pieceAdjacency[j]) {
      out.adjacency[out.node[j]].push_back(out.node[i]);
    }
  }
  return out;
}

std::string describe(const ShellPieceResult& r) {
  std::string s(curveTypeName(r.info.inferred));
  std::vector<std::string> notes;
  if (r.info.matched) {
    notes.emplace_back("matched");
  }
  if (r.info.snappedStart || r.info.snappedEnd) {
    notes.emplace_back("snapped");
  }
  if (r.info.swapped) {
    notes.emplace_back("swapped");
  }
  if (r.info.forced) {
    notes.emplace_back("forced");
  }
  if (r.info.planar) {
    notes.emplace_back("planar");
  }
  if (r.info.fellBack && !r.info.planar) {
    notes.emplace_back(std::string("unfit ") + std::string(curveTypeName(r.info.classified)));
  }
  for (std::size_t i = 0; i < notes.size(); ++i) {
    s += (i == 0 ? " (" : ", ") + notes[i];
  }
  return notes.empty() ? s : s + ")";
}

// Sets one end of `to` (its last point when `toLast`, else its first) and its height there to
// one end of `from` (its last point when `fromLast`, else its first), exactly.
void joinAt(const InferredCurve& from, bool fromLast, InferredCurve& to, bool toLast) {
  const std::size_t i = fromLast ? from.points.size() - 1 : 0;
  const std::size_t j = toLast ? to.points.size() - 1 : 0;
  to.points[j] = from.points[i];
  if (i < from.heights.size() && j < to.heights.size()) {
    to.heights[j] = from.heights[i];
  }
}

// Whether the stroke ends where it started, within the snap tolerance (pixels).
bool strokeClosed(const std::vector<Vec2>& pixels, const ShellToolOptions& options) {
  return pixels.size() >= 3 &&
         (pixels.front() - pixels.back()).norm() <= options.context.snapPixels;
}

// The stroke's curves as loop pieces: piece k gets the id ids(k); `mirror`: mirrored copies.
template <typename IdOf>
std::vector<solid::LoopPatchCurve> loopPieces(const ShellStrokeResult& result,
                                              const ShellToolOptions& options, bool mirror,
                                              const IdOf& ids) {
  std::vector<solid::LoopPatchCurve> out;
  for (std::size_t k = 0; k < result.pieces.size(); ++k) {
    const ShellPieceResult& r = result.pieces[k];
    out.push_back({ids(k), mirror ? mirrored(r.curve.points, *options.symmetry) : r.curve.points,
                   std::string(curveTypeName(r.curve.type))});
  }
  return out;
}

std::string describe(const ShellStrokeResult& result) {
  std::string s = "shell:";
  for (const ShellPieceResult& r : result.pieces) {
    s += (s.back() == ':' ? " " : ", ") + describe(r);
  }
  return s;
}

}  // namespace

nlohmann::json toJson(const ShellInfo& info) {
  return {{"classified", std::string(curveTypeName(info.classified))},
          {"inferred", std::string(curveTypeName(info.inferred))},
          {"matched", info.matched},
          {"matched_feature", info.matchedFeature},
          {"snapped_start", info.snappedStart},
          {"snapped_end", info.snappedEnd},
          {"start_anchor", info.startAnchor},
          {"end_anchor", info.endAnchor},
          {"settled_start", info.settledStart},
          {"settled_end", info.settledEnd},
          {"graph_height", info.graphHeight},
          {"swapped", info.swapped},
          {"forced", info.forced},
          {"planar", info.planar},
          {"fell_back", info.fellBack},
          {"fit", info.fit},
          {"mirrored", info.mirrored},
          {"height", info.height},
          {"piece", info.piece},
          {"pieces", info.pieces},
          {"base_layer", info.baseLayer}};
}

ShellModifiers shellModifiers(const std::vector<std::string>& modifiers) {
  ShellModifiers out;
  out.swap = std::ranges::find(modifiers, "shift") != modifiers.end();
  out.planar = std::ranges::find(modifiers, "space") != modifiers.end();
  return out;
}

Polyline3 mirrored(const Polyline3& points, const geometry::Plane& plane) {
  Polyline3 out;
  out.reserve(points.size());
  for (const Vec3& p : points) {
    out.push_back(p - 2.0 * plane.signedDistance(p) * plane.normal);
  }
  return out;
}

ShellStrokeResult readShellStroke(const ToolContext& context, const std::vector<Vec2>& pixels,
                                  const std::string& drawingLayer, const ShellToolOptions& options,
                                  const ShellModifiers& modifiers, StageTimes& stages) {
  const std::string base = context.baseLayer.empty() ? drawingLayer : context.baseLayer;
  const geometry::Polyline2 stroke(pixels.begin(), pixels.end());

  Clock::time_point start = Clock::now();
  const ShellScene scene = shellScene(context, base);
  ShellStrokeResult result;
  result.classification = classifyStroke(stroke, scene);
  stages.emplace_back("classify", msSince(start));

  // Context: the stroke's ends snap to the curves of the layers up to the drawing layer (and the
  // base layer, when it is above).
  start = Clock::now();
  const bool closedStroke = strokeClosed(pixels, options);
  const std::vector<PlannedPiece> planned =
      planPieces(result.classification, options, modifiers, closedStroke);
  const std::size_t top =
      std::max(context.document.layerIndex(drawingLayer), context.document.layerIndex(base));
  std::vector<const document::Curve*> curves;
  for (std::size_t l = 0; l <= top; ++l) {
    for (const document::Curve& c : context.document.layers[l].curves) {
      curves.push_back(&c);
    }
  }
  const std::size_t count = planned.size();
  // Boundary j is where piece j starts (j = count: where the last one ends); a closed stroke's
  // last boundary is its first.
  const bool closed = count >= 2 && closedStroke;
  const std::size_t nodes = closed ? count : count + 1;
  auto node = [nodes](std::size_t j) { return j % nodes; };
  std::vector<Boundary> boundaries(nodes);
  for (const std::size_t j : {std::size_t{0}, count}) {
    if (j == count && closed) {
      continue;
    }
    const Vec2& pixel = j == 0 ? pixels.front() : pixels.back();
    if (std::optional<Anchor> a =
            snapToCurves(pixel, curves, context.camera, *scene.base, options.context)) {
      boundaries[node(j)] = Boundary{a->point, a->height, a};
    }
  }
  stages.emplace_back("context", msSince(start));

  start = Clock::now();
  result.pieces.resize(count);
  auto piecePixels = [&stroke](const StrokePiece& p) {
    return geometry::Polyline2(stroke.begin() + static_cast<std::ptrdiff_t>(p.first),
                               stroke.begin() + static_cast<std::ptrdiff_t>(p.last) + 1);
  };
  auto infer = [&](std::size_t k, const EndConstraint& first, const EndConstraint& last) {
    const PlannedPiece& p = planned[k];
    ShellPieceResult& r = result.pieces[k];
    r.piece = p.piece;
    r.curve = inferCurve(piecePixels(p.piece), p.type, p.piece.match, scene, first, last,
                         modifiers.planar);
    // A snapped end is the anchor itself (at most the snap tolerance from the stroke's end).
    const Boundary& b0 = boundaries[node(k)];
    const Boundary& b1 = boundaries[node(k + 1)];
    for (const auto& [b, at] :
         {std::pair{&b0, std::size_t{0}}, std::pair{&b1, r.curve.points.size() - 1}}) {
      if (b->anchor) {
        r.curve.points[at] = b->anchor->point;
        if (at < r.curve.heights.size()) {
          r.curve.heights[at] = b->anchor->height;
        }
      }
    }
    ShellInfo& info = r.info;
    info.classified = p.piece.type;
    info.inferred = r.curve.type;
    info.matched = p.type == CurveType::ShellContour && p.piece.match.has_value();
    if (info.matched && p.piece.match->feature) {
      info.matchedFeature = p.piece.match->featureId;
    }
    info.snappedStart = b0.anchor.has_value();
    info.snappedEnd = b1.anchor.has_value();
    // Contour and normal plane ends are fixed by their own rule.
    const bool fixedEnds = p.type == CurveType::ShellContour || p.type == CurveType::NormalPlane;
    info.settledStart = fixedEnds || first.point.has_value();
    info.settledEnd = fixedEnds || last.point.has_value();
    info.startAnchor = b0.anchor ? b0.anchor->curve : "";
    info.endAnchor = b1.anchor ? b1.anchor->curve : "";
    info.swapped = p.swapped;
    info.forced = p.forced;
    info.planar = modifiers.planar;
    info.fellBack = r.curve.fellBack;
    info.height = r.curve.height;
    info.piece = k;
    info.pieces = count;
    info.baseLayer = base;
  };
  // Contours and normal plane curves first: they need no height, and their ends anchor their
  // neighbours.
  auto anchoring = [](CurveType t) {
    return t == CurveType::ShellContour || t == CurveType::NormalPlane;
  };
  for (std::size_t k = 0; k < count; ++k) {
    if (anchoring(planned[k].type)) {
      infer(k, constraintAt(boundaries[node(k)]), constraintAt(boundaries[node(k + 1)]));
    }
  }
  std::vector<Boundary> known = boundaries;
  for (std::size_t k = 0; k < count; ++k) {
    if (!anchoring(planned[k].type)) {
      continue;
    }
    const InferredCurve& c = result.pieces[k].curve;
    for (const auto& [j, at] :
         {std::pair{node(k), std::size_t{0}}, std::pair{node(k + 1), c.points.size() - 1}}) {
      if (!known[j].point) {
        known[j].point = c.points[at];
        known[j].height = c.heights.empty() ? c.height : c.heights[at];
      }
    }
  }
  // The others: a known end is an adjacent anchor; an end without one gets the height of the
  // anchors a breadth-first search reaches (weighted 1 / edges), first through the stroke's pieces
  // and the document's curve graph (where a stroke end snapped to a curve's end point, the two are
  // one node) to the settled anchors, else along the stroke's pieces to its known ends.
  std::vector<std::vector<std::size_t>> adjacency(nodes);
  for (std::size_t k = 0; k < count; ++k) {
    if (node(k) != node(k + 1)) {
      adjacency[node(k)].push_back(node(k + 1));
      adjacency[node(k + 1)].push_back(node(k));
    }
  }
  std::vector<std::optional<double>> heights(nodes);
  for (std::size_t j = 0; j < nodes; ++j) {
    heights[j] = known[j].height;
  }
  std::optional<StrokeGraph> graph;  // built when an end needs it
  for (std::size_t k = 0; k < count; ++k) {
    if (anchoring(planned[k].type)) {
      continue;
    }
    bool fromGraph = false;
    auto endAt = [&](std::size_t j) {
      if (known[j].height) {
        return constraintAt(known[j]);
      }
      if (!graph) {
        graph = strokeGraph(curves, adjacency, known, *scene.base);
      }
      std::optional<double> h = graphHeight(graph->adjacency, graph->heights, graph->node[j]);
      if (!h) {
        h = graphHeight(adjacency, heights, j);
      }
      fromGraph = fromGraph || h.has_value();
      return EndConstraint{std::nullopt, h};
    };
    const EndConstraint first = endAt(node(k));
    const EndConstraint last = endAt(node(k + 1));
    infer(k, first, last);
    result.pieces[k].info.graphHeight = fromGraph;
  }
  // Joints: each piece starts exactly where the one before it ends (the later piece anchored at
  // the earlier piece's end, as a snap anchors a stroke end; both points lie on the ray of the
  // sample they share, so the curve still projects onto the stroke), and a closed stroke's last
  // piece ends where its first starts.
  for (std::size_t k = 1; k < count; ++k) {
    joinAt(result.pieces[k - 1].curve, true, result.pieces[k].curve, false);
  }
  if (closed) {
    joinAt(result.pieces.front().curve, false, result.pieces.back().curve, true);
  }
  stages.emplace_back("infer", msSince(start));

  start = Clock::now();
  for (ShellPieceResult& r : result.pieces) {
    r.info.fit = isFit(r.curve, context.camera);
  }
  stages.emplace_back("fitness", msSince(start));
  return result;
}

OptionsPtr ShellTool::parseOptions(const json::JsonReader& options) const {
  auto out = std::make_shared<ShellToolOptions>();
  if (options.has("force_type")) {
    const json::JsonReader type = options["force_type"];
    try {
      out->forceType = parseCurveType(type.string(), false);
    } catch (const InputError& err) {
      throw withContext(type.path(), err);
    }
  }
  if (options.has("symmetry")) {
    const json::JsonReader plane = options["symmetry"];
    plane.requireKnownKeys({"point", "normal"}, "a symmetry plane", "field");
    const json::JsonReader normal = plane["normal"];
    if (normal.vec3().norm() < 1e-12) {
      normal.fail("a non-zero normal");
    }
    out->symmetry = geometry::Plane::fromPointNormal(plane["point"].vec3(), normal.vec3());
  }
  if (options.has("snap_pixels")) {
    const json::JsonReader px = options["snap_pixels"];
    if (px.number() < 0) {
      px.fail("a screen tolerance in pixels (>= 0)");
    }
    out->context.snapPixels = px.number();
  }
  if (options.has("patch")) {
    const json::JsonReader patch = options["patch"];
    if (!patch.value().is_boolean()) {
      patch.fail("true or false");
    }
    out->patch = patch.value().get<bool>();
  }
  return out;
}

std::vector<ToolPreset> ShellTool::presets(const ToolContext& /*context*/) const {
  std::vector<ToolPreset> out = {{"Auto", nlohmann::json::object()}};
  for (const CurveType t : kCurveTypes) {
    if (t != CurveType::PlanarFallback) {
      out.push_back({"Force " + std::string(curveTypeName(t)),
                     {{"force_type", std::string(curveTypeName(t))}}});
    }
  }
  return out;
}

document::Edit ShellTool::apply(const ToolContext& context, const ToolRequest& request,
                                StageTimes& stages) const {
  const auto& options = optionsAs<ShellToolOptions>(request.options);
  const std::vector<Vec2> pixels = request.stroke.distinctPositions();
  ShellStrokeResult result = readShellStroke(context, pixels, request.layer, options,
                                             shellModifiers(request.stroke.modifiers), stages);
  const bool closed = strokeClosed(pixels, options);
  document::Edit edit;
  edit.label = "shell stroke";
  const document::DrawnStroke drawn = drawnStroke(context, request);
  auto add = [&](const Polyline3& points, const ShellPieceResult& r, bool mirror) {
    document::Curve c;
    c.points = points;
    c.tool = "shell";
    c.type = std::string(curveTypeName(r.curve.type));
    c.strokes = {drawn};
    ShellInfo info = r.info;
    info.mirrored = mirror;
    c.data.set("shell.info", document::makeData("shell.info", info));
    c.data.set("shell.height", document::makeData("shell.height", r.curve.height));
    c.data.set("shell.heights", document::makeData("shell.heights", r.curve.heights));
    edit.additions.push_back({request.layer, 0, std::move(c)});
  };
  for (const ShellPieceResult& r : result.pieces) {
    add(r.curve.points, r, false);
    if (options.symmetry) {
      add(mirrored(r.curve.points, *options.symmetry), r, true);
    }
  }
  if (closed && result.pieces.size() == 1) {
    // One piece closed on itself: a closed curve (and its mirror image).
    for (document::PlacedItem& a : edit.additions) {
      std::get<document::Curve>(a.item).closed = true;
    }
  }
  std::string detail = describe(result);
  if (options.patch && request.outcome != nullptr) {
    const document::Document& doc = context.document;
    const std::uint64_t stride = options.symmetry ? 2 : 1;
    for (const bool mirror : {false, true}) {
      if (mirror && !options.symmetry) {
        continue;
      }
      const auto ids = [&](std::size_t k) {
        return doc.peekId(document::ItemKind::Curve, stride * k + (mirror ? 1 : 0));
      };
      const auto loop = strokeLoop(doc, loopPieces(result, options, mirror, ids), closed);
      if (!loop) {
        continue;
      }
      solid::LoopPatchOptions patch;
      patch.pendingCurves = edit.additions.size();
      for (const document::Edit& f : request.outcome->followUps) {
        patch.pendingCurves += f.additions.size() - 1;  // an envelope's back curves
      }
      try {
        request.outcome->followUps.push_back(
            solid::loopPatchEdit(context, *loop, request.layer, patch));
        detail += "; closes a loop of " + std::to_string(loop->size()) + " curves";
      } catch (const InputError& err) {
        detail += std::string("; a loop closes but makes no patch: ") + err.what();
      }
    }
  }
  if (request.outcome != nullptr) {
    request.outcome->detail = detail;
  }
  return edit;
}

Preview ShellTool::preview(const ToolContext& context, const ToolRequest& request) const {
  Preview out;
  const std::vector<Vec2> pixels = request.stroke.distinctPositions();
  if (pixels.size() < 2) {
    return out;
  }
  try {
    StageTimes stages;
    const auto& options = optionsAs<ShellToolOptions>(request.options);
    const ShellStrokeResult result = readShellStroke(
        context, pixels, request.layer, options, shellModifiers(request.stroke.modifiers), stages);
    for (const ShellPieceResult& r : result.pieces) {
      out.curves.push_back({r.curve.points, PreviewRole::Result});
      if (options.symmetry) {
        out.curves.push_back({mirrored(r.curve.points, *options.symmetry), PreviewRole::Result});
      }
    }
    out.message = describe(result);
    if (options.patch) {
      const auto ids = [](std::size_t k) { return "(new " + std::to_string(k) + ")"; };
      if (const auto loop = strokeLoop(context.document, loopPieces(result, options, false, ids),
                                       strokeClosed(pixels, options))) {
        std::vector<Polyline3> polylines;
        for (const solid::LoopPatchCurve& c : *loop) {
          polylines.push_back(c.points);
        }
        out.loops.push_back(solid::loopPreview(polylines, context.camera));
        // The loop's Coons patch at a coarse resolution, shaded (an envelope's back half is not
        // previewed: it needs the base geometry's closest points, too slow for every move).
        try {
          const geometry::PatchMesh patch =
              geometry::coonsPatch(geometry::loopSides(polylines), kPatchPreviewResolution);
          out.patches.push_back({patch.vertices, patch.triangles});
        } catch (const InputError&) {
          // degenerate curves: the 2D loop alone (the message of the edit names the problem)
        }
        out.message += "; closes a loop of " + std::to_string(loop->size()) + " curves";
      }
    }
  } catch (const InputError& err) {
    out.message = std::string("shell: ") + err.what();
  }
  return out;
}

bool fullPreviewDue(std::size_t samples, std::size_t lastFull) {
  if (lastFull == 0) {
    return samples >= 2;
  }
  constexpr std::size_t kEvery = 4;   // samples between full readings of a short stroke
  constexpr std::size_t kGrowth = 8;  // then a full reading after 1/8 more of the stroke
  return samples >= lastFull + std::max(kEvery, lastFull / kGrowth);
}

namespace {

// The shell tool's stroke in progress: full readings on fullPreviewDue's schedule, and in between
// the last reading's last curve extended by the new samples at its end's view depth (a cheap
// stand-in while the pen moves). finish() is apply(), so the edit equals replay's bit for bit.
class ShellOperation final : public StrokeOperation {
 public:
  ShellOperation(const ShellTool& tool, const ToolContext& context, StrokeStart start)
      : StrokeOperation(context, std::move(start)), tool_(tool) {}

  document::Edit finish(StageTimes& stages) override {
    return tool_.apply(context(), request(), stages);
  }

 private:
  void extended(std::size_t /*firstNew*/) override {
    const std::vector<Vec2> pixels = stroke().distinctPositions();
    if (fullPreviewDue(pixels.size(), lastFull_)) {
      full_ = tool_.preview(context(), request());
      lastFull_ = pixels.size();
      preview_ = full_;
      return;
    }
    if (full_.curves.empty() || pixels.size() <= lastFull_) {
      return;
    }
    // The new samples at the view depth of the last reading's end.
    const view::Camera& camera = context().camera;
    preview_ = full_;
    PreviewCurve& last = preview_.curves.back();
    if (last.points.empty()) {
      return;
    }
    const double depth = camera.viewDepth(last.points.back());
    if (!(depth > 0.0) || !std::isfinite(depth)) {
      return;
    }
    for (std::size_t i = lastFull_; i < pixels.size(); ++i) {
      last.points.push_back(camera.unproject(pixels[i], depth));
    }
  }

  const ShellTool& tool_;
  Preview full_;              // the last full reading
  std::size_t lastFull_ = 0;  // the distinct samples it read (0 = none yet)
};

}  // namespace

std::unique_ptr<StrokeOperation> ShellTool::begin(const ToolContext& context,
                                                  StrokeStart start) const {
  return std::make_unique<ShellOperation>(*this, context, std::move(start));
}

}  // namespace skein::tools::shell
