// The extrude tool: a stroke from a surface along its normal plane sweeps the surface into a
// volume, checked against the exact prism volume, and through the session.
#include "skein/error.h"
#include "skein/geometry/coons_patch.h"
#include "skein/io/model_json.h"
#include "skein/mesh/mesh_topology.h"
#include "skein/session/session.h"
#include "skein/tools/solid/extrude_tool.h"
#include "skein/tools/solid/solid_tool.h"
#include "skein/tools/solid/swept_volume.h"
#include "solid_test_util.h"
#include "support/session_builders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::tools::solid {
namespace {

using testing::addCurve;
using testing::line;

// A unit square patch in the plane y = 1 (x, z in [0, 1]) on layer "base" of an empty scene.
document::Document squarePatch() {
  document::Document doc;
  doc.addLayer("base");
  addCurve(doc, "base", line({0, 1, 0}, {1, 1, 0}));
  addCurve(doc, "base", line({1, 1, 0}, {1, 1, 1}));
  addCurve(doc, "base", line({1, 1, 1}, {0, 1, 1}));
  addCurve(doc, "base", line({0, 1, 1}, {0, 1, 0}));
  scene::RayScene none;
  cache::DerivedCache cache;
  const view::Camera cam;
  const ToolContext context{doc, none, cam, cache};
  const nlohmann::json args = {{"curves", {"c1", "c2", "c3", "c4"}}, {"resolution", 9}};
  document::Edit edit = SolidTool().command(context, "make_patch", json::JsonReader(args, "args"));
  std::get<document::Surface>(edit.additions[0].item).id =
      doc.allocateId(document::ItemKind::Surface);
  document::applyEdit(doc, edit);
  return doc;
}

TEST(ExtrudeTool, AStrokeUpFromASquareMakesThePrism) {
  document::Document doc = squarePatch();
  const view::Camera cam =
      view::Camera::lookAt({0.5, 4, 4}, {0.5, 1, 0.5}, {0, 1, 0}, 40, 640, 480);
  // The stroke: the square's centre, then straight up its normal by 0.8, as the camera sees it.
  Polyline3 up;
  for (int k = 0; k <= 16; ++k) {
    up.emplace_back(0.5, 1.0 + 0.05 * k, 0.5);
  }
  session::StrokeEvent e = skein::testing::strokeThrough(skein::testing::projectAll(cam, up),
                                                         "extrude", nlohmann::json::object());
  const ExtrudeTool tool;
  scene::RayScene none;
  cache::DerivedCache cache;
  const ToolContext context{doc, none, cam, cache};
  ASSERT_FALSE(tool.poll(context));
  const ToolOptions options;
  const std::string layer = "base";
  const ToolRequest request{e.stroke, options, layer};
  EXPECT_EQ(tool.preview(context, request).curves.size(), 1u);
  StageTimes stages;
  document::Edit edit = tool.apply(context, request, stages);
  ASSERT_EQ(edit.additions.size(), 2u);
  const auto& path = std::get<document::Curve>(edit.additions[0].item);
  EXPECT_EQ(path.type, "normal_plane");
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    EXPECT_LT((path.points[i] - up[i]).norm(), 1e-9) << i;
  }
  const auto& v = std::get<document::Volume>(edit.additions[1].item);
  EXPECT_TRUE(v.closed);
  EXPECT_EQ(v.surfaces, std::vector<document::Id>{"s1"});
  const mesh::MeshTopology t = mesh::meshTopology({v.vertices, v.triangles});
  EXPECT_NEAR(t.signedVolume, 0.8, 1e-9);
  ASSERT_EQ(v.hex.cells.size(), 8u * 8u * 4u);
  // Each hexahedron is a box of 1/8 x 1/8 x 0.2, its top face above its bottom.
  for (const auto& cell : v.hex.cells) {
    EXPECT_NEAR(v.hex.vertices[cell[4]].y() - v.hex.vertices[cell[0]].y(), 0.2, 1e-9);
  }
  // The path is the stroke's; a stroke that starts off the surface is an error.
  session::StrokeEvent off = skein::testing::strokeThrough({{5, 5}, {10, 10}}, "extrude", {});
  const ToolRequest bad{off.stroke, options, layer};
  EXPECT_THROW(tool.apply(context, bad, stages), InputError);
}

