// The real app on an Xvfb of its own, drawn on through the window system (XTest moves the X
// server's pointer, as a mouse would) while every frame takes 200 ms longer than it needs
// (--frame-delay-ms): the stroke in the journal has every sample where and when the pointer was,
// in order, none lost, none merged, none stamped with the frame's time. The X headers are
// included last and in this file alone (cmake/unity.cmake).
#include "skein/io/session_json.h"
#include "skein/io/session_replay.h"
#include "skein/session/event.h"
#include "skein/session/session.h"
#include "skein/tools/gestures/gesture_recognizer.h"
#include "skein/types.h"

#include "support/polyline_distance.h"
#include "support/test_output.h"
#include "support/xvfb.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include <X11/Xlib.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string fileText(const fs::path& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The app's window: a viewable child of the root window of the app's size.
std::optional<Window> appWindow(Display* display) {
  Window root = 0;
  Window parent = 0;
  Window* children = nullptr;
  unsigned count = 0;
  std::optional<Window> found;
  if (XQueryTree(display, DefaultRootWindow(display), &root, &parent, &children, &count) != 0) {
    for (unsigned i = 0; i < count; ++i) {
      XWindowAttributes a;
      if (XGetWindowAttributes(display, children[i], &a) != 0 && a.map_state == IsViewable &&
          a.width == 1600 && a.height == 1000) {
        found = children[i];
      }
    }
  }
  if (children != nullptr) {
    XFree(children);
  }
  return found;
}

// One pointer event sent through XTest: where (window coordinates) and when (ms after the press).
struct Sent {
  double x = 0;
  double y = 0;
  double ms = 0;
};

// The journal's events once it has `strokes` strokes and `cameras` camera events after the last
// of them (polled), or what it has after `timeoutMs`.
std::vector<skein::session::Event> journalled(const fs::path& journal, std::size_t strokes,
                                              std::size_t cameras, double timeoutMs) {
  const auto t0 = Clock::now();
  std::vector<skein::session::Event> out;
  while (msSince(t0) < timeoutMs) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!fs::exists(journal)) {
      continue;
    }
    try {
      out = skein::io::readSessionFile(journal).events;
    } catch (const std::exception&) {
      continue;  // a line being written: read again
    }
    std::size_t s = 0;
    std::size_t c = 0;
    for (const skein::session::Event& e : out) {
      s += std::holds_alternative<skein::session::StrokeEvent>(e) ? 1 : 0;
      c = std::holds_alternative<skein::session::StrokeEvent>(e)   ? 0
          : std::holds_alternative<skein::session::CameraEvent>(e) ? c + 1
                                                                   : c;
    }
    if (s >= strokes && c >= cameras) {
      break;
    }
  }
  return out;
}

