// Paper mode through the input controller, without a window: entering it gives the paper camera;
// right drags zoom-and-rotate about the pin and end in one camera event; a drag from the
// bottom-right corner flips the page once its animation ends (and falls back when released
// early); keys turn pages; the automatic rotation is animated and recorded as a camera event
// 3 s after a curve's first stroke; the page fold's geometry.
#include "app/document_controller.h"
#include "app/input_controller.h"
#include "app/paper_mode.h"

#include "skein/tools/sketchbook/sketchbook.h"
#include "skein/view/paper_view.h"

#include "support/test_output.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

namespace skein::app {
namespace {

namespace fs = std::filesystem;

class PaperModeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = skein::testing::freshTestDir();
    doc_ = std::make_unique<DocumentController>(std::nullopt, findDefaultScene(),
                                                dir_ / "t.journal.jsonl");
    input_ = std::make_unique<InputController>(*doc_);
    input_->setViewport(1600, 1000);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void send(InputEvent::Kind kind, Vec2 p, MouseButton b = MouseButton::Left, bool shift = false) {
    InputEvent e;
    e.kind = kind;
    e.position = p;
    e.button = b;
    e.modifiers.shift = shift;
    e.timeMs = (now_ += 16.0);
    input_->handle(e);
  }
  void key(char k) {
    InputEvent e;
    e.kind = InputEvent::Kind::Key;
    e.key = k;
    e.timeMs = (now_ += 16.0);
    input_->handle(e);
  }
  // `frames` frames of 16 ms without input.
  void wait(int frames) {
    for (int i = 0; i < frames; ++i) {
      input_->tick(now_ += 16.0);
    }
  }
  void drag(Vec2 from, Vec2 to, int steps = 20, MouseButton b = MouseButton::Left) {
    send(InputEvent::Kind::MouseDown, from, b);
    for (int i = 1; i <= steps; ++i) {
      send(InputEvent::Kind::MouseMove, from + (to - from) * i / steps, b);
    }
    send(InputEvent::Kind::MouseUp, to, b);
  }
  const session::Session& session() const { return doc_->session(); }
  std::size_t commandsNamed(const std::string& name) const {
    std::size_t n = 0;
    for (const session::Event& e : session().events()) {
      const auto* c = std::get_if<session::CommandEvent>(&e);
      n += c != nullptr && c->name == name ? 1 : 0;
    }
    return n;
  }

