// The one translation unit that includes Xlib (its macros, None, Bool, Status, ..., stay here).
#include "x11_event_times.h"

#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3.h>
#include <GLFW/glfw3native.h>
#include <X11/Xlib.h>

#include <algorithm>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

namespace skein::app {

struct X11EventTimes::Impl {
  Display* display = nullptr;
  Window window = 0;
  std::deque<PointerEventTime> queue;
  // Server time (ms) to glfwGetTime() ms: the smallest (time seen - server time) so far, the
  // delivery delay's floor. Differences between events are the server's, exactly: the events of
  // one scan share one offset.
  double offsetMs = std::numeric_limits<double>::infinity();
  double lastMs = -std::numeric_limits<double>::infinity();
  std::vector<std::pair<PointerEventTime, double>> found;  // this scan's new events, server ms
  // The last event recorded, by its serial, time and position: a scan records each event once
  // (GLFW normally takes them all between two scans; any it left are at the queue's front).
  struct Seen {
    unsigned long serial = 0;
    Time time = 0;
    int type = 0;
    int x = 0;
    int y = 0;
    bool operator==(const Seen&) const = default;
  };
  std::deque<Seen> seen;  // the events recorded by the last scan, oldest first
  std::deque<Seen> scanning;
  double scanMs = 0.0;

  void record(const XEvent& e) {
    PointerEventTime t;
    Seen s;
    s.serial = e.xany.serial;
    s.type = e.type;
    if (e.type == MotionNotify) {
      t.kind = PointerEventTime::Kind::Motion;
      t.x = e.xmotion.x;
      t.y = e.xmotion.y;
      s.time = e.xmotion.time;
    } else {
      const XButtonEvent& b = e.xbutton;
      if (b.button >= 4 && b.button <= 7) {
        if (e.type == ButtonRelease) {
          return;  // the wheel: GLFW reports the press alone
        }
        t.kind = PointerEventTime::Kind::Wheel;
      } else {
        t.kind =
            e.type == ButtonPress ? PointerEventTime::Kind::Press : PointerEventTime::Kind::Release;
      }
      t.button = static_cast<int>(b.button);
      t.x = b.x;
      t.y = b.y;
      s.time = b.time;
    }
    s.x = static_cast<int>(t.x);
    s.y = static_cast<int>(t.y);
    scanning.push_back(s);
    if (std::find(seen.begin(), seen.end(), s) != seen.end()) {
      return;  // recorded by the last scan, not yet taken by GLFW
    }
    found.emplace_back(t, static_cast<double>(s.time));
  }

  // Times the events found by a scan, and queues them for next().
  void queueFound() {
    for (const auto& [t, serverMs] : found) {
      // The server's clock is 32 bits of milliseconds: after it wraps (49.7 days), start again.
      if (serverMs + offsetMs < scanMs - 600'000.0) {
        offsetMs = std::numeric_limits<double>::infinity();
      }
      offsetMs = std::min(offsetMs, scanMs - serverMs);
    }
    for (auto& [t, serverMs] : found) {
      // Never before the event before (the offset's floor may drop between two scans).
      t.timeMs = std::max(lastMs, serverMs + offsetMs);
      lastMs = t.timeMs;
      queue.push_back(t);
    }
    found.clear();
    while (queue.size() > 4096) {
      queue.pop_front();  // never reported (GLFW skipped it): forgotten
    }
  }

  static Bool inspect(Display* /*display*/, XEvent* e, XPointer self) {
    auto* impl = reinterpret_cast<Impl*>(self);
    if ((e->type == MotionNotify || e->type == ButtonPress || e->type == ButtonRelease) &&
        e->xany.window == impl->window) {
      impl->record(*e);
    }
    return False;  // leave every event where it is, for GLFW
  }
};

std::unique_ptr<X11EventTimes> X11EventTimes::open(GLFWwindow* window, std::string* why) {
  Display* display = glfwGetX11Display();
  if (display == nullptr) {
    if (why != nullptr) {
      *why = "the window system is not X11";
    }
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->display = display;
  impl->window = glfwGetX11Window(window);
  return std::unique_ptr<X11EventTimes>(new X11EventTimes(std::move(impl)));
}

X11EventTimes::X11EventTimes(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

X11EventTimes::~X11EventTimes() = default;

void X11EventTimes::scan() {
  impl_->scanMs = glfwGetTime() * 1000.0;
  impl_->scanning.clear();
  XEvent unused;
  // The predicate sees every queued event, and those read from the connection now, and takes
  // none of them.
  XCheckIfEvent(impl_->display, &unused, &Impl::inspect, reinterpret_cast<XPointer>(impl_.get()));
  impl_->seen.swap(impl_->scanning);
  impl_->queueFound();
}

std::optional<PointerEventTime> X11EventTimes::next(PointerEventTime::Kind kind, int button,
                                                    double x, double y) {
  auto& q = impl_->queue;
  const auto matches = [&](const PointerEventTime& t) {
    if (t.kind != kind) {
      return false;
    }
    if (kind == PointerEventTime::Kind::Motion) {
      return t.x == x && t.y == y;
    }
    return t.button == button;
  };
  const auto found = std::find_if(q.begin(), q.end(), matches);
  if (found == q.end()) {
    return std::nullopt;
  }
  const PointerEventTime t = *found;
  // The events before it of the same kind were skipped by GLFW (or are of another window state):
  // dropped with it, so that the next one matches its own.
  q.erase(std::remove_if(q.begin(), std::next(found),
                         [kind](const PointerEventTime& e) { return e.kind == kind; }),
          std::next(found));
  return t;
}

}  // namespace skein::app
