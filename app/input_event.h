#pragma once
// Window-system-neutral input, as the app's GLFW callbacks and the synthetic input script
// produce it. Positions are viewport pixels (top-left origin, y down).

#include "skein/types.h"

namespace skein::app {

enum class MouseButton { Left, Right, Middle };

struct Modifiers {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
  bool space = false;  // the space bar held (the shell tool's planar reading)
};

struct InputEvent {
  enum class Kind { MouseDown, MouseUp, MouseMove, Scroll, Key };
  Kind kind = Kind::MouseMove;
  Vec2 position = Vec2::Zero();  // MouseDown/Up/Move
  MouseButton button = MouseButton::Left;
  double scroll = 0.0;  // Scroll: steps, positive = away from the user (zoom in)
  char key = 0;         // Key: a lower-case letter or digit
  Modifiers modifiers;
  double timeMs = 0.0;       // a monotonic clock in milliseconds
  double pressure = 1.0;     // MouseDown/Up/Move: the pen's, in [0, 1]; 1 for a mouse
  Vec2 tilt = Vec2::Zero();  // MouseDown/Up/Move: the pen's, in [-1, 1]; 0 for a mouse
};

}  // namespace skein::app
