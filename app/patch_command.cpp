#include "patch_command.h"

#include "skein/error.h"
#include "skein/tools/solid/curve_graph.h"

#include <set>

namespace skein::app {

PatchCommand layerPatchCommand(const document::Document& doc, const std::string& layer) {
  const document::Layer& l = doc.layer(layer);
  std::set<document::Id> bounding;
  for (const document::Layer& other : doc.layers) {
    for (const document::Surface& s : other.surfaces) {
      bounding.insert(s.boundary.begin(), s.boundary.end());
    }
  }
  PatchCommand out;
  for (const document::Curve& c : l.curves) {
    if (!bounding.contains(c.id)) {
      out.curves.push_back(c.id);
    }
  }
  if (out.curves.empty()) {
    out.reason = "no curves on layer '" + layer + "' outside a patch";
    return out;
  }
  try {
    tools::solid::loopOf(doc, out.curves);
  } catch (const InputError& err) {
    out.reason = err.what();
    return out;
  }
  out.event = session::CommandEvent{"make_patch", {{"curves", out.curves}}};
  return out;
}

}  // namespace skein::app
