#pragma once
// Per-vertex ambient occlusion, Skippy's depth cue (skippy.txt, Sec. 7): the cosine-weighted
// share of a point's normal hemisphere from which no geometry is seen within a distance. Computed
// on the CPU with Embree rays in fixed (quasi-random, per-point rotated) directions, so the same
// scene always gives the same values; the renderer computes it when the scene meshes change.

#include "skein/mesh/triangle_mesh.h"
#include "skein/scene/ray_scene.h"
#include "skein/types.h"

#include <vector>

namespace skein::scene {

struct AmbientOcclusionOptions {
  int rays = 32;             // directions per point over the normal's hemisphere, >= 1
  double maxDistance = 0.0;  // world units a ray looks for geometry; 0 = 0.3 x the bbox diagonal
  double offset = 0.0;       // rays start this far above the surface; 0 = 1e-4 x bbox diagonal
  // The points' bounding-box diagonal the 0 defaults scale with (0 = of the points themselves).
  double sceneSize = 0.0;
};

// The open share in [0, 1] (1 = nothing in the way, 0 = enclosed) at each point, looking over
// the hemisphere of its unit normal into `occluders`. A zero normal gives 1. Runs on every core;
// the result does not depend on how many. Throws InputError when points and normals differ in
// length, or rays < 1, or a distance option is negative or not finite.
std::vector<float> ambientOcclusion(const std::vector<Vec3>& points,
                                    const std::vector<Vec3>& normals, const RayScene& occluders,
                                    const AmbientOcclusionOptions& options = {});

// Area-weighted vertex normals of a mesh (counter-clockwise faces face out), unit length, zero
// for a vertex in no non-degenerate triangle.
std::vector<Vec3> vertexNormals(const mesh::TriangleMesh& mesh);

// The ambient occlusion of every vertex of each validated mesh, occluded by all of them (one ray
// scene); the 0 defaults scale with the bounding box of all the meshes. Result[i] is meshes[i]'s.
std::vector<std::vector<float>> sceneAmbientOcclusion(
    const std::vector<const mesh::TriangleMesh*>& meshes,
    const AmbientOcclusionOptions& options = {});

// The ambient occlusion of every vertex of a validated mesh, occluded by the mesh itself.
std::vector<float> meshAmbientOcclusion(const mesh::TriangleMesh& mesh,
                                        const AmbientOcclusionOptions& options = {});

}  // namespace skein::scene
