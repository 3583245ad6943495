// The curve graph: loops from sets of curves (order, orientation, named gaps), the loop a new
// curve closes, and its 2D preview.
#include "skein/error.h"
#include "skein/tools/solid/curve_graph.h"
#include "solid_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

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

// The definition of the graph's nodes, written out as a plain scan: each end point joins the
// first node within the tolerance, in the order start, end of each curve, or makes a new one.
CurveGraph scannedGraph(const std::vector<const document::Curve*>& curves, double tolerance) {
  CurveGraph g;
  auto nodeFor = [&g, tolerance](const Vec3& p) {
    for (std::size_t n = 0; n < g.nodes.size(); ++n) {
      if ((g.nodes[n] - p).norm() <= tolerance) {
        return n;
      }
    }
    g.nodes.push_back(p);
    return g.nodes.size() - 1;
  };
  for (const document::Curve* c : curves) {
    CurveGraph::Edge e;
    e.id = c->id;
    e.start = nodeFor(c->points.front());
    e.end = c->closed ? e.start : nodeFor(c->points.back());
    g.edges.push_back(e);
  }
  return g;
}

void expectSameGraph(const CurveGraph& a, const CurveGraph& b, const std::string& what) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << what;
  for (std::size_t n = 0; n < a.nodes.size(); ++n) {
    for (int k = 0; k < 3; ++k) {  // the same bits (NaN too)
      EXPECT_TRUE(a.nodes[n][k] == b.nodes[n][k] ||
                  (std::isnan(a.nodes[n][k]) && std::isnan(b.nodes[n][k])))
          << what << ": node " << n;
    }
  }
  ASSERT_EQ(a.edges.size(), b.edges.size()) << what;
  for (std::size_t e = 0; e < a.edges.size(); ++e) {
    EXPECT_EQ(a.edges[e].id, b.edges[e].id) << what << ": edge " << e;
    EXPECT_EQ(a.edges[e].start, b.edges[e].start) << what << ": edge " << e;
    EXPECT_EQ(a.edges[e].end, b.edges[e].end) << what << ": edge " << e;
  }
}

// buildCurveGraph (a hash grid over the nodes) gives exactly the graph of the plain scan, on
// 2,000 curves whose ends crowd into clusters of about the tolerance (so that an end often has
// several nodes within reach and the first one must win), with ends exactly on the tolerance,
// exact repeats, closed curves, far-away and non-finite points, and tolerances 0 and infinity.
TEST(CurveGraph, TheHashedGraphIsThePlainScansGraph) {
  std::mt19937 random(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr double kTolerance = 0.01;
  std::vector<Vec3> centres;
  for (int k = 0; k < 300; ++k) {
    centres.emplace_back(unit(random), unit(random), unit(random));
  }
  auto near = [&](double spread) {
    const Vec3& c = centres[static_cast<std::size_t>(random() % centres.size())];
    return Vec3(c + spread * Vec3(unit(random), unit(random), unit(random)));
  };
  std::vector<document::Curve> curves(2000);
  for (std::size_t k = 0; k < curves.size(); ++k) {
    document::Curve& c = curves[k];
    c.id = "c" + std::to_string(k);
    const Vec3 a = near(1.5 * kTolerance);
    Vec3 b = near(1.5 * kTolerance);
    switch (k % 10) {
      case 0:
        b = a + Vec3(kTolerance, 0, 0);  // an end exactly the tolerance from the other
        break;
      case 1:
        b = curves[k / 2].points.front();  // an exact repeat of an earlier end
        break;
      case 2:
        c.closed = true;
        break;
      default:
        break;
    }
    c.points = {a, 0.5 * (a + b) + Vec3(0, 0.3, 0), b};
  }
  curves[7].points.back() = Vec3(1e300, 0, 0);  // far beyond the grid's range
  curves[8].points.front() = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  curves[9].points.back() = Vec3(1e300, 0, 0);  // joins curve 7's far end
  std::vector<const document::Curve*> list;
  for (const document::Curve& c : curves) {
    list.push_back(&c);
  }
  for (const double tolerance :
       {kTolerance, 0.5 * kTolerance, 4.0 * kTolerance, 0.0, -1.0,
        std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    const CurveGraph hashed = buildCurveGraph(list, tolerance);
    const CurveGraph scanned = scannedGraph(list, tolerance);
    expectSameGraph(hashed, scanned, "tolerance " + std::to_string(tolerance));
    if (tolerance == kTolerance) {
      // The clusters join ends: far fewer nodes than the 4,000 ends, far more than one.
      EXPECT_LT(hashed.nodes.size(), 3000U);
      EXPECT_GT(hashed.nodes.size(), 300U);
    }
  }
}

}  // namespace
}  // namespace skein::tools::solid
