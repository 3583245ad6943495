#include "skein/tools/solid/loop_patch.h"

#include "skein/geometry/loop_corners.h"
#include "skein/tools/shell/curve_type.h"
#include "skein/tools/solid/envelope.h"
#include "skein/tools/solid/swept_volume.h"

#include <array>
#include <limits>
#include <optional>

namespace skein::tools::solid {
namespace {

// The base geometry under `layer`: the layers below it with what was sketched on them, or, for
// the bottom layer, its own meshes.
const scene::RayScene& baseScene(const ToolContext& context, const std::string& layer) {
  const document::Document& doc = context.document;
  const std::size_t index = doc.layerIndex(layer);
  const cache::LayerSceneSpec spec = index > 0
                                         ? cache::LayerSceneSpec{doc.layers[index - 1].name, true}
                                         : cache::LayerSceneSpec{layer, false};
  return context.cache.layerScene(doc, spec);
}

// Where the loop's two shell contour curves are, when there are exactly two and they are not
// neighbours (an enveloping loop), else nullopt.
std::optional<std::array<std::size_t, 2>> envelopeContours(
    const std::vector<LoopPatchCurve>& curves) {
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    if (curves[k].type == shell::curveTypeName(shell::CurveType::ShellContour)) {
      at.push_back(k);
    }
  }
  const std::size_t n = curves.size();
  if (at.size() != 2 || at[1] - at[0] == 1 || at[1] - at[0] == n - 1) {
    return std::nullopt;
  }
  return std::array<std::size_t, 2>{at[0], at[1]};
}

// The curves from loop position `from` up to, not including, `to` (> from; taken modulo the
// loop size), joined.
Polyline3 chain(const std::vector<LoopPatchCurve>& curves, std::size_t from, std::size_t to) {
  Polyline3 out;
  const std::size_t n = curves.size();
  for (std::size_t k = from; k < to; ++k) {
    const Polyline3& p = curves[k % n].points;
    out.insert(out.end(), out.empty() ? p.begin() : p.begin() + 1, p.end());
  }
  return out;
}

// The edit of an enveloping loop: its two back curves, and the band around the base geometry.
document::Edit makeEnvelope(const ToolContext& context, const std::vector<LoopPatchCurve>& curves,
                            const std::array<std::size_t, 2>& contours, const std::string& layer,
                            const LoopPatchOptions& options) {
  const document::Document& doc = context.document;
  const std::size_t n = curves.size();
  const std::array<Polyline3, 4> front = {
      curves[contours[0]].points, chain(curves, contours[0] + 1, contours[1]),
      curves[contours[1]].points, chain(curves, contours[1] + 1, contours[0] + n)};
  const scene::RayScene& base = baseScene(context, layer);
  const std::optional<Footprint> closest =
      base.objectCount() > 0 ? std::optional<Footprint>(footprintOn(base)) : std::nullopt;
  const BackLoop back = backLoop(front, closest);
  const geometry::PatchMesh band = envelopeBand(front, back, options.resolution);
  document::Edit edit;
  edit.label = "make patch (envelope)";
  document::Surface s;
  for (const Polyline3* p : {&back.backA, &back.backB}) {
    document::Curve c;
    c.points = *p;
    c.tool = "solid";
    c.type = "envelope_back";
    edit.additions.push_back({layer, 0, std::move(c)});
  }
  for (const LoopPatchCurve& c : curves) {
    s.boundary.push_back(c.id);
  }
  s.boundary.push_back(doc.peekId(document::ItemKind::Curve, options.pendingCurves));
  s.boundary.push_back(doc.peekId(document::ItemKind::Curve, options.pendingCurves + 1));
  s.vertices = band.vertices;
  s.triangles = band.triangles;
  s.grid = {static_cast<std::uint32_t>(band.rows), static_cast<std::uint32_t>(band.columns)};
  s.type = "envelope";
  edit.additions.push_back({layer, 0, std::move(s)});
  return edit;
}

}  // namespace

document::Edit loopPatchEdit(const ToolContext& context, const std::vector<LoopPatchCurve>& curves,
                             const std::string& layer, const LoopPatchOptions& options) {
  if (const auto contours = envelopeContours(curves); options.envelope && contours) {
    return makeEnvelope(context, curves, *contours, layer, options);
  }
  std::vector<Polyline3> polylines;
  polylines.reserve(curves.size());
  for (const LoopPatchCurve& c : curves) {
    polylines.push_back(c.points);
  }
  const std::vector<Polyline3> sides = geometry::loopSides(polylines);
  const geometry::PatchMesh patch = geometry::coonsPatch(sides, options.resolution);
  document::Surface s;
  s.vertices = patch.vertices;
  s.triangles = patch.triangles;
  for (const LoopPatchCurve& c : curves) {
    s.boundary.push_back(c.id);
  }
  s.grid = {static_cast<std::uint32_t>(patch.rows), static_cast<std::uint32_t>(patch.columns)};
  s.type = "coons";
  document::Edit edit;
  edit.label = "make patch";
  edit.additions.push_back({layer, 0, std::move(s)});
  return edit;
}

}  // namespace skein::tools::solid
