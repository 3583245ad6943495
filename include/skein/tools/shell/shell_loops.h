#pragma once
// Loops from shell strokes (SecondSkin section 4.1): the closed loop of curves a stroke's new
// curves make, on their own (a stroke closed on itself) or with the document's curves.

#include "skein/document/document.h"
#include "skein/tools/solid/loop_patch.h"

#include <optional>
#include <vector>

namespace skein::tools::shell {

// The loop that a stroke's new curves `pieces` (in stroke order, head to tail, each with the id
// it will get and >= 2 points; not in `doc` yet) close. `closedStroke`: the stroke ended where it
// started (within the snap tolerance): the loop is the pieces themselves. Otherwise the pieces
// forward followed by the fewest document curves leading from the last piece's end back to the
// first one's start (solid::loopClosedBy over the pieces joined; world tolerance: its default).
// nullopt when they close no loop (or `pieces` is empty).
std::optional<std::vector<solid::LoopPatchCurve>> strokeLoop(
    const document::Document& doc, const std::vector<solid::LoopPatchCurve>& pieces,
    bool closedStroke);

}  // namespace skein::tools::shell
