#pragma once
// One engine's representative edit for the ratio gate (ratio_gate.h): a scene, the events that
// set it up, and the event whose apply() is timed (a stroke, or an engine command).

#include "skein/session/event.h"
#include "skein/session/session.h"

#include <functional>
#include <string>
#include <vector>

namespace skein::bench {

struct GateCase {
  std::string name;  // "<engine>/<what>", the key in bench/baseline.json
  session::SceneSpec scene;
  std::vector<session::Event> setUp;  // applied once, in order, before the timed event
  session::Event timed;               // applied and undone (the undo untimed) each repetition
};

// The cases of the tools benchmarked in tool_benchmarks.cpp: plane, ink, gestures (auto),
// methods3d (a symmetric pair, an extrusion) and solid (a patch).
std::vector<GateCase> toolGateCases();
// SecondSkin's shell tool over the 100K sphere of shell_bench.cpp: a tangent plane stroke and a
// shell projection.
std::vector<GateCase> shellGateCases();
// Skippy's skip tool: a wrapping stroke of 200 points around the built-in torus.
std::vector<GateCase> skippyGateCases();

}  // namespace skein::bench
