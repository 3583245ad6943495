#include "skein/tools/shell/curve_type.h"

#include "skein/error.h"

namespace skein::tools::shell {

std::string_view curveTypeName(CurveType type) {
  switch (type) {
    case CurveType::ShellContour:
      return "shell_contour";
    case CurveType::ShellProjection:
      return "shell_projection";
    case CurveType::TangentPlane:
      return "tangent_plane";
    case CurveType::NormalPlane:
      return "normal_plane";
    case CurveType::PlanarFallback:
      return "planar_fallback";
  }
  return "unknown";
}

CurveType parseCurveType(const std::string& name, bool allowFallback) {
  std::string known;
  for (const CurveType t : kCurveTypes) {
    if (t == CurveType::PlanarFallback && !allowFallback) {
      continue;
    }
    if (curveTypeName(t) == name) {
      return t;
    }
    known += (known.empty() ? "" : ", ") + std::string(curveTypeName(t));
  }
  throw InputError("shell: unknown curve type '" + name + "'; expected one of " + known);
}

}  // namespace skein::tools::shell
