#pragma once
// The world's principal axes x, y, z, as the orthographic sketch surfaces name them.

#include "skein/types.h"

#include <string>

namespace skein::geometry {

enum class Axis { X, Y, Z };

// The unit world vector along the axis (+x, +y or +z).
Vec3 axisVector(Axis axis);

// "x", "y" or "z".
std::string axisName(Axis axis);

// Parses "x", "y" or "z"; throws InputError naming what was found otherwise.
Axis axisFromName(const std::string& name);

// The principal axis most parallel to direction (ties: x before y before z). Precondition: the
// direction is finite and non-zero.
Axis nearestAxis(const Vec3& direction);

}  // namespace skein::geometry
