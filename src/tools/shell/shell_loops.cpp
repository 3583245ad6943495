#include "skein/tools/shell/shell_loops.h"

#include "skein/tools/solid/curve_graph.h"

#include <algorithm>

namespace skein::tools::shell {

std::optional<std::vector<solid::LoopPatchCurve>> strokeLoop(
    const document::Document& doc, const std::vector<solid::LoopPatchCurve>& pieces,
    bool closedStroke) {
  if (pieces.empty()) {
    return std::nullopt;
  }
  if (closedStroke) {
    return pieces;
  }
  // The pieces joined into one curve that is not in the document.
  document::Curve joined;
  joined.id = "(stroke)";
  for (const solid::LoopPatchCurve& p : pieces) {
    joined.points.insert(joined.points.end(),
                         joined.points.empty() ? p.points.begin() : p.points.begin() + 1,
                         p.points.end());
  }
  const std::optional<solid::CurveLoop> loop = solid::loopClosedBy(doc, joined);
  if (!loop) {
    return std::nullopt;
  }
  std::vector<solid::LoopPatchCurve> out = pieces;
  for (std::size_t k = 1; k < loop->curves.size(); ++k) {
    const solid::LoopCurve& lc = loop->curves[k];
    const document::Curve* c = doc.findCurve(lc.id);
    solid::LoopPatchCurve curve{lc.id, c->points, c->type};
    if (lc.reversed) {
      std::reverse(curve.points.begin(), curve.points.end());
    }
    out.push_back(std::move(curve));
  }
  return out;
}

}  // namespace skein::tools::shell
