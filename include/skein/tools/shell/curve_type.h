#pragma once
// The types of curve SecondSkin infers from a stroke drawn over a base layer (secondskin.txt,
// Sec. 3.1), and their names in events and models.

#include <array>
#include <string>
#include <string_view>

namespace skein::tools::shell {

enum class CurveType {
  ShellContour,     // a silhouette of the shell: an offset of the base layer's contour
  ShellProjection,  // a curve on the offset surface of the base layer at the shell height
  TangentPlane,     // a planar curve on a plane tangent to the shell (a straight-ish stroke)
  NormalPlane,      // a curve leaving the surface in the plane of the surface normal
  PlanarFallback,   // replaced by the fittest planar curve (fitness test, Sec. 3.3)
};

// Every type, in the order above.
inline constexpr std::array<CurveType, 5> kCurveTypes = {
    CurveType::ShellContour, CurveType::ShellProjection, CurveType::TangentPlane,
    CurveType::NormalPlane, CurveType::PlanarFallback};

// The event and model name: "shell_contour", "shell_projection", "tangent_plane",
// "normal_plane", "planar_fallback".
std::string_view curveTypeName(CurveType type);

// The type named `name`; throws InputError naming it and listing the known names. With
// `allowFallback` false, "planar_fallback" is rejected too (it cannot be forced).
CurveType parseCurveType(const std::string& name, bool allowFallback = true);

}  // namespace skein::tools::shell
