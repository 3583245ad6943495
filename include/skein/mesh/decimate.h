#pragma once
// Deterministic quadric-error edge-collapse decimation to a target triangle count
// (meshoptimizer's meshopt_simplify: Garland-Heckbert quadrics, collapses that keep the mesh's
// topology and do not flip triangles). Used to make the benchmark's ~Lucy and ~Medusa scenes.

#include "skein/mesh/triangle_mesh.h"

#include <cstddef>

namespace skein::mesh {

struct DecimateOptions {
  std::size_t targetTriangles = 0;  // required, >= 4: stop at or below this many triangles
  double maxError = 1.0;    // largest collapse error, relative to the mesh's extent; 1 = no limit
  bool lockBorder = false;  // true: vertices on open borders never move
};

// What decimate() reached.
struct DecimateResult {
  TriangleMesh mesh;   // the decimated mesh, unreferenced vertices dropped, order kept
  double error = 0.0;  // the largest collapse error, in the input's world units
};

// Decimates a validated mesh (vertices shared between its triangles, i.e. welded) to at most
// targetTriangles triangles; the same input gives the same output bit for bit. A mesh already
// at or below the target comes back unchanged. It can stop above the target when maxError or
// the mesh's topology allows no further collapse. Throws InputError when targetTriangles < 4
// or maxError is not finite and positive, or the mesh fails validate().
DecimateResult decimate(const TriangleMesh& mesh, const DecimateOptions& options);

}  // namespace skein::mesh
