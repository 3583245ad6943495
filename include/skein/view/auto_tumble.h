#pragma once
// Auto-tumble (ILoveSketch, "Auto-Tumble"): once a sketch surface is chosen, the camera turns
// about its target along the gradient of increasing sketchability until it exceeds a threshold.
// The path is computed here, deterministic, for the tool to record as camera events.

#include "skein/view/camera.h"

#include <functional>
#include <vector>

namespace skein::view {

struct AutoTumbleOptions {
  double targetSketchability = 0.8;  // stop once sketchability exceeds this (paper: 0.8)
  double stepDeg = 3.0;              // turn per camera of the path, degrees
  double probeDeg = 0.5;             // central-difference step of the gradient, degrees
  int maxSteps = 120;                // at most this many cameras (360 degrees at 3 per step)
  double minGain = 1e-9;             // a step must raise sketchability by more than this
};

struct AutoTumblePath {
  std::vector<Camera> cameras;  // the path after the start, in order (empty: start is good)
  double startSketchability = 0;
  double finalSketchability = 0;  // at the last camera (the start when the path is empty)
  bool reached = false;           // finalSketchability > targetSketchability
};

// The camera turned rigidly (eye and up) about its target by angleDeg about the unit world axis.
Camera tumbleAboutTarget(const Camera& camera, const Vec3& axis, double angleDeg);

// Follows the gradient of sketchability(camera) over turns about the camera's own up and right
// axes through its target, one stepDeg turn per camera, until sketchability exceeds the target,
// a step gains nothing (a local maximum), or maxSteps. Where the central-difference gradient
// vanishes (e.g. a surface seen exactly edge-on) the best of the four probe turns is taken.
// Throws InputError for an invalid camera, non-positive steps, or a sketchability that is not a
// finite number.
AutoTumblePath autoTumble(const Camera& start,
                          const std::function<double(const Camera&)>& sketchability,
                          const AutoTumbleOptions& options = {});

}  // namespace skein::view
