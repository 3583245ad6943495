// SecondSkin's stroke context (tools/shell/shell_context.h): snapping to curve end points and
// edges seen in a camera, the heights inherited from them, and the breadth-first height through
// the curve graph, against values worked out by hand.
#include "skein/tools/shell/shell_context.h"

#include "skein/mesh/primitives.h"
#include "tools/shell/shell_test_scene.h"

#include <gtest/gtest.h>

#include <memory>

namespace skein::tools::shell {
namespace {

using testing::kCamera;  // the unit sphere seen from 6 units away, 640 x 480

using testing::curveThrough;

Vec2 pixelOf(const Vec3& p) {
  return kCamera.project(p).head<2>();
}

TEST(ShellContext, AStrokeEndSnapsToTheNearestCurveEndPointFirst) {
  const scene::RayScene empty;
  // A horizontal curve from (-1, 0, 0) to (1, 0, 0), and another curve whose end is near.
  const document::Curve a = curveThrough("c1", {{-1, 0, 0}, {0, 0, 0}, {1, 0, 0}});
  const document::Curve b = curveThrough("c2", {{1.02, 0.02, 0}, {1.5, 1, 0}});
  const std::vector<const document::Curve*> curves = {&a, &b};
  // 3 px from a's end, and about as near b's end: the nearer end wins.
  const Vec2 near = pixelOf({1, 0, 0}) + Vec2(-3, 0);
  const std::optional<Anchor> snapped = snapToCurves(near, curves, kCamera, empty, {});
  ASSERT_TRUE(snapped);
  EXPECT_EQ(snapped->curve, "c1");
  EXPECT_TRUE(snapped->atEnd);
  EXPECT_LT((snapped->point - Vec3(1, 0, 0)).norm(), 1e-12);
  EXPECT_NEAR(snapped->pixels, 3.0, 1e-9);
  // Nothing within the tolerance: no anchor.
  EXPECT_FALSE(snapToCurves(pixelOf({0, 2, 0}), curves, kCamera, empty, {}));
}

TEST(ShellContext, AStrokeEndNearAnEdgeSnapsOntoTheEdge) {
  const scene::RayScene empty;
  const document::Curve a = curveThrough("c1", {{-1, 0, 0}, {1, 0, 0}});
  const std::vector<const document::Curve*> curves = {&a};
  // 5 px above the point at x = 0.25 on the edge (the camera looks straight at the curve, so the
  // pixel fraction along the edge is the world fraction).
  const Vec2 above = pixelOf({0.25, 0, 0}) + Vec2(0, -5);
  const std::optional<Anchor> snapped = snapToCurves(above, curves, kCamera, empty, {});
  ASSERT_TRUE(snapped);
  EXPECT_FALSE(snapped->atEnd);
  EXPECT_LT((snapped->point - Vec3(0.25, 0, 0)).norm(), 1e-9);
  EXPECT_NEAR(snapped->pixels, 5.0, 1e-9);
  // A tolerance of 4 px does not reach it.
  EXPECT_FALSE(snapToCurves(above, curves, kCamera, empty, ContextOptions{4.0}));
}

TEST(ShellContext, AnAnchorInheritsTheCurvesHeight) {
  scene::RayScene sphere;
  sphere.add(std::make_shared<mesh::TriangleMesh>(mesh::sphere({1.0, Vec3::Zero(), 96})));
  // A curve 0.5 above the unit sphere (on the sphere of radius 1.5) without height data: the
  // height is the distance to the base geometry.
  document::Curve ring = curveThrough("c1", {{-1.5, 0, 0}, {0, 0, 1.5}, {1.5, 0, 0}});
  const std::vector<const document::Curve*> curves = {&ring};
  std::optional<Anchor> a = snapToCurves(pixelOf({1.5, 0, 0}), curves, kCamera, sphere, {});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->height, 0.5, 2e-3);  // the tessellated sphere is a little inside the true one
  // With per-point heights, the edge point's height is interpolated.
  ring.data.set("shell.heights",
                document::makeData("shell.heights", std::vector<double>{0.2, 0.4, 0.6}));
  const Vec3 quarter = 0.25 * Vec3(0, 0, 1.5) + 0.75 * Vec3(1.5, 0, 0);
  a = snapToCurves(pixelOf(quarter) + Vec2(0, 2), curves, kCamera, sphere, {});
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->atEnd);
  // The camera foreshortens the edge, so the fraction is the projected one: check consistency
  // of point and height instead of a fixed fraction.
  const double f = (a->point - Vec3(0, 0, 1.5)).norm() / (Vec3(1.5, 0, 0) - Vec3(0, 0, 1.5)).norm();
  EXPECT_NEAR(a->height, 0.4 + 0.2 * f, 1e-9);
  // A single height applies everywhere.
  document::Curve flat = curveThrough("c2", {{-1, 2, 0}, {1, 2, 0}});
  flat.data.set("shell.height", document::makeData("shell.height", 0.7));
  EXPECT_DOUBLE_EQ(curveHeightAt(flat, 0, 0.5, sphere), 0.7);
}

