#pragma once
// Every engine's stroke on a benchmark mesh once its fields exist: the ratio gate's edits
// (gate_case.h: plane, ink, gestures, methods3d, solid, shell, skip) with the gate's mesh
// replaced by the benchmark mesh, scaled into the same box, so that the same strokes pass over
// and around it. Each edit is applied once untimed (building the mesh's ray scene, distance
// fields and the view's contours, as the app's background work does after opening), then applied
// and undone `repetitions` times; its per-stroke median and p95 are compared with the issue's
// target (p95 <= 5 ms up to the 871K dragon).

#include "skein/session/scene_spec.h"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace skein::bench {

// The target for a stroke's p95 once fields exist (issue 24), ms.
constexpr double kEngineStrokeP95TargetMs = 5.0;

// One edit's figures on one mesh.
struct EngineStrokeResult {
  std::string caseName;  // the gate case's name, "<engine>/<what>"
  std::string mesh;      // the mesh's label ("870K")
  double firstMs = 0.0;  // the untimed first apply (builds the mesh's derived data)
  double medianMs = 0.0;
  double p95Ms = 0.0;
  std::map<std::string, double> stageMedianMs;  // the tool's stages
  std::string error;                            // what went wrong, when the edit failed
};

// Runs every gate case whose name starts with `only` on `mesh` (as a scene names it: an absolute
// path, or a builtin), labelled `label`, each edit `repetitions` times (>= 1).
std::vector<EngineStrokeResult> runEngineStrokes(const std::string& label,
                                                 const session::MeshSpec& mesh,
                                                 std::size_t repetitions,
                                                 const std::string& only = "");

// Prints the results as a table and says which miss the target; true when none does (or failed).
bool reportEngineStrokes(const std::vector<EngineStrokeResult>& results);

}  // namespace skein::bench
