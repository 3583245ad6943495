#pragma once
// Occluding contours (silhouettes) of a triangle mesh seen from a camera: the edges where the
// surface turns from facing the eye to facing away, and the mesh's open boundary edges, chained
// into polylines. Visibility is not decided here; callers that need it cast rays.

#include "skein/mesh/triangle_mesh.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <vector>

namespace skein::scene {

// The contour polylines of `mesh` (world space) for `camera`, perspective or orthographic. Each
// polyline follows mesh edges; a closed loop repeats its first point at the end. Deterministic:
// the same mesh and camera give the same polylines in the same order.
std::vector<Polyline3> occludingContours(const mesh::TriangleMesh& mesh,
                                         const view::Camera& camera);

}  // namespace skein::scene
