#include "skein/tools/preview.h"

namespace skein::tools {

std::vector<Polyline3> Preview::curvesOf(PreviewRole role) const {
  std::vector<Polyline3> out;
  for (const PreviewCurve& c : curves) {
    if (c.role == role) {
      out.push_back(c.points);
    }
  }
  return out;
}

}  // namespace skein::tools