TEST(ShellContext, TheGraphHeightWeighsAnchorsInverselyByTheEdgesTraversed) {
  // A chain a - x - y - b with a at height 1 and b at height 4: from x, a is 1 edge away and b 2
  // edges: (1 * 1 + 4 / 2) / (1 + 1 / 2) = 2.
  const std::vector<std::vector<std::size_t>> chain = {{1}, {0, 2}, {1, 3}, {2}};
  const std::vector<std::optional<double>> known = {1.0, std::nullopt, std::nullopt, 4.0};
  EXPECT_DOUBLE_EQ(*graphHeight(chain, known, 1), 2.0);
  EXPECT_DOUBLE_EQ(*graphHeight(chain, known, 2), (1.0 / 2 + 4.0) / 1.5);
  EXPECT_DOUBLE_EQ(*graphHeight(chain, known, 0), 1.0);  // an anchor is its own height
  // The search stops at anchors: behind a (node 4 hanging off a) is not reached from x.
  const std::vector<std::vector<std::size_t>> past = {{1, 4}, {0, 2}, {1, 3}, {2}, {0}};
  const std::vector<std::optional<double>> knownPast = {1.0, std::nullopt, std::nullopt, 4.0,
                                                        100.0};
  EXPECT_DOUBLE_EQ(*graphHeight(past, knownPast, 1), 2.0);
  // No anchor reachable: nothing.
  const std::vector<std::vector<std::size_t>> apart = {{1}, {0}, {}};
  EXPECT_FALSE(graphHeight(apart, {std::nullopt, std::nullopt, 3.0}, 0));
  EXPECT_THROW(graphHeight(apart, {std::nullopt}, 0), std::invalid_argument);
}

TEST(ShellContext, TheCurveGraphsAnchorsAreTheSettledEnds) {
  // A chain of curves along x: k from 0 to 1 (settled, height 0.3), p from 1 to 2 and q from 2 to
  // 3 (guessed ends), r from 3 to (3, 1) (settled, height 0.6). Nodes: 0, 1, 2, 3, (3, 1).
  const scene::RayScene empty;
  document::Curve k = curveThrough("k", {{0, 0, 0}, {1, 0, 0}});
  document::Curve p = curveThrough("p", {{1, 0, 0}, {2, 0, 0}});
  document::Curve q = curveThrough("q", {{2, 0, 0}, {3, 0, 0}});
  document::Curve r = curveThrough("r", {{3, 0, 0}, {3, 1, 0}});
  k.data.set("shell.height", document::makeData("shell.height", 0.3));
  r.data.set("shell.height", document::makeData("shell.height", 0.6));
  for (document::Curve* c : {&p, &q}) {
    c->data.set("shell.height", document::makeData("shell.height", 0.9));
  }
  const HeightGraph g = curveHeightGraph(
      {{&k, true, true}, {&p, false, false}, {&q, false, false}, {&r, true, true}}, 1e-6, empty);
  ASSERT_EQ(g.graph.nodes.size(), 5U);
  // Node 1 is k's settled end (0.3) although p's guessed end meets it; node 2 has no height.
  EXPECT_EQ(g.heights[1], std::optional<double>(0.3));
  EXPECT_FALSE(g.heights[2]);
  EXPECT_EQ(g.heights[3], std::optional<double>(0.6));
  // From node 2 the search reaches node 1 and node 3, one edge each: (0.3 + 0.6) / 2.
  EXPECT_DOUBLE_EQ(*graphHeight(g.adjacency, g.heights, 2), 0.45);
  // With q's far end settled instead of r, node 3 has q's height there.
  const HeightGraph h = curveHeightGraph(
      {{&k, true, true}, {&p, false, false}, {&q, false, true}, {&r, false, false}}, 1e-6, empty);
  EXPECT_EQ(h.heights[3], std::optional<double>(0.9));
  EXPECT_FALSE(h.heights[4]);
  EXPECT_DOUBLE_EQ(*graphHeight(h.adjacency, h.heights, 4), 0.9);
}

}  // namespace
}  // namespace skein::tools::shell
