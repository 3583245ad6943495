// The curve graph: loops from sets of curves (order, orientation, named gaps), the loop a new
// curve closes, and its 2D preview.
#include "skein/error.h"
#include "skein/tools/solid/curve_graph.h"
#include "solid_test_util.h"

#include <gtest/gtest.h>

namespace skein::tools::solid {
namespace {

using testing::addCurve;
using testing::line;

// A unit square on layer "base" drawn as 4 curves in a shuffled order, one reversed:
// c1 = (0,0)-(1,0), c2 = (0,1)-(1,1) (reversed along the loop), c3 = (1,0)-(1,1),
// c4 = (0,1)-(0,0).
document::Document square() {
  document::Document doc;
  doc.addLayer("base");
  addCurve(doc, "base", line({0, 0, 0}, {1, 0, 0}));
  addCurve(doc, "base", line({0, 1, 0}, {1, 1, 0}));
  addCurve(doc, "base", line({1, 0, 0}, {1, 1, 0}));
  addCurve(doc, "base", line({0, 1, 0}, {0, 0, 0}));
  return doc;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CurveGraph, LoopOfAShuffledSquareIsOrderedAndOriented) {
  const document::Document doc = square();
  const CurveLoop loop = loopOf(doc, {"c1", "c2", "c3", "c4"});
  const CurveLoop expected{{{"c1", false}, {"c3", false}, {"c2", true}, {"c4", false}}};
  EXPECT_EQ(loop, expected);
  const std::vector<Polyline3> p = loopPolylines(doc, loop);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(p[k].back(), p[(k + 1) % 4].front()) << k;
  }
}

TEST(CurveGraph, EndsWithinTheToleranceConnect) {
  document::Document doc;
  doc.addLayer("base");
  addCurve(doc, "base", line({0, 0, 0}, {1, 0, 0}));
  addCurve(doc, "base", line({1.005, 0, 0}, {0.5, 1, 0}));
  addCurve(doc, "base", line({0.5, 1, 0}, {0, 0.004, 0}));
  EXPECT_EQ(loopOf(doc, {"c1", "c2", "c3"}).curves.size(), 3u);  // default: 1 % of 1.118
  EXPECT_NE(messageOf([&doc] {
              loopOf(doc, {"c1", "c2", "c3"}, 0.001);
            }).find("0.004 away"),
            std::string::npos);
}

TEST(CurveGraph, AnOpenLoopNamesTheGap) {
  document::Document doc = square();
  addCurve(doc, "base", line({1, 0, 0}, {1, 0.8, 0}));  // c5 stops short of (1, 1)
  const std::string m = messageOf([&doc] { loopOf(doc, {"c1", "c5", "c2", "c4"}); });
  EXPECT_NE(m.find("end of curve 'c5'"), std::string::npos) << m;
  EXPECT_NE(m.find("0.2 away"), std::string::npos) << m;
  EXPECT_NE(m.find("'c2'"), std::string::npos) << m;
}

TEST(CurveGraph, RejectsUnknownRepeatedBranchingAndSplitLoops) {
  document::Document doc = square();
  EXPECT_NE(messageOf([&doc] { loopOf(doc, {"c1", "c9"}); }).find("c9"), std::string::npos);
  EXPECT_NE(messageOf([&doc] { loopOf(doc, {"c1", "c1"}); }).find("twice"), std::string::npos);
  EXPECT_THROW(loopOf(doc, {}), InputError);
  EXPECT_THROW(loopOf(doc, {"c1"}), InputError);  // an open curve alone
  // A diagonal makes a junction of three.
  addCurve(doc, "base", line({0, 0, 0}, {1, 1, 0}));
  EXPECT_NE(messageOf([&doc] {
              loopOf(doc, {"c1", "c2", "c3", "c4", "c5"});
            }).find("meet at"),
            std::string::npos);
  // Two separate triangles.
  document::Document two;
  two.addLayer("base");
  for (double x : {0.0, 5.0}) {
    addCurve(two, "base", line({x, 0, 0}, {x + 1, 0, 0}));
    addCurve(two, "base", line({x + 1, 0, 0}, {x, 1, 0}));
    addCurve(two, "base", line({x, 1, 0}, {x, 0, 0}));
  }
  EXPECT_NE(messageOf([&two] {
              loopOf(two, {"c1", "c2", "c3", "c4", "c5", "c6"}, 0.01);
            }).find("more than one"),
            std::string::npos);
}

TEST(CurveGraph, ACurveClosedOnItselfIsALoopOfOne) {
  document::Document doc;
  doc.addLayer("base");
  addCurve(doc, "base", testing::circleArc(1.0, 0.0, 0.0, 2.0 * std::numbers::pi, 32));
  EXPECT_EQ(loopOf(doc, {"c1"}), (CurveLoop{{{"c1", false}}}));
}

TEST(CurveGraph, TheLoopANewCurveCloses) {
  document::Document doc;
  doc.addLayer("base");
  // A U of three curves, and an unrelated curve.
  addCurve(doc, "base", line({5, 5, 0}, {6, 6, 0}));
  addCurve(doc, "base", line({0, 1, 0}, {0, 0, 0}));
  addCurve(doc, "base", line({1, 0, 0}, {0, 0, 0}));
  addCurve(doc, "base", line({1, 0, 0}, {1, 1, 0}));
  document::Curve closing;
  closing.id = doc.peekId(document::ItemKind::Curve);
  closing.points = line({1, 1, 0}, {0, 1, 0});
  const std::optional<CurveLoop> loop = loopClosedBy(doc, closing);
  ASSERT_TRUE(loop);
  const CurveLoop expected{{{"c5", false}, {"c2", false}, {"c3", true}, {"c4", false}}};
  EXPECT_EQ(*loop, expected);
  const std::vector<Polyline3> p = loopPolylines(doc, *loop, &closing);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(p[k].back(), p[(k + 1) % 4].front()) << k;
  }
  // Its preview: the loop's points as the camera sees them, closed.
  const view::Camera cam =
      view::Camera::lookAt({0.5, 0.5, 5}, {0.5, 0.5, 0}, {0, 1, 0}, 40, 640, 480);
  const geometry::Polyline2 preview = loopPreview(p, cam);
  ASSERT_EQ(preview.size(), 4u * 3u + 1u);
  EXPECT_EQ(preview.front(), preview.back());
  EXPECT_LT((preview[1] - cam.project({0.5, 1, 0}).head<2>()).norm(), 1e-9);

  document::Curve dangling;
  dangling.id = closing.id;
  dangling.points = line({1, 1, 0}, {0.5, 2, 0});
  EXPECT_FALSE(loopClosedBy(doc, dangling));
  document::Curve ring;
  ring.id = closing.id;
  ring.points = testing::circleArc(1.0, 0.0, 0.0, 2.0 * std::numbers::pi, 32);
  EXPECT_EQ(loopClosedBy(doc, ring), (CurveLoop{{{closing.id, false}}}));
}

}  // namespace
}  // namespace skein::tools::solid
