#pragma once
// The volume a surface sandwiches with the geometry below it (SecondSkin section 4.1.2): the
// surface on top, its footprint on the base geometry at the bottom, and side surfaces joining
// the surface's boundary to the footprint's. Also, for a structured (Coons) grid, the same solid
// as hexahedra: the grid swept through the thickness.

#include "skein/document/document.h"
#include "skein/mesh/mesh_topology.h"
#include "skein/mesh/triangle_mesh.h"
#include "skein/types.h"

#include <cstddef>
#include <functional>

namespace skein::scene {
class RayScene;
}

namespace skein::tools::solid {

// Where a world point lands on the base geometry (a closest point), world space.
using Footprint = std::function<Vec3(const Vec3&)>;

// The footprint on `base` (which must outlive it): each point's closest point on the scene, NaN
// where the scene has none.
Footprint footprintOn(const scene::RayScene& base);

struct SweptVolumeOptions {
  int layers = 4;  // segments through the thickness, on the sides and in the hexahedra (>= 1)
};

// A swept volume: its boundary triangles (oriented outward when topology says solidOutward), the
// hexahedra (only for a structured surface grid), and the checked topology of the boundary.
struct SweptVolume {
  mesh::TriangleMesh boundary;
  document::HexMesh hex;
  mesh::MeshTopology topology;
  // Columns that run to the other side of the surface than the rest (the column's direction
  // against the surface's vertex normal; columns up to 1e-3 of the longest are not counted): a
  // surface that dips into the base geometry, or one folded over the extrusion path. The boundary
  // then passes through itself even when its topology is closed.
  std::size_t invertedColumns = 0;

  // A solid: closed, manifold, oriented outward, and not folded over itself.
  bool solid() const { return topology.solidOutward() && invertedColumns == 0; }
};

// The volume between `top` (its vertices welded where they coincide exactly, as at the collapsed
// side of a 3-sided Coons patch) and its footprint: every vertex is joined to footprint(vertex)
// by a straight column of options.layers segments; the bottom is the top's triangles on the
// footprints, the sides the columns under the top's boundary edges. All triangles are flipped
// when the signed volume comes out negative. Hexahedra are made when top.grid is structured, in
// VTK_HEXAHEDRON order with the bottom face towards the footprint. Throws InputError for a
// surface without triangles, layers < 1, or a non-finite footprint.
SweptVolume sweptVolume(const document::Surface& top, const Footprint& footprint,
                        const SweptVolumeOptions& options);

// The volume `surface` sweeps when it is translated along `path` (SecondSkin's extrusion along a
// normal curve): level l (0 .. options.layers) is the surface moved by path(s_l) - path(0), s_l
// at equal arc length; the boundary is the surface (level 0), its last copy, and the walls its
// boundary edges sweep; flipped and checked as sweptVolume, with hexahedra for a structured grid
// (the bottom face at the surface). Throws InputError for a surface without triangles, layers <
// 1, or a path of fewer than 2 points or of zero length.
SweptVolume extrudedVolume(const document::Surface& surface, const Polyline3& path,
                           const SweptVolumeOptions& options);

}  // namespace skein::tools::solid
