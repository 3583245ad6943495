#pragma once
// Merging exactly coincident vertices of a triangle mesh: a 3-sided Coons patch's collapsed
// side, an envelope band's seam row (its last grid row repeats its first).

#include "skein/types.h"

#include <vector>

namespace skein::mesh {

// A triangle mesh with its exactly coincident vertices merged.
struct WeldedMesh {
  std::vector<Vec3> vertices;    // the distinct points, in the order of their first vertex
  std::vector<int> weldOf;       // per input vertex: its index in `vertices`
  std::vector<Vec3i> triangles;  // the input triangles on `vertices`, without those that collapse
};

// Merges vertices with bit-for-bit equal coordinates (+0 and -0 equal) and drops the triangles
// that then repeat a vertex. Indices must be in range of `vertices`.
WeldedMesh weldCoincident(const std::vector<Vec3>& vertices, const std::vector<Vec3i>& triangles);

}  // namespace skein::mesh
