#include "skein/scene/ambient_occlusion.h"

#include "skein/error.h"
#include "skein/geometry/bounding_box.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

namespace skein::scene {
namespace {

constexpr double kGoldenAngle = 2.399963229728653;  // pi (3 - sqrt 5)
constexpr double kGoldenFraction = 0.6180339887498949;

// Unit vectors t, b completing n to a right-handed orthonormal frame (Duff et al. 2017).
void orthonormalFrame(const Vec3& n, Vec3& t, Vec3& b) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double c = n.x() * n.y() * a;
  t = Vec3(1.0 + sign * n.x() * n.x() * a, sign * c, -sign * n.x());
  b = Vec3(c, sign + n.y() * n.y() * a, -n.y());
}

void checkDistance(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw InputError(std::string("ambient occlusion: expected ") + name +
                     " finite and >= 0 (0 = default), found " + std::to_string(value));
  }
}

}  // namespace

std::vector<float> ambientOcclusion(const std::vector<Vec3>& points,
                                    const std::vector<Vec3>& normals, const RayScene& occluders,
                                    const AmbientOcclusionOptions& options) {
  if (points.size() != normals.size()) {
    throw InputError("ambient occlusion: expected a normal per point, found " +
                     std::to_string(points.size()) + " points and " +
                     std::to_string(normals.size()) + " normals");
  }
  if (options.rays < 1) {
    throw InputError("ambient occlusion: expected rays >= 1, found " +
                     std::to_string(options.rays));
  }
  checkDistance(options.maxDistance, "maxDistance");
  checkDistance(options.offset, "offset");
  checkDistance(options.sceneSize, "sceneSize");
  double size = options.sceneSize;
  if (size == 0.0) {
    geometry::BoundingBox box;
    for (const Vec3& p : points) {
      box.extend(p);
    }
    size = box.diagonal();
  }
  const double maxDistance = options.maxDistance > 0.0 ? options.maxDistance : 0.3 * size;
  const double offset = options.offset > 0.0 ? options.offset : 1e-4 * size;

  // Cosine-weighted directions in the normal's frame: a Fibonacci spiral on the unit disk lifted
  // to the hemisphere (Malley's method), so each ray stands for an equal share of the integral.
  const auto n = static_cast<std::size_t>(options.rays);
  std::vector<Vec3> local(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    const double r = std::sqrt(u);
    const double phi = kGoldenAngle * static_cast<double>(i);
    local[i] = Vec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u)));
  }

  std::vector<float> open(points.size(), 1.0F);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, points.size(), 256),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t v = range.begin(); v != range.end(); ++v) {
          const Vec3& normal = normals[v];
          if (normal.squaredNorm() < 0.25) {
            continue;  // no normal: nothing to look over
          }
          Vec3 t;
          Vec3 b;
          orthonormalFrame(normal, t, b);
          // A per-point rotation of the spiral (a fixed sequence), against banding.
          const double spin =
              2.0 * std::numbers::pi * std::fmod(kGoldenFraction * static_cast<double>(v), 1.0);
          const double cs = std::cos(spin);
          const double sn = std::sin(spin);
          const Vec3 origin = points[v] + offset * normal;
          std::size_t escaped = 0;
          for (const Vec3& d : local) {
            const double x = cs * d.x() - sn * d.y();
            const double y = sn * d.x() + cs * d.y();
            geometry::Ray ray{origin, (x * t + y * b + d.z() * normal).normalized()};
            if (!occluders.anyHit(ray, maxDistance)) {
              ++escaped;
            }
          }
          open[v] = static_cast<float>(static_cast<double>(escaped) / static_cast<double>(n));
        }
      });
  return open;
}

std::vector<Vec3> vertexNormals(const mesh::TriangleMesh& mesh) {
  std::vector<Vec3> normals(mesh.vertices.size(), Vec3::Zero());
  for (const Vec3i& tri : mesh.triangles) {
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3 areaNormal = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
    for (int k = 0; k < 3; ++k) {
      normals[tri[k]] += areaNormal;
    }
  }
  for (Vec3& normal : normals) {
    const double length = normal.norm();
    normal = length > 0.0 ? Vec3(normal / length) : Vec3::Zero();
  }
  return normals;
}

std::vector<std::vector<float>> sceneAmbientOcclusion(
    const std::vector<const mesh::TriangleMesh*>& meshes, const AmbientOcclusionOptions& options) {
  RayScene scene;
  geometry::BoundingBox box;
  for (const mesh::TriangleMesh* m : meshes) {
    if (m == nullptr) {
      throw InputError("ambient occlusion: expected a mesh, found none");
    }
    m->validate();
    // The ray scene keeps its own reference; the caller's mesh outlives this call.
    scene.add(std::shared_ptr<const mesh::TriangleMesh>(std::shared_ptr<void>(), m));
    box.extend(m->bounds());
  }
  AmbientOcclusionOptions o = options;
  if (o.sceneSize == 0.0) {
    o.sceneSize = box.diagonal();
  }
  std::vector<std::vector<float>> result;
  result.reserve(meshes.size());
  for (const mesh::TriangleMesh* m : meshes) {
    result.push_back(ambientOcclusion(m->vertices, vertexNormals(*m), scene, o));
  }
  return result;
}

std::vector<float> meshAmbientOcclusion(const mesh::TriangleMesh& mesh,
                                        const AmbientOcclusionOptions& options) {
  return sceneAmbientOcclusion({&mesh}, options).front();
}

}  // namespace skein::scene
