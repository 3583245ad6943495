#include "skein/geometry/principal_axis.h"

#include "skein/error.h"

#include <cmath>

namespace skein::geometry {

Vec3 axisVector(Axis axis) {
  switch (axis) {
    case Axis::X:
      return Vec3::UnitX();
    case Axis::Y:
      return Vec3::UnitY();
    case Axis::Z:
      return Vec3::UnitZ();
  }
  return Vec3::UnitZ();
}

std::string axisName(Axis axis) {
  switch (axis) {
    case Axis::X:
      return "x";
    case Axis::Y:
      return "y";
    case Axis::Z:
      return "z";
  }
  return "z";
}

Axis axisFromName(const std::string& name) {
  if (name == "x") {
    return Axis::X;
  }
  if (name == "y") {
    return Axis::Y;
  }
  if (name == "z") {
    return Axis::Z;
  }
  throw InputError(R"(axis: expected "x", "y" or "z", found ")" + name + "\"");
}

Axis nearestAxis(const Vec3& direction) {
  const Vec3 a = direction.cwiseAbs();
  if (a.x() >= a.y() && a.x() >= a.z()) {
    return Axis::X;
  }
  return a.y() >= a.z() ? Axis::Y : Axis::Z;
}

}  // namespace skein::geometry
