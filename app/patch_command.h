#pragma once
// The app's "Make patch" button: the make_patch command for the drawing layer's loose curves.
// The app has no curve selection (the document's selection is the axis widget's point), so the
// curves are those of the layer that bound no surface yet: curves from any tool that close one
// loop (a circle drawn with the plane tool, four ILoveSketch curves) become its patch.

#include "skein/document/document.h"
#include "skein/session/event.h"

#include <optional>
#include <string>
#include <vector>

namespace skein::app {

struct PatchCommand {
  std::vector<document::Id> curves;            // the layer's curves that bound no surface, in order
  std::optional<session::CommandEvent> event;  // make_patch of them, when they close one loop
  std::string reason;  // why there is no event (no such curves, or loopOf's error); else empty
};

// The make_patch command for the curves of `layer` (a layer of `doc`) that are in no surface's
// `boundary`, when they form exactly one closed loop (tools::solid::loopOf, default tolerance).
// Throws InputError for an unknown layer.
PatchCommand layerPatchCommand(const document::Document& doc, const std::string& layer);

}  // namespace skein::app
