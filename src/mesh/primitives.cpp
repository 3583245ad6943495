#include "skein/mesh/primitives.h"

#include "skein/error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

namespace skein::mesh {
namespace {

constexpr double kPi = std::numbers::pi;

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(std::string(name) + ": expected a positive finite number, found " +
                     std::to_string(value));
  }
}

// Resolutions are bounded so that no primitive exceeds about 17 million triangles: `maximum` is
// 4096 for meshes that grow as resolution^2 / 2 and 1024 for those that grow as 12 resolution^2.
void requireResolution(int value, int minimum, int maximum = 4096) {
  if (value < minimum || value > maximum) {
    throw InputError("resolution: expected an integer in [" + std::to_string(minimum) + ", " +
                     std::to_string(maximum) + "], found " + std::to_string(value));
  }
}

void requireFinite(const Vec3& v, const char* name) {
  if (!allFinite(v)) {
    throw InputError(std::string(name) + ": expected 3 finite numbers, found NaN or infinity");
  }
}

Vec3 unitAxis(const Vec3& axis, const char* name) {
  requireFinite(axis, name);
  if (axis.norm() < 1e-12) {
    throw InputError(std::string(name) + ": expected a non-zero vector, found [0, 0, 0]");
  }
  return axis.normalized();
}

// Two unit vectors (u, v) with u x v = axis.
std::pair<Vec3, Vec3> frameAround(const Vec3& axis) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = helper.cross(axis).normalized().cross(axis).normalized() * -1.0;
  const Vec3 v = axis.cross(u);
  return {u, v};
}

// A point of a profile in the (radius, height) half plane.
struct ProfilePoint {
  double r;
  double z;
};

// Revolves a profile (ordered from -axis to +axis, or a closed loop) around the axis through
// center, with `segments` around. Points with r == 0 become single pole vertices.
TriangleMesh revolve(const std::vector<ProfilePoint>& profile, bool closedProfile, int segments,
                     const Vec3& center, const Vec3& axis) {
  const auto [u, v] = frameAround(axis);
  TriangleMesh mesh;
  std::vector<std::vector<int>> ring(profile.size());
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const ProfilePoint& p = profile[i];
    if (p.r == 0.0) {
      ring[i].assign(segments, static_cast<int>(mesh.vertices.size()));
      mesh.vertices.emplace_back(center + p.z * axis);
      continue;
    }
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * kPi * j / segments;
      ring[i].push_back(static_cast<int>(mesh.vertices.size()));
      mesh.vertices.emplace_back(center + p.r * (std::cos(phi) * u + std::sin(phi) * v) +
                                 p.z * axis);
    }
  }
  const std::size_t rows = closedProfile ? profile.size() : profile.size() - 1;
  auto addTriangle = [&mesh](int a, int b, int c) {
    if (a != b && b != c && a != c) {
      mesh.triangles.emplace_back(a, b, c);
    }
  };
  for (std::size_t i = 0; i < rows; ++i) {
    const auto& lo = ring[i];
    const auto& hi = ring[(i + 1) % profile.size()];
    for (int j = 0; j < segments; ++j) {
      const int jn = (j + 1) % segments;
      addTriangle(lo[j], lo[jn], hi[jn]);
      addTriangle(lo[j], hi[jn], hi[j]);
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh sphere(const SphereOptions& o) {
  requirePositive(o.radius, "radius");
  requireFinite(o.center, "center");
  requireResolution(o.resolution, 3);
  const int rings = std::max(2, o.resolution / 2);
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= rings; ++i) {
    const double theta = -0.5 * kPi + kPi * i / rings;
    profile.push_back(
        {i == 0 || i == rings ? 0.0 : o.radius * std::cos(theta), o.radius * std::sin(theta)});
  }
  return revolve(profile, false, o.resolution, o.center, Vec3::UnitY());
}

TriangleMesh torus(const TorusOptions& o) {
  requirePositive(o.majorRadius, "major_radius");
  requirePositive(o.minorRadius, "minor_radius");
  if (o.minorRadius >= o.majorRadius) {
    throw InputError("minor_radius: expected less than major_radius (" +
                     std::to_string(o.majorRadius) + "), found " + std::to_string(o.minorRadius));
  }
  requireFinite(o.center, "center");
  requireResolution(o.resolution, 3);
  const Vec3 axis = unitAxis(o.axis, "axis");
  const int tube = std::max(3, o.resolution / 2);
  std::vector<ProfilePoint> profile;
  for (int i = 0; i < tube; ++i) {
    const double theta = 2.0 * kPi * i / tube;
    profile.push_back(
        {o.majorRadius + o.minorRadius * std::cos(theta), o.minorRadius * std::sin(theta)});
  }
  return revolve(profile, true, o.resolution, o.center, axis);
}

TriangleMesh cylinder(const CylinderOptions& o) {
  requirePositive(o.radius, "radius");
  requirePositive(o.height, "height");
  requireFinite(o.center, "center");
  requireResolution(o.resolution, 3);
  const Vec3 axis = unitAxis(o.axis, "axis");
  const double h = 0.5 * o.height;
  const std::vector<ProfilePoint> profile = {{0.0, -h}, {o.radius, -h}, {o.radius, h}, {0.0, h}};
  return revolve(profile, false, o.resolution, o.center, axis);
}

TriangleMesh capsule(const CylinderOptions& o) {
  requirePositive(o.radius, "radius");
  requirePositive(o.height, "height");
  if (o.height < 2.0 * o.radius) {
    throw InputError("height: expected at least 2 * radius (" + std::to_string(2.0 * o.radius) +
                     ") for a capsule, found " + std::to_string(o.height));
  }
  requireFinite(o.center, "center");
  requireResolution(o.resolution, 3);
  const Vec3 axis = unitAxis(o.axis, "axis");
  const double half = 0.5 * o.height - o.radius;  // half length of the straight part
  const int capRings = std::max(2, o.resolution / 4);
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= capRings; ++i) {  // bottom cap, pole to equator
    const double theta = -0.5 * kPi + 0.5 * kPi * i / capRings;
    profile.push_back(
        {i == 0 ? 0.0 : o.radius * std::cos(theta), -half + o.radius * std::sin(theta)});
  }
  for (int i = 0; i <= capRings; ++i) {  // top cap, equator to pole
    const double theta = 0.5 * kPi * i / capRings;
    profile.push_back(
        {i == capRings ? 0.0 : o.radius * std::cos(theta), half + o.radius * std::sin(theta)});
  }
  return revolve(profile, false, o.resolution, o.center, axis);
}

