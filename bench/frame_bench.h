#pragma once
// Frame time of the app's renderer on a benchmark mesh, headless at the app's window size
// (1600 x 1000, its multisampling): a full frame, a frame while a stroke is drawn over a still
// view (the kept scene and the overlay), and a frame while the view tumbles (stand-ins).

#include "skein/mesh/triangle_mesh.h"

#include <memory>
#include <string>

namespace skein::bench {

// Registers Frame/Full/<label>, Frame/Drawing/<label> and Frame/Tumbling/<label> for a scene of
// `mesh` alone. Each frame ends with the read-back of its pixels (as a swap waits for them).
void registerFrameBenchmarks(const std::string& label,
                             std::shared_ptr<const mesh::TriangleMesh> mesh);

}  // namespace skein::bench
