#pragma once

#include "skein/types.h"

#include <string>
#include <vector>

namespace skein::document {

// One pen sample: position in viewport pixels (see view::Camera for the pixel convention),
// time in milliseconds from the stroke's start, pressure in [0, 1], and the pen's tilt towards
// +x and +y (right, down) as fractions in [-1, 1] of the device's range (0: upright, or a device
// that reports none, as a mouse).
struct StrokePoint {
  Vec2 position = Vec2::Zero();
  double timeMs = 0.0;
  double pressure = 1.0;
  Vec2 tilt = Vec2::Zero();

  bool operator==(const StrokePoint&) const = default;
};

// A 2D stroke as drawn, with the modifier keys held while drawing ("shift", "ctrl", "alt").
struct Stroke {
  std::vector<StrokePoint> points;
  std::vector<std::string> modifiers;

  bool operator==(const Stroke&) const = default;

  // Throws InputError when the stroke cannot be used: fewer than `minDistinct` distinct positions
  // (2 for a curve; 1 for a tool that reads taps), a NaN/infinite coordinate (naming the point),
  // time going backwards, pressure outside [0, 1], tilt outside [-1, 1].
  void validate(std::size_t minDistinct = 2) const;

  // The stroke's pixel positions with consecutive duplicates (closer than 1e-9 px) removed.
  std::vector<Vec2> distinctPositions() const;
  // The mean pressure of its samples, in [0, 1]; 1 for a stroke with none (a mouse gives 1).
  double meanPressure() const;
};

}  // namespace skein::document