TEST(ExtrudeTool, WithoutSurfacesItCannotApply) {
  document::Document doc;
  doc.addLayer("base");
  scene::RayScene none;
  cache::DerivedCache cache;
  const view::Camera cam;
  EXPECT_TRUE(ExtrudeTool().poll({doc, none, cam, cache}));
}

TEST(ExtrudeTool, ThroughTheSessionItReplaysAndUndoes) {
  session::SceneSpec scene;
  scene.layers.push_back({"base", {}});
  const view::Camera cam = view::Camera::lookAt({0, 4, 3}, {0, 1.2, 0}, {0, 1, 0}, 40, 640, 480);
  std::vector<session::Event> events;
  events.emplace_back(session::CameraEvent{cam});
  const Polyline3 circle = testing::circleArc(0.6, 1.2, 0.0, 2.0 * std::numbers::pi, 64);
  events.emplace_back(
      skein::testing::strokeThrough(skein::testing::projectAll(cam, circle), "plane",
                                    skein::testing::planeOptions({0, 1.2, 0}, {0, 1, 0})));
  events.emplace_back(session::CommandEvent{"make_patch", {{"curves", {"c1"}}}});
  Polyline3 up;
  for (int k = 0; k <= 10; ++k) {
    up.emplace_back(0.1, 1.2 + 0.05 * k, 0.0);
  }
  events.emplace_back(skein::testing::strokeThrough(skein::testing::projectAll(cam, up), "extrude",
                                                    nlohmann::json::object()));
  session::Session a(scene);
  for (const session::Event& e : events) {
    a.apply(e);
    a.document().validate();
  }
  const document::Volume* v = a.document().findVolume("v1");
  ASSERT_NE(v, nullptr);
  EXPECT_TRUE(v->closed);
  // The disk's area (a 64-gon of radius 0.6, as drawn and fitted: within 2 %) times 0.5.
  const double volume = mesh::meshTopology({v->vertices, v->triangles}).signedVolume;
  EXPECT_NEAR(volume / (std::numbers::pi * 0.36 * 0.5), 1.0, 0.02);
  session::Session b(scene);
  b.applyAll(events);
  EXPECT_EQ(io::modelToJson(a.document()).dump(), io::modelToJson(b.document()).dump());
  a.apply(session::CommandEvent{"undo", nlohmann::json::object()});
  a.document().validate();
  EXPECT_EQ(a.document().findVolume("v1"), nullptr);
}

}  // namespace
}  // namespace skein::tools::solid

namespace skein::tools::solid {
namespace {

// A flat 5 x 5 grid over the unit square at height 1 (counter-clockwise seen from +z).
document::Surface flatGrid() {
  document::Surface s;
  s.id = "s1";
  s.grid = {5, 5};
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      s.vertices.emplace_back(j / 4.0, i / 4.0, 1.0);
    }
  }
  s.triangles = geometry::gridTriangles(s.vertices, 5, 5);
  return s;
}

TEST(SweptVolume, AColumnToTheOtherSideOfTheSurfaceIsAFoldNotASolid) {
  const document::Surface s = flatGrid();
  // The base z = 0 below every vertex: a solid.
  const SweptVolume flat = sweptVolume(s, [](const Vec3& p) { return Vec3(p.x(), p.y(), 0); }, {});
  EXPECT_EQ(flat.invertedColumns, 0U);
  EXPECT_TRUE(flat.solid());
  EXPECT_NEAR(flat.topology.signedVolume, 1.0, 1e-12);
  // The base bulges through the surface at the middle vertex (its footprint above it): the
  // boundary is still closed and oriented, but it passes through itself.
  const SweptVolume folded = sweptVolume(s,
                                         [](const Vec3& p) {
                                           const bool middle =
                                               (p - Vec3(0.5, 0.5, 1.0)).norm() < 1e-9;
                                           return Vec3(p.x(), p.y(), middle ? 1.5 : 0.0);
                                         },
                                         {});
  EXPECT_TRUE(folded.topology.solidOutward());
  EXPECT_EQ(folded.invertedColumns, 1U);
  EXPECT_FALSE(folded.solid());
}

}  // namespace
}  // namespace skein::tools::solid
