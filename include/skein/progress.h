#pragma once
// How far a long computation on another thread has got, and a request to stop it: shared between
// the thread doing the work (set(), cancelled()) and the threads watching it (fraction(),
// cancel()). Every member is safe to call from any thread at any time.

#include "skein/error.h"

#include <atomic>

namespace skein {

class Progress {
 public:
  // Records that `fraction` of the work (in [0, 1], clamped) is done; a value below the last one
  // is ignored, so fraction() never goes back.
  void set(double fraction);
  // The fraction done so far, in [0, 1].
  double fraction() const { return fraction_.load(std::memory_order_relaxed); }
  // Asks the computation to stop at its next check; it then throws Cancelled.
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<double> fraction_{0.0};
  std::atomic<bool> cancelled_{false};
};

// A stretch [from, to] of a Progress that one part of a longer computation reports into: its
// fraction f in [0, 1] sets from + f (to - from). No progress: nothing is reported or cancelled.
struct ProgressSpan {
  Progress* progress = nullptr;
  double from = 0.0;
  double to = 1.0;

  // Records that `fraction` of this part is done.
  void set(double fraction) const {
    if (progress != nullptr) {
      progress->set(from + fraction * (to - from));
    }
  }
  bool cancelled() const { return progress != nullptr && progress->cancelled(); }
  // The stretch [a, b] of this one (fractions of it).
  ProgressSpan part(double a, double b) const {
    return {progress, from + a * (to - from), from + b * (to - from)};
  }
};

// Thrown by a computation that stopped because its Progress was cancelled.
class Cancelled : public Error {
 public:
  using Error::Error;
};

}  // namespace skein
