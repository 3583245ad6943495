// Events applied on the worker: the while-busy hook runs on the submitting thread while long
// work goes on (with the progress of the distance field it waits for), input taken meanwhile is
// applied after it in order, and the journal replays to the same document.
#include "app/document_controller.h"
#include "app/input_controller.h"
#include "app/worker.h"

#include "skein/io/model_json.h"
#include "skein/io/session_json.h"
#include "skein/session/session.h"

#include "support/test_output.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace skein::app {
namespace {

namespace fs = std::filesystem;

TEST(Worker, RunsTasksOneAtATimeInOrderAndKeepsWhatTheyThrow) {
  std::vector<int> ran;
  std::atomic<int> running{0};
  std::atomic<int> most{0};
  std::vector<std::future<void>> done;
  {
    Worker worker;
    for (int i = 0; i < 20; ++i) {
      done.push_back(worker.run([&, i] {
        most = std::max(most.load(), ++running);
        std::this_thread::sleep_for(std::chrono::microseconds(300));
        ran.push_back(i);
        --running;
        if (i == 7) {
          throw std::runtime_error("task 7");
        }
      }));
    }
  }  // the destructor runs what was handed over
  ASSERT_EQ(ran.size(), 20U);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(ran[static_cast<std::size_t>(i)], i);
  }
  EXPECT_EQ(most.load(), 1);
  EXPECT_THROW(done[7].get(), std::runtime_error);
  EXPECT_NO_THROW(done[8].get());
}

InputEvent mouse(InputEvent::Kind kind, Vec2 p, double t) {
  InputEvent e;
  e.kind = kind;
  e.position = p;
  e.button = MouseButton::Left;
  e.timeMs = t;
  return e;
}

// A stroke along an arc on the front of the unit sphere as `camera` sees it (pixels), from
// angle a0 to a1 about the view direction, at `startMs`, a sample every 16 ms.
std::vector<InputEvent> arcStroke(const view::Camera& camera, double a0, double a1,
                                  double startMs) {
  const Vec3 e = camera.eye.normalized();
  const Vec3 u = e.cross(Vec3::UnitY()).normalized();
  const Vec3 v = e.cross(u);
  std::vector<InputEvent> out;
  constexpr int kSamples = 24;
  for (int i = 0; i <= kSamples; ++i) {
    const double a = a0 + (a1 - a0) * i / kSamples;
    const Vec3 q = (e + 0.55 * (std::cos(a) * u + std::sin(a) * v)).normalized();
    const Vec3 px = camera.project(q);
    const auto kind = i == 0          ? InputEvent::Kind::MouseDown
                      : i == kSamples ? InputEvent::Kind::MouseUp
                                      : InputEvent::Kind::MouseMove;
    out.push_back(mouse(kind, {px.x(), px.y()}, startMs + 16.0 * i));
  }
  return out;
}

// A shell stroke drawn just after opening a scene of 360K triangles waits on the worker for the
// distance field still being built: the hook is called meanwhile, busy, with that build's
// progress; a stroke drawn during the wait (kept by the hook, as the app keeps its input) is
// applied after it. The journal then replays to the same document.
TEST(DocumentWorker, AStrokeWaitingForADistanceFieldLeavesTheHookDrawingAndInputForAfterwards) {
  const fs::path dir = skein::testing::freshTestDir();
  std::ofstream(dir / "doc.json") << R"({"skein_session": 1, "layers": [{"name": "base",
      "meshes": [{"source": "builtin:sphere", "resolution": 600}]}], "events": []})";
  DocumentController doc(dir / "doc.json", findDefaultScene(), dir / "doc.journal.jsonl");
  InputController input(doc);
  input.setViewport(1600, 1000);
  const std::vector<ToolChoice> choices = input.toolChoices();
  const auto shell = std::find_if(choices.begin(), choices.end(),
                                  [](const ToolChoice& c) { return c.tool == "shell"; });
  ASSERT_NE(shell, choices.end());
  input.setChoice(static_cast<std::size_t>(shell - choices.begin()), false);
  const view::Camera camera = input.viewCamera();

  std::vector<DocumentController::WorkProgress> seen;
  std::vector<InputEvent> keptForAfter;
  bool busyInHook = true;
  doc.setWhileBusy([&](const DocumentController::WorkProgress& p) {
    busyInHook = busyInHook && doc.busy();
    if (seen.empty()) {  // the pen draws another stroke meanwhile
      keptForAfter = arcStroke(camera, 0.2, 2.4, 5000.0);
    }
    seen.push_back(p);
  });
  const std::vector<InputEvent> first = arcStroke(camera, 3.3, 5.8, 1000.0);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i + 1 < first.size(); ++i) {
    input.handle(first[i]);  // drawn with the preview, which does not wait for the field
  }
  // The samples were taken while the field was still being built: they did not wait for it.
  EXPECT_FALSE(doc.fieldsInProgress().empty());
  input.handle(first.back());
  const double waitedMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_FALSE(doc.busy());
  ASSERT_FALSE(seen.empty()) << "the stroke took " << waitedMs << " ms; " << doc.status();
  EXPECT_TRUE(busyInHook);
  EXPECT_EQ(seen.front().message, "Building the distance field of sphere");
  double last = 0.0;
  for (const DocumentController::WorkProgress& p : seen) {
    if (p.fraction) {
      EXPECT_GE(*p.fraction, last);
      EXPECT_LE(*p.fraction, 1.0);
      last = *p.fraction;
    }
  }
  // The hooks came about every 16 ms, never a long gap without one (the app's frames).
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_LT(seen[i].elapsedMs - seen[i - 1].elapsedMs, 200.0) << i;
  }
  ASSERT_EQ(doc.session().document().layers[0].curves.size(), 1U) << doc.status();

  for (const InputEvent& e : keptForAfter) {
    input.handle(e);
  }
  const session::Session& s = doc.session();
  ASSERT_EQ(s.document().layers[0].curves.size(), 2U) << doc.status();
  std::size_t strokes = 0;
  for (const session::Event& e : s.events()) {
    strokes += std::holds_alternative<session::StrokeEvent>(e) ? 1 : 0;
  }
  EXPECT_EQ(strokes, 2U);

  const io::SessionFile journalled = io::readSessionFile(doc.journalPath());
  session::Session replay(journalled.scene, journalled.baseDir);
  replay.applyAll(journalled.events);
  EXPECT_EQ(io::modelToJson(replay.document()), io::modelToJson(s.document()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skein::app