// The app on an Xvfb of its own, driven through XTest: started in `dir` with `args`, its log in
// dir/log.txt. Killed (SIGKILL) and reaped at the end unless quit() reaped it first.
class DrivenApp {
 public:
  DrivenApp(const fs::path& dir, const std::vector<std::string>& args) : dir_(dir) {
    if (!x_.display().empty()) {
      pid_ = skein::testing::startAppIn(dir, x_.display(), args);
      display_ = XOpenDisplay(x_.display().c_str());
    }
  }
  ~DrivenApp() {
    if (display_ != nullptr) {
      XCloseDisplay(display_);
    }
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  DrivenApp(const DrivenApp&) = delete;
  DrivenApp& operator=(const DrivenApp&) = delete;

  // True when Xvfb, the app and the connection to the display all started.
  bool started() const { return pid_ > 0 && display_ != nullptr; }
  // Waits up to a minute for the app's window and its log's "pointer: " line (it listens to the
  // pointer then), and finds where the window's client area is on the root; false when they did
  // not come.
  bool waitForWindow() {
    const auto t0 = Clock::now();
    while (msSince(t0) < 60'000 &&
           (!(window_ = appWindow(display_)) || log().find("pointer: ") == std::string::npos)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (!window_) {
      return false;
    }
    Window child = 0;
    XTranslateCoordinates(display_, *window_, DefaultRootWindow(display_), 0, 0, &originX_,
                          &originY_, &child);
    return true;
  }
  // The pointer to (wx, wy) in window coordinates, at once.
  void move(double wx, double wy) {
    XTestFakeMotionEvent(display_, -1, originX_ + static_cast<int>(wx),
                         originY_ + static_cast<int>(wy), 0);
    XFlush(display_);
  }
  // SIGTERM (the app closes at its next frame, writing its figures), then up to two minutes for
  // it to exit; true when it did (and was reaped).
  bool quit() {
    ::kill(pid_, SIGTERM);
    const auto t0 = Clock::now();
    while (msSince(t0) < 120'000) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }
  Display* display() const { return display_; }
  std::string log() const { return fileText(dir_ / "log.txt"); }

 private:
  fs::path dir_;
  skein::testing::Xvfb x_;
  pid_t pid_ = -1;
  Display* display_ = nullptr;
  std::optional<Window> window_;
  int originX_ = 0;
  int originY_ = 0;
};

TEST(AppPointer, AStrokeDrawnThroughTheWindowSystemKeepsEverySampleAtASlowFrameRate) {
  ASSERT_EQ(std::system("command -v Xvfb >/dev/null"), 0) << "Xvfb is missing";
  const fs::path dir = skein::testing::freshTestDir();
  std::ofstream(dir / "doc.json")
      << R"({"skein_session": 1, "layers": [{"name": "base", "meshes": [{"source": "builtin:sphere"}]}], "events": []})";
  DrivenApp app(dir, {"doc.json", "--frame-delay-ms", "200", "--on-quit", "keep"});
  ASSERT_TRUE(app.started()) << "Xvfb, the app or the display connection did not start";
  Display* display = app.display();
  int event = 0;
  int error = 0;
  int major = 0;
  int minor = 0;
  ASSERT_TRUE(XTestQueryExtension(display, &event, &error, &major, &minor)) << "no XTest";

  // The window, and the app listening to its pointer (it says so in its log).
  ASSERT_TRUE(app.waitForWindow()) << "no app window in a minute: " << app.log();
  ASSERT_NE(app.log().find("and the X server's time of it"), std::string::npos) << app.log();
  // The pen's pressure is listened for (XTest's pointer has none: every sample gets 1).
  EXPECT_NE(app.log().find("pen pressure: XInput 2."), std::string::npos) << app.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));

  // An arc of 120 distinct pixels over 1.2 s, right of the panel: a move every 10 ms (100 Hz;
  // 20 of them in each 200 ms frame).
  std::vector<Sent> sent;
  const auto move = [&app](double wx, double wy) { app.move(wx, wy); };
  const auto arcAt = [](int i) {
    const double a = std::numbers::pi * (0.15 + 0.7 * i / 119.0);
    return Sent{std::round(950 - 450 * std::cos(a)), std::round(620 - 420 * std::sin(a)), 0};
  };
  move(arcAt(0).x, arcAt(0).y);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto press = Clock::now();
  XTestFakeButtonEvent(display, 1, True, 0);
  XFlush(display);
  sent.push_back(arcAt(0));
  for (int i = 1; i < 120; ++i) {
    std::this_thread::sleep_until(press + std::chrono::milliseconds(10 * i));
    Sent s = arcAt(i);
    move(s.x, s.y);
    s.ms = msSince(press);
    sent.push_back(s);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  XTestFakeButtonEvent(display, 1, False, 0);
  XFlush(display);
  // Then from over the panel (long enough for frames to see the pointer there) straight out of
  // it, pressing at once: a stroke, though the last frame saw the pointer over the panel.
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  move(150, 100);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  move(700, 700);
  XTestFakeButtonEvent(display, 1, True, 0);
  XFlush(display);
  for (int i = 1; i <= 20; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    move(700 + 10 * i, 700 + 3 * i);
  }
  XTestFakeButtonEvent(display, 1, False, 0);
  XFlush(display);
  // Flicks: 150 px straight in 48 ms, released still moving (a move every 8 ms, 125 Hz),
  // busy-waiting between moves so that the sender is not late by a sleep's wake-up. On a loaded
  // machine the sender (or the X server, which stamps the events) can still be descheduled: a
  // flick sent with a gap over 10 ms between moves was not one, and is sent again. Three flicks
  // sent cleanly (at most eight tries); each is checked below against its send times.
  std::vector<std::vector<double>> flickSent;  // each flick's moves, ms after its press
  std::size_t cleanFlicks = 0;
  while (cleanFlicks < 3 && flickSent.size() < 8) {
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    move(900, 800);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    XTestFakeButtonEvent(display, 1, True, 0);
    XFlush(display);
    const auto flickStart = Clock::now();
    std::vector<double> times;
    double widest = 0.0;
    for (int i = 1; i <= 6; ++i) {
      while (Clock::now() < flickStart + std::chrono::milliseconds(8 * i)) {
      }
      move(900 + 25 * i, 800 - 5 * i);
      times.push_back(msSince(flickStart));
      widest = std::max(widest, times.back() - (i > 1 ? times[times.size() - 2] : 0.0));
    }
    XTestFakeButtonEvent(display, 1, False, 0);
    XFlush(display);
    flickSent.push_back(times);
    cleanFlicks += widest <= 10.0 ? 1 : 0;
  }
  const std::size_t flicks = flickSent.size();
  // The wheel over the panel, just after the pointer got there, scrolls the panel only; right of
  // it, a step dollies the view (one camera event).
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const auto wheel = [&](double wx, double wy) {
    move(wx, wy);
    XTestFakeButtonEvent(display, 4, True, 0);
    XTestFakeButtonEvent(display, 4, False, 0);
    XFlush(display);
  };
  for (int i = 0; i < 3; ++i) {
    wheel(150, 100 + i);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  wheel(1200, 800);

  const std::vector<skein::session::Event> events =
      journalled(dir / "doc.json.journal.jsonl", 2 + flicks, 1, 60'000);
  std::vector<skein::session::StrokeEvent> drawn;
  std::size_t camerasAfter = 0;  // after the last stroke
  for (const skein::session::Event& e : events) {
    if (const auto* s = std::get_if<skein::session::StrokeEvent>(&e)) {
      drawn.push_back(*s);
      camerasAfter = 0;
    }
    camerasAfter += std::holds_alternative<skein::session::CameraEvent>(e) ? 1 : 0;
  }
  EXPECT_EQ(camerasAfter, 1U) << "the wheel over the panel dollied the view";
  ASSERT_EQ(drawn.size(), 2 + flicks)
      << "strokes in the journal after a minute: " << drawn.size() << "\n"
      << fileText(dir / "log.txt");
  EXPECT_EQ(drawn[1].stroke.points.size(), 21U);
  EXPECT_EQ(drawn[1].stroke.points.front().position, skein::Vec2(700, 700));
  // Each flick has its 7 samples; one sent cleanly that the X server recorded as it was sent
  // (each move's time after the press within 3 ms of its send time: 2 ms of scheduling, 1 of the
  // server's whole milliseconds) reads as a flick (after a lasso, where the phrase allows it), and
  // at least one was recorded so.
  skein::tools::gestures::GestureContext afterLasso;
  afterLasso.afterLasso = true;
  std::size_t even = 0;
  for (std::size_t k = 0; k < flicks; ++k) {
    const skein::document::Stroke& flick = drawn[2 + k].stroke;
    EXPECT_EQ(flick.points.size(), 7U) << k;
    if (flick.points.size() != 7) {
      continue;
    }
    // Sent as a flick (no gap over 10 ms) and recorded as sent.
    bool asSent = true;
    std::string times;
    for (std::size_t i = 1; i < flick.points.size(); ++i) {
      const double recorded = flick.points[i].timeMs - flick.points[0].timeMs;
      const double gap = flickSent[k][i - 1] - (i > 1 ? flickSent[k][i - 2] : 0.0);
      asSent = asSent && gap <= 10.0 && std::abs(recorded - flickSent[k][i - 1]) <= 3.0;
      times.append(" ").append(std::to_string(recorded));
      times.append("/").append(std::to_string(flickSent[k][i - 1]));
    }
    if (asSent) {
      ++even;
      const skein::tools::gestures::Gesture g =
          skein::tools::gestures::recognizeGesture(flick, afterLasso);
      EXPECT_EQ(g.kind, skein::tools::gestures::GestureKind::Flick)
          << k << ": " << g.reason << "; recorded/sent ms:" << times;
    }
  }
  // On a loaded machine (the suite runs tests side by side) the server may stamp none as sent:
  // then only the samples above are checked, and the log says so.
  if (even == 0) {
    std::cout << "note: no flick was recorded as it was sent in " << flicks
              << " tries (a loaded X server); recognition not checked\n";
  }
  RecordProperty("flicks_recorded_as_sent", static_cast<int>(even));
  const std::vector<skein::document::StrokePoint>& got = drawn[0].stroke.points;
  // Every sample, in order, where the pointer was (a release with no motion adds none).
  ASSERT_EQ(got.size(), sent.size()) << fileText(dir / "log.txt");
  double worstPx = 0.0;
  for (std::size_t i = 0; i < sent.size(); ++i) {
    worstPx = std::max({worstPx, std::abs(got[i].position.x() - sent[i].x),
                        std::abs(got[i].position.y() - sent[i].y)});
  }
  EXPECT_LE(worstPx, 0.5);
  EXPECT_TRUE(std::all_of(got.begin(), got.end(), [](const auto& p) { return p.pressure == 1.0; }));
  // And when it was: the server's times, not the frames'. A frame's time would bunch 20
  // samples at one time, then jump 200 ms; the X server stamps each as it arrives. Against the
  // times they were sent, the samples' times are off by about one constant (how late the press
  // reached the server, on a loaded machine a few ms), and scatter around it by little.
  std::vector<double> offsets;
  std::size_t distinctTimes = 1;
  std::string table = "sample: sent ms, recorded ms\n";
  for (std::size_t i = 1; i < sent.size(); ++i) {
    offsets.push_back(got[i].timeMs - sent[i].ms);
    distinctTimes += got[i].timeMs != got[i - 1].timeMs ? 1 : 0;
    table.append(std::to_string(i)).append(": ").append(std::to_string(sent[i].ms));
    table.append(", ").append(std::to_string(got[i].timeMs)).append("\n");
    EXPECT_GE(got[i].timeMs, got[i - 1].timeMs) << i;
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double offset = median(offsets);
  std::vector<double> scatter;
  for (const double d : offsets) {
    scatter.push_back(std::abs(d - offset));
  }
  // The bounds tell the two apart with room for a loaded machine, where the X server itself can
  // be descheduled and then stamps the moves queued meanwhile with one time (CI runs two app
  // tests side by side on two cores). A frame's time would be ~100 ms late on average, give the
  // 120 samples about 7 distinct times, scatter them by ~50 ms around the median offset, and
  // stamp the last sample up to 200 ms late.
  EXPECT_LE(std::abs(offset), 60.0) << "ms from the press's time to the samples' times\n" << table;
  EXPECT_GE(distinctTimes, sent.size() / 2) << "samples with a time of their own\n" << table;
  EXPECT_LE(median(scatter), 10.0) << "median scatter of the samples' times, ms\n" << table;
  EXPECT_NEAR(got.back().timeMs, sent.back().ms + offset, 100.0) << table;
}

// How long the window may go without a frame while work runs (the issue's 100 ms). Under the
// sanitizers every frame of the app costs several times its release time.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kLongestWithoutAFrameMs = 300.0;
#else
constexpr double kLongestWithoutAFrameMs = 100.0;
#endif

// A scene of 865K triangles (a finely tessellated sphere, standing in for the 871K dragon, which
// tests cannot download): the app opens it while drawing, picks the shell tool from keys pressed
// while it loads, and a shell stroke drawn at once waits for the distance field still being
// built: the window keeps drawing meanwhile (never long without a frame, by the app's log), the
// stroke is applied after the build with every sample where the pointer was, and the journal
// replays to a shell curve along the stroke.
TEST(AppPointer, OnABigSceneTheWindowKeepsDrawingWhileTheFieldBuildsAndTheStrokeIsAppliedAfter) {
  ASSERT_EQ(std::system("command -v Xvfb >/dev/null"), 0) << "Xvfb is missing";
  const fs::path dir = skein::testing::freshTestDir();
  std::ofstream(dir / "big.json") << R"({"skein_session": 1, "layers": [{"name": "base",
      "meshes": [{"source": "builtin:sphere", "resolution": 930}]}], "events": []})";
  DrivenApp app(dir, {"big.json", "--on-quit", "keep"});
  ASSERT_TRUE(app.started()) << "Xvfb, the app or the display connection did not start";
  Display* display = app.display();
  ASSERT_TRUE(app.waitForWindow()) << "no app window in a minute: " << app.log();
  const auto move = [&app](int wx, int wy) { app.move(wx, wy); };
  // Once the scene is open (its journal is written then; the field builds for seconds after),
  // "]" twelve times: the choices after View plane are XY, YZ, ZX, Ink, Auto, Symmetric,
  // Two-view, three ortho planes, Skip, then the shell tool's Auto (checked in the journal).
  const auto t0 = Clock::now();
  while (msSince(t0) < 120'000 && !fs::exists(dir / "big.json.journal.jsonl")) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const KeyCode next = XKeysymToKeycode(display, XK_bracketright);
  move(1000, 500);
  for (int i = 0; i < 12; ++i) {
    XTestFakeKeyEvent(display, next, True, 0);
    XTestFakeKeyEvent(display, next, False, 0);
    XFlush(display);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // A stroke across the sphere's front (the default camera looks at it from +z), a move every
  // 10 ms, while the scene is still loading or its field building.
  std::vector<skein::Vec2> sent;
  move(700, 430);
  sent.emplace_back(700, 430);
  XTestFakeButtonEvent(display, 1, True, 0);
  XFlush(display);
  for (int i = 1; i <= 40; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const int px = 700 + 5 * i;
    const int py = static_cast<int>(std::lround(430 + 140 * std::sin(i / 40.0 * 1.4)));
    move(px, py);
    sent.emplace_back(px, py);
  }
  XTestFakeButtonEvent(display, 1, False, 0);
  XFlush(display);

  const std::vector<skein::session::Event> events =
      journalled(dir / "big.json.journal.jsonl", 1, 0, 240'000);
  std::vector<skein::session::StrokeEvent> drawn;
  for (const skein::session::Event& e : events) {
    if (const auto* stroke = std::get_if<skein::session::StrokeEvent>(&e)) {
      drawn.push_back(*stroke);
    }
  }
  ASSERT_EQ(drawn.size(), 1U) << fileText(dir / "log.txt");
  EXPECT_EQ(drawn[0].tool, "shell");
  ASSERT_EQ(drawn[0].stroke.points.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(drawn[0].stroke.points[i].position, sent[i]) << i;
  }
  EXPECT_TRUE(app.quit()) << "the app did not exit in two minutes of SIGTERM";
  const std::string log = app.log();
  // The stroke waited for the field: busy frames drew meanwhile, never far apart.
  const std::size_t at = log.find("busy frames: ");
  ASSERT_NE(at, std::string::npos) << log;
  const std::size_t frames = std::stoul(log.substr(at + 13));
  EXPECT_GT(frames, 0U) << log;
  const std::size_t gapAt = log.find("longest without a frame ", at);
  ASSERT_NE(gapAt, std::string::npos) << log;
  EXPECT_LE(std::stod(log.substr(gapAt + 24)), kLongestWithoutAFrameMs) << log;

  // The journal replays to a shell curve along the stroke (each point projects within a few
  // pixels of the stroke's polyline).
  const std::unique_ptr<skein::session::Session> replayed =
      skein::io::replaySessionFile(dir / "big.json.journal.jsonl");
  const skein::session::Session& s = *replayed;
  ASSERT_EQ(s.document().curveCount(), 1U);
  const skein::document::Curve& curve = s.document().layers.front().curves.front();  // one layer
  EXPECT_EQ(curve.tool, "shell");
  double worst = 0.0;
  for (const skein::Vec3& p : curve.points) {
    const skein::Vec2 q = s.camera().project(p).head<2>();
    worst = std::max(worst, skein::testing::distanceToPolyline<2>(q, sent));
  }
  EXPECT_LT(worst, 4.0) << "px from the stroke";
}

}  // namespace
