#pragma once
// The pen's pressure by the X server's time: what a tablet's raw events said (XInput 2 raw
// events carry the device's valuators, the core events GLFW reads do not), for the core event of
// the same time. The same hardware event gives both, stamped with the same server time; a core
// event with no raw sample of its time comes from a device without pressure (a mouse): 1.

#include <algorithm>
#include <cstddef>
#include <deque>

namespace skein::app {

class PressureTrack {
 public:
  // Records the pressure in [0, 1] (clamped) at server time `serverMs`; times never decrease
  // (an older one is ignored). Keeps the last `capacity` samples.
  void add(double serverMs, double pressure) {
    if (!samples_.empty() && serverMs < samples_.back().serverMs) {
      return;
    }
    samples_.push_back({serverMs, std::clamp(pressure, 0.0, 1.0)});
    while (samples_.size() > kCapacity) {
      samples_.pop_front();
    }
  }
  // The pressure of the raw sample at `serverMs` (the last of that time), or 1 when none is.
  double at(double serverMs) const {
    for (auto it = samples_.rbegin(); it != samples_.rend(); ++it) {
      if (it->serverMs == serverMs) {
        return it->pressure;
      }
      if (it->serverMs < serverMs) {
        break;
      }
    }
    return 1.0;
  }
  std::size_t size() const { return samples_.size(); }

 private:
  struct Sample {
    double serverMs = 0.0;
    double pressure = 1.0;
  };
  static constexpr std::size_t kCapacity = 4096;  // about 20 s of a 200 Hz pen
  std::deque<Sample> samples_;
};

}  // namespace skein::app
