#pragma once
// Checks a triangle mesh is the boundary of a solid: closed, manifold, consistently oriented, and
// its signed volume (positive when the triangles face outward).

#include "skein/mesh/triangle_mesh.h"

#include <cstddef>

namespace skein::mesh {

// What meshTopology() found.
struct MeshTopology {
  std::size_t boundaryEdges = 0;        // undirected edges with one triangle
  std::size_t nonManifoldEdges = 0;     // undirected edges with three or more triangles
  std::size_t misorientedEdges = 0;     // edges two triangles both traverse in the same direction
  std::size_t nonManifoldVertices = 0;  // vertices whose triangles form more than one fan
  std::size_t degenerateTriangles = 0;  // a repeated vertex index
  double signedVolume = 0.0;            // sum of signed tetrahedra to the origin, world units^3

  // Closed, manifold and consistently oriented (no degenerate triangles either).
  bool closedManifoldOriented() const {
    return boundaryEdges == 0 && nonManifoldEdges == 0 && misorientedEdges == 0 &&
           nonManifoldVertices == 0 && degenerateTriangles == 0;
  }
  // closedManifoldOriented() with outward-facing triangles (positive volume).
  bool solidOutward() const { return closedManifoldOriented() && signedVolume > 0.0; }
};

// The topology of `mesh` (indices must be in range; TriangleMesh::validate checks that).
MeshTopology meshTopology(const TriangleMesh& mesh);

}  // namespace skein::mesh
