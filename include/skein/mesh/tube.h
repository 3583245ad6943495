#pragma once
// A tube of constant radius around a polyline (a swept circle with parallel-transport frames, so
// it does not twist), closed and outward-facing: open polylines get flat end caps, closed ones
// wrap. Skippy turns curves into such tubes for later strokes to wrap around.

#include "skein/mesh/triangle_mesh.h"
#include "skein/types.h"

namespace skein::mesh {

struct TubeOptions {
  double radius = 0.05;  // world units, > 0
  int sides = 12;        // segments around the tube (>= 3)
  bool closed = false;   // the polyline is a loop (its last point joins its first)
};

// The tube around `centerline`. Consecutive duplicate points are passed over. Throws InputError
// for fewer than 2 distinct finite points, a radius that is not finite and positive, or sides < 3.
TriangleMesh tube(const Polyline3& centerline, const TubeOptions& options);

}  // namespace skein::mesh
