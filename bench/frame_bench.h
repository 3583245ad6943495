#pragma once
// Frame time of the app's renderer on a benchmark mesh, headless at the app's window size
// (1600 x 1000, its multisampling): a full frame, a frame while a stroke is drawn over a still
// view (the kept scene and the overlay), a frame while the view tumbles (stand-ins), and the
// latency from a pointer sample to the frame that draws it.

#include "skein/mesh/triangle_mesh.h"
#include "skein/session/scene_spec.h"

#include <memory>
#include <string>

namespace skein::bench {

// Registers Frame/Full/<label>, Frame/Drawing/<label> and Frame/Tumbling/<label> for a scene of
// `mesh` alone. Each frame ends with the read-back of its pixels (as a swap waits for them).
void registerFrameBenchmarks(const std::string& label,
                             std::shared_ptr<const mesh::TriangleMesh> mesh);

// Registers Frame/InkLatency/<tool>/<label>: input-to-ink latency as the app has it, headless at
// the app's size. A thread delivers a 1 s stroke's samples across the mesh at 125 Hz, each
// stamped as it arrives; frames run back to back on this thread, each taking the samples
// queued since the last, extending the tool's live stroke (its preview) and drawing the kept
// scene with the stroke and preview over it. A sample's latency runs from its arrival to the end
// of the frame that first draws it (the read-back of its pixels). `tool` is "auto" (the app's
// default) or "shell" (on a layer over the mesh, its fields built first). Counters: the median and
// p95 latency and frame time, ms. `mesh` is the scene's only mesh, as a scene names it.
void registerInkLatencyBenchmark(const std::string& label, const session::MeshSpec& mesh,
                                 const std::string& tool);

}  // namespace skein::bench
