// The virtual sketchbook through the session: flip, tear and leaf through pages of ink curves,
// with undo, redo, replay and the document's and the book's invariants checked after every event;
// curves of other pages are hidden from the gestures.
#include "skein/error.h"
#include "skein/session/session.h"
#include "skein/tools/gestures/gesture_recognizer.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/sketchbook/sketchbook.h"
#include "skein/view/paper_view.h"

#include "tools/gestures/gesture_corpus.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::tools::sketchbook {
namespace {

view::PaperView paper() {
  view::PaperView v;
  v.scale = 200.0;
  v.width = 1600;
  v.height = 1000;
  return v;
}

// An ink stroke along a page arc centred at `centre` (page units), 120 samples 5 ms apart.
session::StrokeEvent inkArc(const Vec2& centre, std::optional<double> atMs,
                            const std::string& tool = "ink") {
  session::StrokeEvent e;
  e.tool = tool;
  e.options = {{"point", {0, 0, 0}}};
  e.atMs = atMs;
  for (int i = 0; i < 120; ++i) {
    const double a = std::numbers::pi * (0.25 + 0.5 * i / 119.0);
    const Vec2 page = centre + Vec2(std::cos(a), std::sin(a) - 0.8);
    e.stroke.points.push_back({view::pageToPixel(paper(), page), 5.0 * i, 1.0});
  }
  return e;
}

session::CommandEvent command(const std::string& name,
                              nlohmann::json args = nlohmann::json::object(),
                              std::optional<double> atMs = std::nullopt) {
  return session::CommandEvent{name, std::move(args), atMs};
}

// Applies the event and checks every invariant.
void apply(session::Session& s, const session::Event& e) {
  s.apply(e);
  s.document().validate();
  validateSketchbook(s.document());
}

session::Session paperSession() {
  session::Session s(session::SceneSpec{});
  apply(s, session::CameraEvent{view::paperCamera(paper()), 0.0});
  return s;
}

Sketchbook book(const session::Session& s) {
  return sketchbookOf(s.document());
}

TEST(Sketchbook, FlipSavesThePageAndOpensANewOne) {
  session::Session s = paperSession();
  EXPECT_EQ(book(s), Sketchbook{});  // page 1, before any command
  apply(s, inkArc({0, 0}, 1000.0));
  ASSERT_NE(s.document().toolState.get<ink::WetCurve>(ink::kWetCurveKey), nullptr);
  apply(s, command("page_flip", nlohmann::json::object(), 1500.0));
  EXPECT_EQ(book(s).pages, (std::vector<int>{1, 2}));
  EXPECT_EQ(book(s).current, 2);
  const document::Curve& c1 = s.document().layers[0].curves[0];
  ASSERT_NE(c1.data.get<int>(kPageKey), nullptr);
  EXPECT_EQ(*c1.data.get<int>(kPageKey), 1);
  EXPECT_EQ(c1.data.get<ink::StrokeCurves>(ink::kStrokeCurvesKey), nullptr);  // dried
  EXPECT_EQ(s.document().toolState.get<ink::WetCurve>(ink::kWetCurveKey), nullptr);
  EXPECT_EQ(hiddenCurves(s.document()), (std::vector<document::Id>{"c1"}));
  // A stroke on the new page: a new curve there, not a refinement of the one on page 1.
  apply(s, inkArc({0, 0}, 1600.0));
  ASSERT_EQ(s.document().curveCount(), 2U);
  EXPECT_EQ(pageCurves(s.document(), 2).size(), 1U);
  EXPECT_EQ(pageCurves(s.document(), 2)[0]->id, "c2");
  // Undo the stroke and the flip: page 1 is open again, its curve unstamped and wet.
  apply(s, command("undo"));
  apply(s, command("undo"));
  EXPECT_EQ(book(s), Sketchbook{});
  EXPECT_EQ(s.document().layers[0].curves[0].data.get<int>(kPageKey), nullptr);
  EXPECT_NE(s.document().toolState.get<ink::WetCurve>(ink::kWetCurveKey), nullptr);
  apply(s, command("redo"));
  EXPECT_EQ(book(s).current, 2);
}

TEST(Sketchbook, LeafThroughPagesBackAndForthAndByNumber) {
  session::Session s = paperSession();
  apply(s, inkArc({0, 0}, 1000.0));  // c1 on page 1
  apply(s, command("page_flip"));
  apply(s, inkArc({1, 0}, 5000.0));  // c2 on page 2
  apply(s, command("page_flip"));
  apply(s, inkArc({-1, 0}, 9000.0));  // c3 on page 3
  apply(s, command("page_flip"));     // page 4, blank
  EXPECT_EQ(book(s).pages, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(hiddenCurves(s.document()), (std::vector<document::Id>{"c1", "c2", "c3"}));
  // Back from the blank page: it is dropped, page 3 opens.
  apply(s, command("page_leaf", {{"direction", "back"}}));
  EXPECT_EQ(book(s).pages, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(book(s).current, 3);
  EXPECT_EQ(hiddenCurves(s.document()), (std::vector<document::Id>{"c1", "c2"}));
  apply(s, command("page_leaf", {{"direction", "back"}}));
  apply(s, command("page_leaf", {{"direction", "back"}}));
  EXPECT_EQ(book(s).current, 1);
  EXPECT_EQ(hiddenCurves(s.document()), (std::vector<document::Id>{"c2", "c3"}));
  apply(s, command("page_leaf", {{"page", 3}}));
  EXPECT_EQ(book(s).current, 3);
  apply(s, command("undo"));  // undo steps back through the book too
  EXPECT_EQ(book(s).current, 1);
  // Flip in the middle of the book: the next page opens (no new page).
  apply(s, command("page_flip"));
  EXPECT_EQ(book(s).current, 2);
  EXPECT_EQ(book(s).pages, (std::vector<int>{1, 2, 3}));
  // A curve drawn on a page opened again belongs to it, and keeps it when the book moves on.
  apply(s, inkArc({0, 1}, 20000.0));
  apply(s, command("page_leaf", {{"page", 1}}));
  EXPECT_EQ(pageCurves(s.document(), 2).size(), 2U);
  EXPECT_EQ(book(s).nextNumber, 5);  // numbers are never reused
}

TEST(Sketchbook, TearRemovesThePageAndItsCurvesAndUndoRestoresThem) {
  session::Session s = paperSession();
  apply(s, inkArc({0, 0}, 1000.0));
  apply(s, command("page_flip"));
  apply(s, inkArc({1, 0}, 5000.0));
  apply(s, inkArc({-1, 1}, 9000.0));
  const document::Document before = s.document();
  apply(s, command("page_tear"));
  EXPECT_EQ(s.document().curveCount(), 1U);
  EXPECT_EQ(book(s).pages, (std::vector<int>{1, 3}));  // a new blank page after page 1
  EXPECT_EQ(book(s).current, 3);
  EXPECT_EQ(s.document().toolState.get<ink::WetCurve>(ink::kWetCurveKey), nullptr);
  apply(s, command("undo"));
  EXPECT_EQ(s.document(), before);  // the page, its curves and the wet curve are back
  apply(s, command("redo"));
  EXPECT_EQ(s.document().curveCount(), 1U);
  // Tearing a page in the middle opens the page after it.
  apply(s, command("undo"));
  apply(s, command("page_leaf", {{"page", 1}}));
  apply(s, command("page_flip"));  // back to page 2
  apply(s, command("page_flip"));  // a new page 3
  apply(s, inkArc({0, 0}, 15000.0));
  apply(s, command("page_leaf", {{"page", 2}}));
  apply(s, command("page_tear"));
  EXPECT_EQ(book(s).pages, (std::vector<int>{1, 3}));
  EXPECT_EQ(book(s).current, 3);
  EXPECT_EQ(pageCurves(s.document(), 3).size(), 1U);
}

TEST(Sketchbook, BadCommandsAreClearErrorsAndChangeNothing) {
  session::Session s = paperSession();
  auto rejects = [&s](const session::CommandEvent& e, const std::string& text) {
    const document::Document before = s.document();
    const std::size_t events = s.events().size();
    try {
      s.apply(e);
      ADD_FAILURE() << e.name << " was accepted";
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(text), std::string::npos) << err.what();
    }
    EXPECT_EQ(s.document(), before);
    EXPECT_EQ(s.events().size(), events);
  };
  rejects(command("page_flip"), "blank");
  rejects(command("page_tear"), "blank");
  apply(s, inkArc({0, 0}, 1000.0));
  apply(s, command("page_flip"));
  rejects(command("page_leaf", {{"page", 7}}), "no page 7; the sketchbook's pages are 1, 2");
  rejects(command("page_leaf", {{"page", 2}}), "open already");
  rejects(command("page_leaf", {{"direction", "forward"}}), "last page");
  rejects(command("page_leaf", {{"direction", "sideways"}}), R"("back" or "forward")");
  rejects(command("page_leaf"), R"({"page": N} or)");
  rejects(command("page_leaf", {{"page", 1}, {"direction", "back"}}), R"({"page": N} or)");
  rejects(command("page_leaf", {{"pages", 1}}), "pages");
  rejects(command("paper_auto_rotate", {{"on", "yes"}}), "true or false");
  apply(s, command("page_leaf", {{"page", 1}}));
  rejects(command("page_leaf", {{"direction", "back"}}), "first page");
  session::StrokeEvent stroke = inkArc({0, 0}, 90000.0, "sketchbook");
  stroke.options = nlohmann::json::object();
  EXPECT_THROW(s.apply(stroke), InputError);
}

TEST(Sketchbook, ReplayGivesTheSameDocument) {
  session::Session s = paperSession();
  apply(s, inkArc({0, 0}, 1000.0));
  apply(s, command("page_flip", nlohmann::json::object(), 1200.0));
  apply(s, inkArc({1, 0}, 5000.0));
  apply(s, command("paper_auto_rotate", {{"on", false}}, 6000.0));
  apply(s, command("page_leaf", {{"direction", "back"}}, 6500.0));
  apply(s, command("page_tear", nlohmann::json::object(), 7000.0));
  apply(s, command("undo"));
  session::Session replayed(session::SceneSpec{});
  replayed.applyAll(s.events());
  EXPECT_EQ(replayed.document(), s.document());
  EXPECT_FALSE(book(replayed).autoRotate);
}

TEST(Sketchbook, StrokesDoNotOversketchCurvesOfOtherPages) {
  for (const bool flipped : {false, true}) {
    session::Session s = paperSession();
    apply(s, inkArc({0, 0}, 1000.0, "auto"));
    apply(s, command("ink_dry", nlohmann::json::object(), 2000.0));
    if (flipped) {
      apply(s, command("page_flip", nlohmann::json::object(), 2500.0));
    }
    // The same arc again, long after: an oversketch of c1 on its page, a new curve on another.
    apply(s, inkArc({0, 0}, 20000.0, "auto"));
    EXPECT_EQ(s.document().curveCount(), flipped ? 2U : 1U) << s.timings().back().outcome.detail;
  }
}

TEST(Sketchbook, EachPageKeepsTheViewItWasLeftIn) {
  session::Session s = paperSession();
  apply(s, inkArc({0, 0}, 1000.0));
  view::PaperView turned = paper();
  turned.angle = 0.5;
  turned.scale = 300.0;
  apply(s, session::CameraEvent{view::paperCamera(turned), 1500.0});
  apply(s, command("page_flip", nlohmann::json::object(), 2000.0));  // page 1 left turned
  apply(s, session::CameraEvent{view::paperCamera(paper()), 2500.0});
  EXPECT_FALSE(currentPageCamera(s.document(), s.camera()));  // page 2 was never left
  apply(s, inkArc({1, 0}, 3000.0));
  apply(s, command("page_leaf", {{"direction", "back"}}, 4000.0));  // page 2 left upright
  const std::optional<view::Camera> back = currentPageCamera(s.document(), s.camera());
  ASSERT_TRUE(back);
  EXPECT_NEAR(view::paperViewOf(*back).angle, 0.5, 1e-12);
  EXPECT_NEAR(view::paperViewOf(*back).scale, 300.0, 1e-9);
  apply(s, session::CameraEvent{*back, 4100.0});
  apply(s, command("page_leaf", {{"page", 2}}, 5000.0));
  EXPECT_NEAR(view::paperViewOf(*currentPageCamera(s.document(), s.camera())).angle, 0.0, 1e-12);
  // A page left in a perspective view keeps the view it had; a torn page's view goes.
  apply(s, command("page_tear", nlohmann::json::object(), 6000.0));
  EXPECT_FALSE(book(s).views.contains(2));
  EXPECT_TRUE(book(s).views.contains(1));
}

// The first corpus stroke of a gesture class, its bounding box centred at `centre`.
document::Stroke gestureAt(const std::string& label, const Vec2& centre) {
  document::Stroke s = gestures::corpus::generateClass(label).front().stroke;
  Vec2 lo = s.points.front().position;
  Vec2 hi = lo;
  for (const auto& p : s.points) {
    lo = lo.cwiseMin(p.position);
    hi = hi.cwiseMax(p.position);
  }
  for (auto& p : s.points) {
    p.position += centre - 0.5 * (lo + hi);
  }
  return s;
}

TEST(Sketchbook, GesturesDoNotSeeCurvesOfOtherPages) {
  for (const bool flipped : {false, true}) {
    session::Session s = paperSession();
    apply(s, inkArc({0, 0}, 1000.0, "auto"));
    if (flipped) {
      apply(s, command("page_flip"));
    }
    // A small lasso on the arc's top, where page (0, 0.2) is.
    session::StrokeEvent lasso;
    lasso.tool = "auto";
    lasso.options = {{"point", {0, 0, 0}}};
    lasso.atMs = 20000.0;
    lasso.stroke = gestureAt("lasso", view::pageToPixel(paper(), {0, 0.2}));
    apply(s, lasso);
    ASSERT_EQ(s.timings().back().outcome.gesture, "lasso");
    const bool selected = s.document().toolState.find("auto.selection") != nullptr;
    EXPECT_EQ(selected, !flipped) << s.timings().back().outcome.detail;
  }
}

}  // namespace
}  // namespace skein::tools::sketchbook