TriangleMesh box(const BoxOptions& o) {
  for (int k = 0; k < 3; ++k) {
    requirePositive(o.size[k], "size");
  }
  requireFinite(o.center, "center");
  requireResolution(o.resolution, 1, 1024);
  const int n = o.resolution;
  TriangleMesh mesh;
  // Vertices live on an integer lattice [0, n]^3 so faces share their edge vertices exactly.
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](const std::array<int, 3>& lattice) {
    auto [it, inserted] = index.try_emplace(lattice, static_cast<int>(mesh.vertices.size()));
    if (inserted) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        p[k] = o.center[k] + o.size[k] * (static_cast<double>(lattice[k]) / n - 0.5);
      }
      mesh.vertices.push_back(p);
    }
    return it->second;
  };
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3;
    const int b = (k + 2) % 3;  // e_a x e_b = e_k
    for (const int side : {0, n}) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          std::array<int, 3> c00{};
          c00[k] = side;
          c00[a] = i;
          c00[b] = j;
          std::array<int, 3> c10 = c00;
          c10[a] += 1;
          std::array<int, 3> c11 = c10;
          c11[b] += 1;
          std::array<int, 3> c01 = c00;
          c01[b] += 1;
          const int v00 = vertex(c00);
          const int v10 = vertex(c10);
          const int v11 = vertex(c11);
          const int v01 = vertex(c01);
          if (side == n) {  // faces +e_k: counter-clockwise seen from outside
            mesh.triangles.emplace_back(v00, v10, v11);
            mesh.triangles.emplace_back(v00, v11, v01);
          } else {
            mesh.triangles.emplace_back(v00, v11, v10);
            mesh.triangles.emplace_back(v00, v01, v11);
          }
        }
      }
    }
  }
  return mesh;
}

TriangleMesh plane(const PlaneOptions& o) {
  requirePositive(o.size, "size");
  requireFinite(o.center, "center");
  requireResolution(o.resolution, 1, 2048);
  const Vec3 normal = unitAxis(o.normal, "normal");
  const auto [u, v] = frameAround(normal);
  const int n = o.resolution;
  TriangleMesh mesh;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      mesh.vertices.emplace_back(o.center + o.size * ((static_cast<double>(i) / n - 0.5) * u +
                                                      (static_cast<double>(j) / n - 0.5) * v));
    }
  }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.triangles.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      mesh.triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  return mesh;
}

// The counts follow revolve(): each row of the profile between two rings gives 2 triangles per
// segment, and a row that ends at a pole gives 1 (its other triangle would be degenerate).

std::size_t sphereTriangleCount(const SphereOptions& o) {
  requireResolution(o.resolution, 3);
  const auto segments = static_cast<std::size_t>(o.resolution);
  const auto rings = static_cast<std::size_t>(std::max(2, o.resolution / 2));
  return 2 * segments * (rings - 2) + 2 * segments;  // rings rows, two of them at poles
}

std::size_t torusTriangleCount(const TorusOptions& o) {
  requireResolution(o.resolution, 3);
  const auto segments = static_cast<std::size_t>(o.resolution);
  return 2 * segments * static_cast<std::size_t>(std::max(3, o.resolution / 2));
}

std::size_t cylinderTriangleCount(const CylinderOptions& o) {
  requireResolution(o.resolution, 3);
  return 4 * static_cast<std::size_t>(o.resolution);  // two caps (1 each) and the side (2)
}

std::size_t capsuleTriangleCount(const CylinderOptions& o) {
  requireResolution(o.resolution, 3);
  const auto capRings = static_cast<std::size_t>(std::max(2, o.resolution / 4));
  return 4 * static_cast<std::size_t>(o.resolution) * capRings;  // 2 capRings + 1 rows, 2 poles
}

std::size_t boxTriangleCount(const BoxOptions& o) {
  requireResolution(o.resolution, 1, 1024);
  const auto n = static_cast<std::size_t>(o.resolution);
  return 12 * n * n;
}

std::size_t planeTriangleCount(const PlaneOptions& o) {
  requireResolution(o.resolution, 1, 2048);
  const auto n = static_cast<std::size_t>(o.resolution);
  return 2 * n * n;
}

}  // namespace skein::mesh