  fs::path dir_;
  std::unique_ptr<DocumentController> doc_;
  std::unique_ptr<InputController> input_;
  double now_ = 1000.0;
};

TEST_F(PaperModeTest, EnteringShowsThePageAndPicksTheAutoTool) {
  key('p');
  ASSERT_TRUE(input_->paperMode());
  EXPECT_TRUE(view::isPaperCamera(input_->viewCamera()));
  EXPECT_EQ(session().camera(), input_->viewCamera());  // recorded
  EXPECT_EQ(input_->choice().tool, "auto");
  const PaperOverlay overlay = input_->paperOverlay();
  EXPECT_FALSE(overlay.shapes.empty());
  EXPECT_EQ(overlay.label, "page 1 of 1");
  key('p');
  EXPECT_FALSE(input_->paperMode());
  EXPECT_TRUE(input_->paperOverlay().shapes.empty());
}

TEST_F(PaperModeTest, RightDragZoomsAndRotatesAboutThePin) {
  key('p');
  const view::PaperView before = view::paperViewOf(input_->viewCamera());
  const Vec2 pin = view::pinPixel(1600, 1000);
  const Vec2 underPin = view::pixelToPage(before, pin);
  const std::size_t events = session().events().size();
  // A quarter turn counter-clockwise, twice as far from the pin.
  drag(pin + Vec2(200, 0), pin + Vec2(0, -400), 30, MouseButton::Right);
  EXPECT_EQ(session().events().size(), events + 1);  // one camera event at the end
  const view::PaperView after = view::paperViewOf(session().camera());
  EXPECT_NEAR(after.scale, 2 * before.scale, 1e-6 * before.scale);
  EXPECT_NEAR(view::wrapAngle(after.angle - before.angle), std::numbers::pi / 2, 1e-9);
  EXPECT_LT((view::pageToPixel(after, underPin) - pin).norm(), 1e-6);
  // Shift + right drag pans.
  drag({800, 500}, {900, 450}, 10, MouseButton::Right);
  send(InputEvent::Kind::MouseDown, {800, 500}, MouseButton::Right, true);
  const Vec2 grabbed = view::pixelToPage(view::paperViewOf(input_->viewCamera()), {800, 500});
  send(InputEvent::Kind::MouseMove, {850, 520}, MouseButton::Right, true);
  send(InputEvent::Kind::MouseUp, {850, 520}, MouseButton::Right, true);
  EXPECT_LT(
      (view::pageToPixel(view::paperViewOf(session().camera()), grabbed) - Vec2(850, 520)).norm(),
      1e-6);
}

TEST_F(PaperModeTest, CornerDragsAndKeysTurnPages) {
  key('p');
  key('r');  // no automatic rotation in this test
  drag({500, 500}, {1000, 450});
  ASSERT_EQ(session().document().curveCount(), 1U);
  // Released early: the page falls back.
  drag({1595, 995}, {1500, 930}, 5);
  wait(30);
  EXPECT_EQ(commandsNamed("page_flip"), 0U);
  // Dragged far: the page turns, and flips when the animation ends.
  drag({1595, 995}, {900, 500}, 10);
  EXPECT_EQ(commandsNamed("page_flip"), 0U);  // still turning
  wait(30);
  EXPECT_EQ(commandsNamed("page_flip"), 1U);
  EXPECT_EQ(tools::sketchbook::sketchbookOf(session().document()).current, 2);
  EXPECT_EQ(input_->paperOverlay().label, "page 2 of 2   (auto-rotate off)");
  // A blank last page does not flip: refused at once, nothing animates.
  key('f');
  EXPECT_NE(doc_->status().find("blank"), std::string::npos) << doc_->status();
  // Back by key.
  key('b');
  wait(40);
  EXPECT_EQ(tools::sketchbook::sketchbookOf(session().document()).current, 1);
  // Tear by dragging from the top-right corner.
  drag({1595, 5}, {900, 600}, 10);
  wait(30);
  EXPECT_EQ(session().document().curveCount(), 0U);
  EXPECT_EQ(commandsNamed("page_tear"), 1U);
}

TEST_F(PaperModeTest, AutomaticRotationIsAnimatedAndRecordedAfterThreeSeconds) {
  key('p');
  // A horizontal line: turned 30 degrees counter-clockwise.
  drag({500, 600}, {1100, 600}, 30);
  ASSERT_EQ(session().document().curveCount(), 1U);
  const std::size_t events = session().events().size();
  const double angle = view::paperViewOf(session().camera()).angle;
  wait(150);  // 2.4 s: not yet
  EXPECT_EQ(session().events().size(), events);
  EXPECT_EQ(view::paperViewOf(input_->viewCamera()).angle, angle);
  wait(50);  // 3.2 s: turning
  EXPECT_EQ(session().events().size(), events);
  EXPECT_NE(view::paperViewOf(input_->viewCamera()).angle, angle);
  wait(60);  // done: recorded once
  ASSERT_EQ(session().events().size(), events + 1);
  const auto* cam = std::get_if<session::CameraEvent>(&session().events().back());
  ASSERT_NE(cam, nullptr);
  EXPECT_NEAR(view::paperViewOf(cam->camera).angle - angle, std::numbers::pi / 6, 1e-3);
  wait(200);
  EXPECT_EQ(session().events().size(), events + 1);
}

TEST_F(PaperModeTest, APageOpensAsItWasLeft) {
  key('p');
  key('r');
  drag({500, 500}, {1000, 450});
  const Vec2 pin = view::pinPixel(1600, 1000);
  drag(pin + Vec2(300, 0), pin + Vec2(300, -150), 20, MouseButton::Right);  // turned, zoomed
  const view::Camera page1 = session().camera();
  key('f');
  wait(40);
  EXPECT_EQ(session().camera(), page1);  // a new page keeps the view
  key('o');
  wait(60);  // upright on page 2
  drag({500, 500}, {1000, 450});
  const view::Camera page2 = session().camera();
  EXPECT_NEAR(view::paperViewOf(page2).angle, 0.0, 1e-9);
  key('b');
  wait(40);
  EXPECT_EQ(session().camera(), page1);  // page 1 as it was left
  EXPECT_EQ(input_->viewCamera(), page1);
  input_->openPage(2);
  EXPECT_EQ(session().camera(), page2);
}

TEST_F(PaperModeTest, ThePageBeneathATurningPageShowsItsCurves) {
  key('p');
  key('r');
  drag({300, 700}, {1300, 650}, 30);  // page 1: a long curve across the page
  key('f');
  wait(40);  // page 2, blank
  // Turning page 2 back to page 1 (leaf back, from the bottom-left corner): where the sheet is
  // lifted, page 1's curve shows, as page 1 will open.
  key('b');
  wait(12);  // mid-turn
  const PaperOverlay overlay = input_->paperOverlay();
  const render::RenderStyle style;
  const document::Document& d = session().document();
  const std::vector<const document::Curve*> page1 = tools::sketchbook::pageCurves(d, 1);
  ASSERT_EQ(page1.size(), 1U);
  const view::Camera seen =
      tools::sketchbook::pageCamera(d, 1, input_->viewCamera()).value_or(input_->viewCamera());
  std::vector<Vec2> truth;
  for (const Vec3& p : page1[0]->points) {
    truth.emplace_back(seen.project(p).head<2>());
  }
  const auto distanceToTruth = [&truth](const Vec2& q) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < truth.size(); ++i) {
      const Vec2 e = truth[i] - truth[i - 1];
      const double t = std::clamp((q - truth[i - 1]).dot(e) / e.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (truth[i - 1] + t * e - q).norm());
    }
    return best;
  };
  std::size_t points = 0;
  for (const PaperShape& shape : overlay.shapes) {
    if (shape.filled || shape.color != style.curveColor) {
      continue;
    }
    for (const Vec2& q : shape.points) {
      EXPECT_LT(distanceToTruth(q), 1e-6);
      ++points;
    }
  }
  EXPECT_GE(points, 2U);  // the turned corner uncovers part of the curve
  wait(40);
  EXPECT_EQ(tools::sketchbook::sketchbookOf(session().document()).current, 1);
}

