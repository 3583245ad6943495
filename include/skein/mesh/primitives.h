#pragma once
// Built-in primitive meshes, closed and outward-facing except the plane. Sizes are world units.
// Each is named `builtin:<name>` in a session file, with these fields and defaults.

#include "skein/mesh/triangle_mesh.h"

#include <cstddef>

namespace skein::mesh {

struct SphereOptions {
  double radius = 1.0;  // > 0
  Vec3 center = Vec3::Zero();
  int resolution = 32;  // segments around the equator (>= 3); half as many rings
};

struct TorusOptions {
  double majorRadius = 1.0;   // distance from the centre to the tube's centre line, > 0
  double minorRadius = 0.25;  // tube radius, > 0
  Vec3 center = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();  // axis of revolution, non-zero
  int resolution = 32;        // segments around the axis (>= 3); half as many around the tube
};

struct CylinderOptions {
  double radius = 0.5;  // > 0
  double height = 1.0;  // length along the axis, > 0 (for a capsule: including caps)
  Vec3 center = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();  // non-zero
  int resolution = 32;        // segments around the axis (>= 3)
};

struct BoxOptions {
  Vec3 size = Vec3::Ones();  // edge lengths along x, y, z, each > 0
  Vec3 center = Vec3::Zero();
  int resolution = 1;  // subdivisions of each edge (>= 1)
};

struct PlaneOptions {
  double size = 2.0;  // edge length of the square, > 0
  Vec3 center = Vec3::Zero();
  Vec3 normal = Vec3::UnitY();  // non-zero; the square faces this way
  int resolution = 1;           // subdivisions of each edge (>= 1)
};

// Each throws InputError naming the option when it is out of range or not finite.
TriangleMesh sphere(const SphereOptions& options);
TriangleMesh torus(const TorusOptions& options);
TriangleMesh cylinder(const CylinderOptions& options);
// A cylinder with hemispherical caps; height >= 2 * radius.
TriangleMesh capsule(const CylinderOptions& options);
TriangleMesh box(const BoxOptions& options);
TriangleMesh plane(const PlaneOptions& options);

// The exact triangle count each primitive above makes, from its resolution alone, without
// building it; throws InputError as the primitive does when the resolution is out of range.
std::size_t sphereTriangleCount(const SphereOptions& options);
std::size_t torusTriangleCount(const TorusOptions& options);
std::size_t cylinderTriangleCount(const CylinderOptions& options);
std::size_t capsuleTriangleCount(const CylinderOptions& options);
std::size_t boxTriangleCount(const BoxOptions& options);
std::size_t planeTriangleCount(const PlaneOptions& options);

}  // namespace skein::mesh
