#pragma once
// The pen's pressure and tilt by the X server's time: what a tablet's raw events said (XInput 2
// raw events carry the device's valuators, the core events GLFW reads do not), for the core event
// of the same time. The same hardware event gives both, stamped with the same server time; a core
// event with no raw sample of its time comes from a device without pressure (a mouse): pressure 1,
// no tilt.

#include <algorithm>
#include <cstddef>
#include <deque>

namespace skein::app {

// What the pen said at one time.
struct PenSample {
  double pressure = 1.0;  // [0, 1]; 1 for a mouse
  double tiltX = 0.0;     // [-1, 1] of the device's range, towards +x (right); 0 upright or none
  double tiltY = 0.0;     // the same towards +y (down)

  bool operator==(const PenSample&) const = default;
};

class PenTrack {
 public:
  // Records the pen's sample at server time `serverMs`, each value clamped to its range; times
  // never decrease (an older one is ignored). Keeps the last `kCapacity` samples.
  void add(double serverMs, const PenSample& sample) {
    if (!samples_.empty() && serverMs < samples_.back().serverMs) {
      return;
    }
    PenSample clamped{std::clamp(sample.pressure, 0.0, 1.0), std::clamp(sample.tiltX, -1.0, 1.0),
                      std::clamp(sample.tiltY, -1.0, 1.0)};
    samples_.push_back({serverMs, clamped});
    while (samples_.size() > kCapacity) {
      samples_.pop_front();
    }
  }
  // The raw sample at `serverMs` (the last of that time), or a mouse's (PenSample{}) when none is.
  PenSample at(double serverMs) const {
    for (auto it = samples_.rbegin(); it != samples_.rend(); ++it) {
      if (it->serverMs == serverMs) {
        return it->sample;
      }
      if (it->serverMs < serverMs) {
        break;
      }
    }
    return {};
  }
  std::size_t size() const { return samples_.size(); }

 private:
  struct Timed {
    double serverMs = 0.0;
    PenSample sample;
  };
  static constexpr std::size_t kCapacity = 4096;  // about 20 s of a 200 Hz pen
  std::deque<Timed> samples_;
};

}  // namespace skein::app
