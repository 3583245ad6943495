// The one translation unit that includes Xlib (its macros, None, Bool, Status, ..., stay here).
#include "x11_event_times.h"

#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3.h>
#include <GLFW/glfw3native.h>
#include <X11/Xlib.h>
#include <X11/extensions/XInput2.h>
#include <poll.h>
#include <unistd.h>

#include "pen_track.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace skein::app {

namespace {

// One valuator of a source device: its number and range.
struct Axis {
  int number = -1;  // -1: the device has no such valuator
  double min = 0.0;
  double max = 1.0;
};

// A source device's pen valuators, and what they last said (a raw event carries only the
// valuators that changed).
struct PenAxes {
  Axis pressure;  // none: not a pen (a mouse); its events are not recorded
  Axis tiltX;
  Axis tiltY;
  PenSample last;
};

// The value of `axis` in `raw`, when the event carries it.
std::optional<double> valueOf(const XIRawEvent& raw, const Axis& axis) {
  if (axis.number < 0 || axis.number >= raw.valuators.mask_len * 8 ||
      XIMaskIsSet(raw.valuators.mask, axis.number) == 0) {
    return std::nullopt;
  }
  int index = 0;  // the values are packed: one for each set bit below the axis
  for (int k = 0; k < axis.number; ++k) {
    index += XIMaskIsSet(raw.valuators.mask, k) != 0 ? 1 : 0;
  }
  return raw.raw_values[index];
}

// XInput 2's raw events of every device, on a connection and a thread of their own: the pen's
// pressure and tilt by server time. Raw events go to the root window of whoever selects them, and
// take no event from any other client (GLFW's core events stay GLFW's).
class RawPen {
 public:
  // Starts listening on `displayName`; on failure, running() is false and source() says why.
  explicit RawPen(const char* displayName) {
    display_ = XOpenDisplay(displayName);
    if (display_ == nullptr) {
      why_ = "no second connection to the display";
      return;
    }
    int event = 0;
    int error = 0;
    int major = 2;
    int minor = 2;
    if (XQueryExtension(display_, "XInputExtension", &opcode_, &event, &error) == 0 ||
        XIQueryVersion(display_, &major, &minor) != Success) {
      why_ = "no XInput 2 on the X server";
      return;
    }
    pressureLabel_ = XInternAtom(display_, "Abs Pressure", False);
    tiltXLabel_ = XInternAtom(display_, "Abs Tilt X", False);
    tiltYLabel_ = XInternAtom(display_, "Abs Tilt Y", False);
    std::array<unsigned char, XIMaskLen(XI_LASTEVENT)> bits{};
    XISetMask(bits.data(), XI_RawMotion);
    XISetMask(bits.data(), XI_RawButtonPress);
    XISetMask(bits.data(), XI_RawButtonRelease);
    XIEventMask mask{XIAllMasterDevices, static_cast<int>(bits.size()), bits.data()};
    XISelectEvents(display_, DefaultRootWindow(display_), &mask, 1);
    XSync(display_, False);
    if (::pipe(wake_.data()) != 0) {
      why_ = "no pipe";
      return;
    }
    source_ = "XInput " + std::to_string(major) + "." + std::to_string(minor) + " raw events";
    thread_ = std::thread([this] { run(); });
  }
  ~RawPen() {
    if (thread_.joinable()) {
      const char stop = 1;
      [[maybe_unused]] const ssize_t n = ::write(wake_[1], &stop, 1);
      thread_.join();
    }
    for (const int fd : wake_) {
      if (fd >= 0) {
        ::close(fd);
      }
    }
    if (display_ != nullptr) {
      XCloseDisplay(display_);
    }
  }
  RawPen(const RawPen&) = delete;
  RawPen& operator=(const RawPen&) = delete;
  RawPen(RawPen&&) = delete;
  RawPen& operator=(RawPen&&) = delete;

  bool running() const { return thread_.joinable(); }
  const std::string& source() const { return running() ? source_ : why_; }
  // The pen at server time `serverMs` (PenTrack::at).
  PenSample at(double serverMs) {
    const std::lock_guard lock(mutex_);
    return track_.at(serverMs);
  }