TEST_F(PaperModeTest, ACurveThatConnectsSettlesWhenItDries) {
  key('p');
  key('r');  // no automatic rotation (its hold would keep the first stroke wet for 4.5 s)
  drag({300, 500}, {800, 500}, 25);
  wait(150);  // 2.4 s: c1 has dried (nothing is recorded for it: it connects to nothing)
  EXPECT_EQ(commandsNamed("ink_dry"), 0U);
  drag({803, 500}, {1300, 510}, 25);                 // from c1's end, on along it
  ASSERT_EQ(session().document().curveCount(), 2U);  // wet: refinable, not yet connected
  wait(40);
  EXPECT_EQ(commandsNamed("ink_dry"), 0U);
  wait(110);  // past its 1.5 s lapse: it settles, and the connection is recorded at once
  EXPECT_EQ(commandsNamed("ink_dry"), 1U);
  ASSERT_EQ(session().document().curveCount(), 1U);
  EXPECT_EQ(session().document().layers[0].curves[0].strokes.size(), 2U);
  wait(100);
  EXPECT_EQ(commandsNamed("ink_dry"), 1U);  // once
}

TEST(ClipToConvex, KeepsThePartsInside) {
  const std::vector<Vec2> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  // Across the square and out, back in and out again.
  const std::vector<std::vector<Vec2>> parts =
      clipToConvex({{-5, 5}, {5, 5}, {15, 5}, {15, 8}, {5, 8}, {5, 20}}, square);
  ASSERT_EQ(parts.size(), 2U);
  ASSERT_EQ(parts[0].size(), 3U);
  EXPECT_LT((parts[0][0] - Vec2(0, 5)).norm(), 1e-12);
  EXPECT_LT((parts[0][2] - Vec2(10, 5)).norm(), 1e-12);
  ASSERT_EQ(parts[1].size(), 3U);
  EXPECT_LT((parts[1][0] - Vec2(10, 8)).norm(), 1e-12);
  EXPECT_LT((parts[1][1] - Vec2(5, 8)).norm(), 1e-12);
  EXPECT_LT((parts[1][2] - Vec2(5, 10)).norm(), 1e-12);
  // The other orientation, a line outside, and a degenerate polygon.
  const std::vector<Vec2> clockwise(square.rbegin(), square.rend());
  EXPECT_EQ(clipToConvex({{-5, 5}, {15, 5}}, clockwise).size(), 1U);
  EXPECT_TRUE(clipToConvex({{-5, -5}, {15, -5}}, square).empty());
  EXPECT_TRUE(clipToConvex({{-5, 5}, {15, 5}}, {{0, 0}, {1, 1}}).empty());
}

TEST(PageFold, FoldsTheCornerAlongTheBisector) {
  // Dragging the bottom-right corner (100, 100) of a 100 x 100 page to (60, 60): the fold is the
  // line x + y = 160, which cuts the border at (60, 100) and (100, 60).
  const PageFold f = foldPage({0, 0}, {100, 100}, {100, 100}, {60, 60});
  ASSERT_EQ(f.lifted.size(), 3U);
  ASSERT_EQ(f.fold.size(), 2U);
  for (const Vec2& p : f.fold) {
    EXPECT_NEAR(p.x() + p.y(), 160, 1e-9);
  }
  // The flap mirrors the corner onto the pointer, and the fold stays.
  bool pointer = false;
  for (const Vec2& p : f.flap) {
    pointer = pointer || (p - Vec2(60, 60)).norm() < 1e-9;
  }
  EXPECT_TRUE(pointer);
  EXPECT_TRUE(foldPage({0, 0}, {100, 100}, {100, 100}, {100, 100}).lifted.empty());
}

}  // namespace
}  // namespace skein::app
