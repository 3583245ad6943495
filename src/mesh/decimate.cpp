#include "skein/mesh/decimate.h"

#include "skein/error.h"

#include <meshoptimizer.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace skein::mesh {

DecimateResult decimate(const TriangleMesh& mesh, const DecimateOptions& options) {
  if (options.targetTriangles < 4) {
    throw InputError("decimate: expected a target of at least 4 triangles, found " +
                     std::to_string(options.targetTriangles));
  }
  if (!std::isfinite(options.maxError) || options.maxError <= 0.0) {
    throw InputError("decimate: expected a finite, positive maxError, found " +
                     std::to_string(options.maxError));
  }
  mesh.validate();
  if (mesh.triangles.size() <= options.targetTriangles) {
    return {mesh, 0.0};
  }
  if (mesh.vertices.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError("decimate: expected fewer than 2^32 vertices, found " +
                     std::to_string(mesh.vertices.size()));
  }

  // meshoptimizer works in float positions and 32-bit indices.
  std::vector<float> positions;
  positions.reserve(3 * mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) {
    positions.push_back(static_cast<float>(v.x()));
    positions.push_back(static_cast<float>(v.y()));
    positions.push_back(static_cast<float>(v.z()));
  }
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * mesh.triangles.size());
  for (const Vec3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      indices.push_back(static_cast<std::uint32_t>(t[k]));
    }
  }
  std::vector<std::uint32_t> out(indices.size());
  float relativeError = 0.0F;
  const unsigned int flags =
      options.lockBorder ? static_cast<unsigned int>(meshopt_SimplifyLockBorder) : 0U;
  const std::size_t count =
      meshopt_simplify(out.data(), indices.data(), indices.size(), positions.data(),
                       mesh.vertices.size(), 3 * sizeof(float), 3 * options.targetTriangles,
                       static_cast<float>(options.maxError), flags, &relativeError);
  out.resize(count);

  // Keep the surviving vertices in their original order, so the output is a plain function of
  // the input (and of meshoptimizer's deterministic collapse order).
  constexpr int kUnused = -1;
  std::vector<int> remap(mesh.vertices.size(), kUnused);
  for (const std::uint32_t i : out) {
    remap[i] = 0;
  }
  DecimateResult result;
  for (std::size_t i = 0; i < remap.size(); ++i) {
    if (remap[i] != kUnused) {
      remap[i] = static_cast<int>(result.mesh.vertices.size());
      result.mesh.vertices.push_back(mesh.vertices[i]);
    }
  }
  result.mesh.triangles.reserve(count / 3);
  for (std::size_t i = 0; i + 2 < out.size(); i += 3) {
    result.mesh.triangles.emplace_back(remap[out[i]], remap[out[i + 1]], remap[out[i + 2]]);
  }
  const float scale =
      meshopt_simplifyScale(positions.data(), mesh.vertices.size(), 3 * sizeof(float));
  result.error = static_cast<double>(relativeError) * static_cast<double>(scale);
  result.mesh.validate();
  return result;
}

}  // namespace skein::mesh