 private:
  PenAxes& axesOf(int device) {
    if (const auto known = axes_.find(device); known != axes_.end()) {
      return known->second;
    }
    PenAxes axes;
    int count = 0;
    XIDeviceInfo* info = XIQueryDevice(display_, device, &count);
    for (int d = 0; d < count; ++d) {
      for (int c = 0; c < info[d].num_classes; ++c) {
        if (info[d].classes[c]->type != XIValuatorClass) {
          continue;
        }
        const auto* v = reinterpret_cast<const XIValuatorClassInfo*>(info[d].classes[c]);
        if (v->max <= v->min) {
          continue;
        }
        const Axis axis{v->number, v->min, v->max};
        axes.pressure = v->label == pressureLabel_ ? axis : axes.pressure;
        axes.tiltX = v->label == tiltXLabel_ ? axis : axes.tiltX;
        axes.tiltY = v->label == tiltYLabel_ ? axis : axes.tiltY;
      }
    }
    if (info != nullptr) {
      XIFreeDeviceInfo(info);
    }
    return axes_[device] = axes;
  }

  void handle(XEvent& event) {
    if (event.type != GenericEvent || event.xcookie.extension != opcode_ ||
        XGetEventData(display_, &event.xcookie) == 0) {
      return;
    }
    const auto& raw = *static_cast<const XIRawEvent*>(event.xcookie.data);
    PenAxes& axes = axesOf(raw.sourceid);
    if (axes.pressure.number >= 0) {
      // Pressure from 0 to 1 over its range; tilt from -1 to 1, its range's middle upright.
      if (const auto v = valueOf(raw, axes.pressure)) {
        axes.last.pressure = (*v - axes.pressure.min) / (axes.pressure.max - axes.pressure.min);
      }
      const auto tilt = [&raw](const Axis& a, double& out) {
        if (const auto v = valueOf(raw, a)) {
          out = (2.0 * *v - a.min - a.max) / (a.max - a.min);
        }
      };
      tilt(axes.tiltX, axes.last.tiltX);
      tilt(axes.tiltY, axes.last.tiltY);
      const std::lock_guard lock(mutex_);
      track_.add(static_cast<double>(raw.time), axes.last);
    }
    XFreeEventData(display_, &event.xcookie);
  }

  void run() {
    std::array<pollfd, 2> fds{};
    fds[0] = {ConnectionNumber(display_), POLLIN, 0};
    fds[1] = {wake_[0], POLLIN, 0};
    while (true) {
      while (XPending(display_) > 0) {
        XEvent event;
        XNextEvent(display_, &event);
        handle(event);
      }
      if (::poll(fds.data(), fds.size(), -1) < 0 && errno != EINTR) {
        return;
      }
      if ((fds[1].revents & POLLIN) != 0 || (fds[0].revents & (POLLHUP | POLLERR)) != 0) {
        return;  // asked to stop, or the server went away
      }
    }
  }

  Display* display_ = nullptr;
  int opcode_ = 0;
  Atom pressureLabel_ = 0;
  Atom tiltXLabel_ = 0;
  Atom tiltYLabel_ = 0;
  std::array<int, 2> wake_{-1, -1};  // a byte in the pipe stops the thread
  std::thread thread_;
  std::string source_;
  std::string why_;
  std::map<int, PenAxes> axes_;  // by source device; the thread's alone
  std::mutex mutex_;
  PenTrack track_;  // guarded by mutex_
};

}  // namespace

struct X11EventTimes::Impl {
  std::unique_ptr<RawPen> pen;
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
      const PenSample sample = pen->running() ? pen->at(serverMs) : PenSample{};
      t.pressure = sample.pressure;
      t.tiltX = sample.tiltX;
      t.tiltY = sample.tiltY;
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
  impl->pen = std::make_unique<RawPen>(DisplayString(display));
  return std::unique_ptr<X11EventTimes>(new X11EventTimes(std::move(impl)));
}

X11EventTimes::X11EventTimes(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

X11EventTimes::~X11EventTimes() = default;

const std::string& X11EventTimes::pressureSource() const {
  return impl_->pen->source();
}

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
