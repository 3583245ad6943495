#pragma once
// The edit that turns a closed loop of curves into a patch (SecondSkin section 4.2): the Coons
// patch of the loop, or, for a loop with two non-adjacent shell contours, the envelope band. Used
// by the make_patch command and by the shell tool when a stroke closes a loop.

#include "skein/document/document.h"
#include "skein/geometry/coons_patch.h"
#include "skein/tools/tool_context.h"
#include "skein/types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skein::tools::solid {

// One curve of a loop by its geometry (so curves not in the document yet can take part).
struct LoopPatchCurve {
  document::Id id;
  Polyline3 points;  // world, oriented along the loop (>= 2 points)
  std::string type;  // the curve's type ("shell_contour", ...)
};

struct LoopPatchOptions {
  geometry::PatchResolution resolution;  // default 17 x 17
  bool envelope = true;                  // two non-adjacent shell contours make the envelope band
  // How many curves the edits committed before this one add and the document does not have yet
  // (the back curves of an envelope get the ids after them).
  std::uint64_t pendingCurves = 0;
};

// The edit adding to `layer` the patch of the closed loop `curves` (head to tail, the last ending
// where the first starts; >= 1): a Surface of type "coons" with boundary = the ids in loop order
// and grid rows x columns; or, with two non-adjacent curves of type "shell_contour" and
// options.envelope, the two back curves (type "envelope_back") and a Surface of type "envelope"
// (boundary = the loop's ids then the back curves'). Throws InputError for degenerate curves.
document::Edit loopPatchEdit(const ToolContext& context, const std::vector<LoopPatchCurve>& curves,
                             const std::string& layer, const LoopPatchOptions& options);

}  // namespace skein::tools::solid
