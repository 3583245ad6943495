// The shell tool's context across layers, on documents built by hand: heights h_i from the layers
// above the base (Sec. 3.2), the breadth-first height through the document's curve graph
// (Sec. 4.1.1), and the occluding contours of a sketched volume on a lower layer. Each is checked
// against geometry or heights worked out independently of the code.
#include "skein/cache/derived_cache.h"
#include "skein/mesh/primitives.h"
#include "skein/scene/ray_scene.h"
#include "skein/session/session.h"
#include "skein/tools/shell/shell_scene.h"
#include "skein/tools/shell/shell_tool.h"

#include "support/session_builders.h"
#include "tools/shell/shell_test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace skein::tools::shell {
namespace {
// A namespace of its own: a unity batch (cmake/unity.cmake) compiles this file with other
// tests whose helpers have the same names.
namespace shell_layers {

// The unit sphere's silhouette is a circle of about 111 px around the centre of the view.
const view::Camera kCamera = view::Camera::lookAt({0, 0, 6}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
const Vec2 kCentre(320, 240);

document::SceneMesh sphereMesh(const document::Id& id, double radius) {
  document::SceneMesh m;
  m.id = id;
  m.source = "builtin:sphere";
  m.mesh = std::make_shared<mesh::TriangleMesh>(mesh::sphere({radius, Vec3::Zero(), 96}));
  return m;
}

Vec2 pixelOf(const Vec3& p) {
  return kCamera.project(p).head<2>();
}

std::vector<Vec2> line(const Vec2& a, const Vec2& b, int n = 30) {
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) {
    out.emplace_back(a + (b - a) * i / n);
  }
  return out;
}

// Reads a stroke into layer `drawing` against `base` of `doc`, with `cache` for that document
// (visibility is part of its keys; the test changes nothing else between strokes).
ShellStrokeResult readStroke(const document::Document& doc, const std::string& base,
                             const std::string& drawing, const std::vector<Vec2>& pixels,
                             const ShellToolOptions& options, cache::DerivedCache& cache) {
  const scene::RayScene all;
  const ToolContext context{doc, all, kCamera, cache, std::nullopt, base};
  StageTimes stages;
  return readShellStroke(context, pixels, drawing, options, ShellModifiers{}, stages);
}

TEST(ShellLayers, AShellProjectionOverAnUpperShellTakesItsHeight) {
  // The unit sphere on the base layer, a sphere of radius 1.3 on the layer above it (the armour),
  // drawing on a third layer against the bottom one. A straight stroke across the view whose ends
  // lie between the two silhouettes (111 and 146 px): d_1 = d_n = 0.16, but its rays meet the
  // armour first, 0.3 above the base, so h_i = 0.3 is the constant height and the curve lies on
  // the armour.
  document::Document doc;
  doc.addLayer("body").meshes.push_back(sphereMesh("m1", 1.0));
  doc.addLayer("armour").meshes.push_back(sphereMesh("m2", 1.3));
  doc.addLayer("shell");
  ShellToolOptions options;
  options.forceType = CurveType::ShellProjection;
  const std::vector<Vec2> pixels = line(kCentre + Vec2(-130, 10), kCentre + Vec2(130, 10));
  cache::DerivedCache cache;
  const ShellStrokeResult result = readStroke(doc, "body", "shell", pixels, options, cache);
  ASSERT_EQ(result.pieces.size(), 1U);
  const InferredCurve& c = result.pieces[0].curve;
  EXPECT_EQ(c.type, CurveType::ShellProjection);
  EXPECT_NEAR(c.height, 0.3, 3e-3);
  for (const Vec3& p : c.points) {
    EXPECT_NEAR(p.norm(), 1.3, 1e-2);  // 0.3 % of the base's diagonal (tessellation, field)
  }
  // Hidden, the armour is no reference: the height is max(d_1, d_n) again, the curve below it.
  doc.layer("armour").visible = false;
  const ShellStrokeResult hidden = readStroke(doc, "body", "shell", pixels, options, cache);
  EXPECT_LT(hidden.pieces[0].curve.height, 0.2);
  // Against the armour as the base, nothing is above: the ends' distance to it decides.
  doc.layer("armour").visible = true;
  const ShellStrokeResult onArmour = readStroke(doc, "armour", "shell", pixels, options, cache);
  EXPECT_LT(onArmour.pieces[0].curve.height, 0.05);
}

TEST(ShellLayers, TheSessionsStrokesSeeTheUpperShellUntilItIsHidden) {
  // The same two spheres through the session: the armour's layer above the base layer "body",
  // drawing on "shell". Hiding the armour (a command, not an edit of the geometry) is seen by
  // the next stroke; showing it again brings its height back.
  session::SceneSpec spec;
  spec.layers.push_back(
      {"body", {{"builtin:sphere", {{"radius", 1.0}, {"resolution", 64}}, Mat4::Identity()}}});
  spec.layers.push_back(
      {"armour", {{"builtin:sphere", {{"radius", 1.3}, {"resolution", 64}}, Mat4::Identity()}}});
  session::Session s(spec);
  const auto command = [](const std::string& name, nlohmann::json args) {
    return session::CommandEvent{name, std::move(args)};
  };
  s.applyAll({session::CameraEvent{kCamera}, command("add_layer", {{"layer", "shell"}}),
              command("set_drawing_layer", {{"layer", "shell"}}),
              command("set_base_layer", {{"layer", "body"}})});
  // Three strokes far enough apart (40 px and more) not to snap to each other, their ends
  // between the two silhouettes.
  const auto stroke = [](double x, double y) {
    return skein::testing::strokeThrough(line(kCentre + Vec2(-x, y), kCentre + Vec2(x, y)), "shell",
                                         {{"force_type", "shell_projection"}});
  };
  const auto lastHeight = [&s] {
    const document::Curve& c = s.document().layer("shell").curves.back();
    return *c.data.get<double>("shell.height");
  };
  s.apply(stroke(130, 10));
  EXPECT_NEAR(lastHeight(), 0.3, 5e-3);
  s.apply(command("set_layer_visible", {{"layer", "armour"}, {"visible", false}}));
  s.apply(stroke(125, -40));
  EXPECT_LT(lastHeight(), 0.2);
  s.apply(command("set_layer_visible", {{"layer", "armour"}, {"visible", true}}));
  s.apply(stroke(120, 50));
  EXPECT_NEAR(lastHeight(), 0.3, 5e-3);
  s.document().validate();
}

using testing::curveThrough;

// A shell projection curve whose ends did not snap: its heights are guesses.
document::Curve guessedCurve(const document::Id& id, const Polyline3& points, double height) {
  document::Curve c = curveThrough(id, points);
  c.tool = "shell";
  c.type = "shell_projection";
  ShellInfo info;
  info.inferred = CurveType::ShellProjection;
  c.data.set("shell.info", document::makeData("shell.info", info));
  c.data.set("shell.height", document::makeData("shell.height", height));
  return c;
}

TEST(ShellLayers, AnEndWithoutAnchorsSearchesTheDocumentsCurveGraph) {
  // Two guessed shell projections g1, g2 meet at E; g1 runs from E to X, where a curve of another
  // tool (height 0.2 there, settled) ends, g2 from E to Y, where one of height 0.5 ends. A
  // stroke starts at E (it snaps to g1's end point, whose height 0.88 is a guess) and ends in
  // the air over the sphere. Its far end reaches X and Y 2 edges away through E:
  // (0.2 / 2 + 0.5 / 2) / (1 / 2 + 1 / 2) = 0.35. Along the stroke alone it would be E's 0.88.
  document::Document doc;
  doc.addLayer("body").meshes.push_back(sphereMesh("m1", 1.0));
  document::Layer& shell = doc.addLayer("shell");
  const Vec3 e(0.3, 0.3, 1.8);
  const Vec3 x(1.5, 1.5, 0.5);
  const Vec3 y(-1.5, 1.5, 0.5);
  shell.curves.push_back(guessedCurve("c1", {e, 0.5 * (e + x), x}, 0.88));
  shell.curves.push_back(guessedCurve("c2", {e, 0.5 * (e + y), y}, 0.88));
  document::Curve k1 = curveThrough("c3", {x, {2.2, 2.0, 0.0}});
  k1.data.set("shell.height", document::makeData("shell.height", 0.2));
  document::Curve k2 = curveThrough("c4", {{-2.2, 2.0, 0.0}, y});
  k2.data.set("shell.height", document::makeData("shell.height", 0.5));
  shell.curves.push_back(k1);
  shell.curves.push_back(k2);

  ShellToolOptions options;
  options.forceType = CurveType::ShellProjection;
  // The far end's ray meets the offset sphere of radius 1.35 (it aims at a point on it).
  const Vec3 far(0.3, -0.6, std::sqrt(1.35 * 1.35 - 0.45));
  cache::DerivedCache first;  // one per document state
  cache::DerivedCache second;
  const ShellStrokeResult result =
      readStroke(doc, "body", "shell", line(pixelOf(e), pixelOf(far)), options, first);
  ASSERT_EQ(result.pieces.size(), 1U);
  const ShellPieceResult& r = result.pieces[0];
  EXPECT_TRUE(r.info.snappedStart);
  EXPECT_EQ(r.info.startAnchor, "c1");
  EXPECT_FALSE(r.info.snappedEnd);
  EXPECT_TRUE(r.info.graphHeight);
  EXPECT_TRUE(r.info.settledStart);  // the snapped start is an anchor for later strokes
  EXPECT_FALSE(r.info.settledEnd);   // the far end's height is the graph's guess
  EXPECT_EQ(r.curve.points.front(), e);
  EXPECT_NEAR(r.curve.heights.back(), 0.35, 5e-3);
  EXPECT_NEAR(r.curve.points.back().norm(), 1.35, 5e-3);

  // Once g1's end at E is settled (its point was known before inference), E is the anchor next
  // to the far end.
  ShellInfo snapped;
  snapped.inferred = CurveType::ShellProjection;
  snapped.snappedStart = true;
  snapped.settledStart = true;
  doc.layer("shell").curves[0].data.set("shell.info", document::makeData("shell.info", snapped));
  const ShellStrokeResult settled =
      readStroke(doc, "body", "shell", line(pixelOf(e), pixelOf(far)), options, second);
  EXPECT_GT(settled.pieces[0].curve.heights.back(), 0.8);
}

TEST(ShellLayers, AContourStrokeMatchesTheSilhouetteOfASketchedVolumeBelow) {
  // A sketched volume (the unit sphere's triangles) on layer "solid", drawn over from layer
  // "shell": its occluding contour is in the scene, and half a circle 20 px outside its
  // silhouette matches it.
  document::Document doc;
  document::Volume v;
  v.id = "v1";
  const mesh::TriangleMesh ball = mesh::sphere({1.0, Vec3::Zero(), 96});
  v.vertices = ball.vertices;
  v.triangles = ball.triangles;
  doc.addLayer("solid").volumes.push_back(v);
  doc.addLayer("shell");

  const scene::RayScene all;
  cache::DerivedCache cache;
  const ToolContext context{doc, all, kCamera, cache, std::nullopt, "solid"};
  const ShellScene scene = shellScene(context, "solid");
  ASSERT_FALSE(scene.contours.empty());
  // The contour is the sphere's silhouette from the eye: points of the sphere where the view ray
  // grazes it (p . (eye - p) = 0 on the unit sphere), within the tessellation.
  for (const Polyline3& run : scene.contours) {
    for (const Vec3& p : run) {
      EXPECT_NEAR(p.norm(), 1.0, 2e-3);
      EXPECT_NEAR(p.dot(kCamera.eye - p) / (kCamera.eye - p).norm(), 0.0, 0.07);
    }
  }
  std::vector<Vec2> half;
  for (int i = 0; i <= 40; ++i) {
    const double a = -std::numbers::pi * (0.9 - 0.8 * i / 40.0);
    half.emplace_back(kCentre + 131.0 * Vec2(std::cos(a), std::sin(a)));
  }
  const ShellStrokeResult result =
      readStroke(doc, "solid", "shell", half, ShellToolOptions{}, cache);
  ASSERT_EQ(result.pieces.size(), 1U);
  EXPECT_EQ(result.pieces[0].curve.type, CurveType::ShellContour);
  EXPECT_TRUE(result.pieces[0].info.matched);
  // A matched contour's point C_i is the point of ray R_i nearest the silhouette point at the
  // same angle in the view: the silhouette is the circle of radius sqrt(35) / 6 in the plane
  // z = 1/6 (y up in the world, down in the view).
  const Polyline3& points = result.pieces[0].curve.points;
  ASSERT_EQ(points.size(), half.size());
  for (std::size_t i = 0; i < half.size(); ++i) {
    const Vec2 d = (half[i] - kCentre).normalized();
    const Vec3 q(std::sqrt(35.0) / 6.0 * d.x(), -std::sqrt(35.0) / 6.0 * d.y(), 1.0 / 6.0);
    const geometry::Ray ray = kCamera.rayThroughPixel(half[i]);
    const Vec3 truth = ray.at((q - ray.origin).dot(ray.direction));
    EXPECT_LT((points[i] - truth).norm(), 2e-2) << i;  // 0.6 % of the diagonal
  }
}

}  // namespace shell_layers
}  // namespace
}  // namespace skein::tools::shell
