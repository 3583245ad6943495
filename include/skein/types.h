#pragma once
// Basic math types shared by every Skein area. World units are whatever the scene uses; world
// space is right-handed with +y up unless a scene says otherwise.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace skein {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Vec3i = Eigen::Vector3i;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

// The z component of the cross product of two 2D vectors: a.x b.y - a.y b.x (positive when b
// turns counter-clockwise from a).
inline double cross2(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// A 3D polyline in world space.
using Polyline3 = std::vector<Vec3>;

// True when every coordinate of v is finite (no NaN, no infinity).
template <typename Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& v) {
  return v.allFinite();
}

}  // namespace skein
