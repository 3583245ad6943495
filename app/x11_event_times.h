#pragma once
// When and where each pointer event happened, as the X server says. GLFW's callbacks run when a
// frame polls, and pass a motion's position but no time, a button's neither; the app used to ask
// where the pointer is now and stamp the frame's time, so a slow frame bent every stroke. This
// reads the window's queued pointer events from GLFW's own connection just before GLFW takes
// them (leaving them in its queue), so that each callback can be given its event's position and
// the server's time of it, and the pen's pressure and tilt: a thread of its own, on a connection
// of its own, reads XInput 2's raw events (which carry a tablet's valuators and leave every
// other client's events alone) into a PenTrack. Xlib stays in x11_event_times.cpp.

#include <deque>
#include <memory>
#include <optional>
#include <string>

struct GLFWwindow;

namespace skein::app {

// One pointer event of the window: window coordinates, and the server's time on glfwGetTime()'s
// clock in milliseconds.
struct PointerEventTime {
  enum class Kind { Motion, Press, Release, Wheel };
  Kind kind = Kind::Motion;
  int button = 0;  // Press/Release: 1 left, 2 middle, 3 right; Wheel: 4 up, 5 down, 6, 7
  double x = 0.0;
  double y = 0.0;
  double timeMs = 0.0;
  double pressure = 1.0;  // [0, 1]: the pen's, from XInput 2's raw events; 1 for a mouse
  double tiltX = 0.0;     // [-1, 1] of the device's range, towards +x (right); 0 for a mouse
  double tiltY = 0.0;     // the same towards +y (down)
};

class X11EventTimes {
 public:
  // For `window` (which must outlive this); nullptr when the window system is not X11, with the
  // reason in *why.
  static std::unique_ptr<X11EventTimes> open(GLFWwindow* window, std::string* why);
  ~X11EventTimes();
  X11EventTimes(const X11EventTimes&) = delete;
  X11EventTimes& operator=(const X11EventTimes&) = delete;

  // Records the window's pointer events that GLFW's connection holds (reading what the server
  // has sent), without taking them: call it right before glfwPollEvents().
  void scan();
  // The recorded event that GLFW reports next as `kind` (and `button`, for presses, releases and
  // the wheel) at (x, y), for a motion, or anywhere for the others: the first of that kind in the
  // queue, after dropping the older ones GLFW did not report (it skips a motion to where the
  // cursor already is). nullopt when none was recorded (it came after the scan).
  std::optional<PointerEventTime> next(PointerEventTime::Kind kind, int button, double x = 0.0,
                                       double y = 0.0);
  // Where the pressure comes from, or why there is none ("XInput 2.2 raw events", ...).
  const std::string& pressureSource() const;

  struct Impl;

 private:
  explicit X11EventTimes(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace skein::app
