// The solid tool's make_patch and make_volume: patches of known loops, volumes checked closed,
// manifold and outward, a cap over a sphere against its analytic volume, hexahedra, and the
// commands through the session (replay, undo, redo, delete cascades, validate after every edit).
#include "skein/error.h"
#include "skein/io/model_json.h"
#include "skein/mesh/mesh_topology.h"
#include "skein/session/session.h"
#include "skein/tools/solid/solid_tool.h"
#include "skein/tools/solid/surface_pick.h"
#include "solid_test_util.h"
#include "support/session_builders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace skein::tools::solid {
namespace {
// A namespace of its own: a unity batch (cmake/unity.cmake) compiles this file with other
// tests whose helpers have the same names.
namespace solid_tool {

using testing::addCurve;
using testing::circleArc;
using testing::line;

// A unit sphere (finely tessellated) on "base" and an empty layer "shell" above it.
session::SceneSpec sphereScene(int resolution = 128) {
  session::SceneSpec scene;
  scene.layers.push_back(
      {"base",
       {{"builtin:sphere", {{"radius", 1.0}, {"resolution", resolution}}, Mat4::Identity()}}});
  scene.layers.push_back({"shell", {}});
  return scene;
}

// Runs a solid command on `doc` (with the session's scene) and applies its edit, giving the new
// items ids as the session would (in the order of the additions, per kind); returns the id of
// the last item added.
document::Id run(const session::Session& s, document::Document& doc, const std::string& name,
                 const nlohmann::json& args) {
  cache::DerivedCache cache;
  const ToolContext context{doc, s.rayScene(), s.camera(), cache};
  document::Edit edit = SolidTool().command(context, name, json::JsonReader(args, "args"));
  EXPECT_FALSE(edit.additions.empty());
  document::Id id;
  for (document::PlacedItem& placed : edit.additions) {
    if (auto* curve = std::get_if<document::Curve>(&placed.item)) {
      id = curve->id = doc.allocateId(document::ItemKind::Curve);
    } else if (auto* surface = std::get_if<document::Surface>(&placed.item)) {
      id = surface->id = doc.allocateId(document::ItemKind::Surface);
    } else {
      id = std::get<document::Volume>(placed.item).id = doc.allocateId(document::ItemKind::Volume);
    }
  }
  document::applyEdit(doc, edit);
  doc.validate();
  return id;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The signed volume of a hexahedron in VTK_HEXAHEDRON order, from its six faces (each split in
// two triangles), outward when the bottom 0-1-2-3 is counter-clockwise seen from the top.
double hexVolume(const document::HexMesh& hex, const std::array<std::uint32_t, 8>& c) {
  const std::array<std::array<int, 4>, 6> faces = {
      {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
  const Vec3& o = hex.vertices[c[0]];
  double v = 0.0;
  for (const auto& f : faces) {
    const Vec3 a = hex.vertices[c[f[0]]] - o;
    const Vec3 b = hex.vertices[c[f[1]]] - o;
    const Vec3 cc = hex.vertices[c[f[2]]] - o;
    const Vec3 d = hex.vertices[c[f[3]]] - o;
    v += (a.dot(b.cross(cc)) + a.dot(cc.cross(d))) / 6.0;
  }
  return v;
}

TEST(SolidTool, PatchOfACircleIsAFlatCoonsGridBoundedByIt) {
  session::Session s(sphereScene(32));
  document::Document doc = s.document();
  addCurve(doc, "shell", circleArc(0.6, 1.2, 0.0, 2.0 * std::numbers::pi, 96));
  const document::Id id = run(s, doc, "make_patch", {{"curves", {"c1"}}, {"resolution", {9, 11}}});
  const document::Surface& patch = *doc.findSurface(id);
  EXPECT_EQ(doc.layerOf(id)->name, "shell");
  EXPECT_EQ(patch.type, "coons");
  EXPECT_EQ(patch.boundary, std::vector<document::Id>{"c1"});
  EXPECT_EQ(patch.grid.rows, 9u);
  EXPECT_EQ(patch.grid.columns, 11u);
  ASSERT_EQ(patch.vertices.size(), 99u);
  for (const Vec3& p : patch.vertices) {
    EXPECT_NEAR(p.y(), 1.2, 1e-12);
    EXPECT_LE(std::hypot(p.x(), p.z()), 0.6 + 1e-12);
  }
  // The boundary samples lie on the circle's polyline (within its chord sag).
  const double sag = 0.6 * (1.0 - std::cos(std::numbers::pi / 96));
  for (int j = 0; j < 11; ++j) {
    EXPECT_NEAR(std::hypot(patch.vertices[j].x(), patch.vertices[j].z()), 0.6, sag + 1e-12);
  }
}

TEST(SolidTool, VolumeOfACapOverASphereMatchesTheAnalyticVolume) {
  // A flat disk of radius r at height y0 over the unit sphere, projected radially (closest
  // points): the solid is the cone from the origin through the disk minus the sphere's sector
  // of the same half-angle: V = pi r^2 y0 / 3 - 2 pi (1 - cos theta) / 3.
  const double r = 0.6;
  const double y0 = 1.2;
  const double cosTheta = y0 / std::hypot(r, y0);
  const double analytic =
      std::numbers::pi * r * r * y0 / 3.0 - 2.0 * std::numbers::pi * (1.0 - cosTheta) / 3.0;
  session::Session s(sphereScene());
  document::Document doc = s.document();
  // Four arcs of the circle, as four curves.
  for (int q = 0; q < 4; ++q) {
    addCurve(doc, "shell",
             circleArc(r, y0, q * std::numbers::pi / 2, (q + 1) * std::numbers::pi / 2, 24));
  }
  const document::Id surface =
      run(s, doc, "make_patch", {{"curves", {"c1", "c2", "c3", "c4"}}, {"resolution", 33}});
  const document::Id id = run(s, doc, "make_volume", {{"surface", surface}, {"layers", 3}});
  const document::Volume& v = *doc.findVolume(id);
  EXPECT_EQ(doc.layerOf(id)->name, "shell");
  EXPECT_EQ(v.surfaces, std::vector<document::Id>{surface});
  EXPECT_TRUE(v.closed);
  mesh::TriangleMesh m{v.vertices, v.triangles};
  const mesh::MeshTopology t = mesh::meshTopology(m);
  EXPECT_TRUE(t.solidOutward());
  EXPECT_NEAR(t.signedVolume / analytic, 1.0, 0.02) << t.signedVolume << " vs " << analytic;
  // Every bottom vertex is on the sphere (within its tessellation), every top one on the disk.
  for (const Vec3& p : v.vertices) {
    const bool onDisk = std::abs(p.y() - y0) < 1e-9;
    const bool onSphere = std::abs(p.norm() - 1.0) < 1e-3;
    const bool onSide = std::abs(std::hypot(p.x(), p.z()) / p.y() - r / y0) < 1e-2;
    EXPECT_TRUE(onDisk || onSphere || onSide) << p.transpose();
  }
  // The hexahedra: 32 x 32 cells a layer, 3 layers, all positive, summing to the same volume.
  ASSERT_EQ(v.hex.cells.size(), 32u * 32u * 3u);
  ASSERT_EQ(v.hex.vertices.size(), 33u * 33u * 4u);
  double hexTotal = 0.0;
  for (const auto& cell : v.hex.cells) {
    const double cellVolume = hexVolume(v.hex, cell);
    EXPECT_GT(cellVolume, 0.0);
    hexTotal += cellVolume;
  }
  EXPECT_NEAR(hexTotal / analytic, 1.0, 0.02) << hexTotal << " vs " << analytic;
  std::cout << "cap over a sphere: mesh volume " << t.signedVolume << ", hexahedra " << hexTotal
            << ", analytic " << analytic << "\n";
}

TEST(SolidTool, SurfaceAtAPixelIsTheNearestOneHit) {
  session::Session s(sphereScene(16));
  document::Document doc = s.document();
  addCurve(doc, "shell", circleArc(0.6, 1.2, 0.0, 2.0 * std::numbers::pi, 32));
  addCurve(doc, "shell", circleArc(0.6, 1.8, 0.0, 2.0 * std::numbers::pi, 32));
  const document::Id low = run(s, doc, "make_patch", {{"curves", {"c1"}}});
  const document::Id high = run(s, doc, "make_patch", {{"curves", {"c2"}}});
  const view::Camera above = view::Camera::lookAt({0, 5, 0.5}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  const view::Camera below = view::Camera::lookAt({0, -5, 0.5}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  EXPECT_EQ(surfaceAt(doc, above, above.project({0.1, 1.8, 0.1}).head<2>()), high);
  EXPECT_EQ(surfaceAt(doc, below, below.project({0.1, 1.2, 0.1}).head<2>()), low);
  EXPECT_EQ(surfaceAt(doc, above, above.project({0.9, 1.8, 0.0}).head<2>()), std::nullopt);
}

TEST(SolidTool, ThreeSidedAndFiveSidedLoopsMakeClosedOutwardVolumes) {
  session::Session s(sphereScene(48));
  document::Document doc = s.document();
  // A triangle of bent curves above the sphere.
  const Vec3 a(0.8, 1.3, 0.0);
  const Vec3 b(-0.4, 1.3, 0.7);
  const Vec3 c(-0.4, 1.3, -0.7);
  addCurve(doc, "shell", {a, 0.5 * (a + b) + Vec3(0, 0.2, 0), b});
  addCurve(doc, "shell", {b, 0.5 * (b + c) + Vec3(0, 0.1, 0), c});
  addCurve(doc, "shell", line(c, a));
  const document::Id tri = run(s, doc, "make_patch", {{"curves", {"c1", "c2", "c3"}}});
  const document::Id triVolume = run(s, doc, "make_volume", {{"surface", tri}});
  EXPECT_TRUE(doc.findVolume(triVolume)->closed);
  // A pentagon above the sphere, on the layer above "shell" (the base is then "shell": the
  // sphere and the volume just made).
  doc.addLayer("top");
  std::vector<Vec3> pent;
  for (int k = 0; k < 5; ++k) {
    pent.emplace_back(0.5 * std::cos(2 * std::numbers::pi * k / 5), 1.9,
                      0.5 * std::sin(2 * std::numbers::pi * k / 5));
  }
  std::vector<document::Id> ids;
  for (int k = 0; k < 5; ++k) {
    ids.push_back(addCurve(doc, "top", line(pent[k], pent[(k + 1) % 5])));
  }
  const document::Id pentagon = run(s, doc, "make_patch", {{"curves", ids}});
  EXPECT_EQ(doc.findSurface(pentagon)->boundary.size(), 5u);
  const document::Id pentVolume = run(s, doc, "make_volume", {{"surface", pentagon}});
  const document::Volume& v = *doc.findVolume(pentVolume);
  EXPECT_TRUE(v.closed);
  // Its bottom rests on the first volume's top (y about 1.3), not on the sphere.
  double lowest = 10.0;
  for (const Vec3& p : v.vertices) {
    lowest = std::min(lowest, p.y());
  }
  EXPECT_GT(lowest, 1.25);
}

TEST(SolidTool, BadCommandsSayWhatIsWrong) {
  session::Session s(sphereScene(16));
  document::Document doc = s.document();
  addCurve(doc, "shell", line({0, 2, 0}, {1, 2, 0}));
  addCurve(doc, "shell", line({1, 2, 0}, {1, 2, 1}));
  addCurve(doc, "shell", line({1, 2, 1}, {0.2, 2, 1}));
  const auto command = [&](const std::string& name, const nlohmann::json& args) {
    return messageOf([&] { run(s, doc, name, args); });
  };
  EXPECT_NE(command("make_patch", {{"curves", {"c1", "c7"}}}).find("c7"), std::string::npos);
  const std::string open = command("make_patch", {{"curves", {"c1", "c2", "c3"}}});
  EXPECT_NE(open.find("the loop is open"), std::string::npos) << open;
  EXPECT_NE(open.find("'c3'"), std::string::npos) << open;
  EXPECT_NE(command("make_patch", {{"curves", {"c1"}}, {"resolution", 1}}).find("resolution"),
            std::string::npos);
  EXPECT_NE(command("make_patch", {}).find("curves"), std::string::npos);
  EXPECT_NE(command("make_volume", {{"surface", "s9"}}).find("s9"), std::string::npos);
  EXPECT_NE(command("nope", {}).find("nope"), std::string::npos);
  // A patch on the bottom layer of a document without meshes has nothing below it.
  session::Session empty(session::SceneSpec{{{"paper", {}}}});
  document::Document flat = empty.document();
  addCurve(flat, "paper", circleArc(1.0, 0.0, 0.0, 2.0 * std::numbers::pi, 32));
  const document::Id patch = run(empty, flat, "make_patch", {{"curves", {"c1"}}});
  EXPECT_NE(messageOf([&] {
              run(empty, flat, "make_volume", {{"surface", patch}});
            }).find("no base geometry"),
            std::string::npos);
}

// An armband around a cylinder (Fig. 8): two shell contours along the cylinder's silhouettes
// seen from +z, offset by h, joined by two front half circles; the back half circles come from
// envelopment.
TEST(SolidTool, EnvelopmentMakesAClosedBandAroundACylinder) {
  const double radius = 0.5;
  const double h = 0.2;
  const double shell = radius + h;
  session::SceneSpec scene;
  scene.layers.push_back(
      {"base",
       {{"builtin:cylinder",
         {{"radius", radius}, {"height", 4.0}, {"axis", {1.0, 0.0, 0.0}}, {"resolution", 128}},
         Mat4::Identity()}}});
  scene.layers.push_back({"shell", {}});
  session::Session s(scene);
  document::Document doc = s.document();
  const auto halfCircle = [shell](double x, double sign) {
    Polyline3 out;
    for (int k = 0; k <= 48; ++k) {
      const double a = std::numbers::pi * k / 48;
      out.emplace_back(x, sign * shell * std::cos(a), shell * std::sin(a));  // z >= 0: front
    }
    return out;
  };
  const auto contour = [&doc](Polyline3 points) {
    const document::Id id = addCurve(doc, "shell", std::move(points));
    document::Curve c = *doc.findCurve(id);
    c.type = "shell_contour";
    document::Edit e;
    e.replacements.emplace_back(c);
    document::applyEdit(doc, e);
  };
  contour(line({-0.8, shell, 0}, {0.8, shell, 0}));    // c1
  addCurve(doc, "shell", halfCircle(0.8, 1.0));        // c2, from the top down the front
  contour(line({0.8, -shell, 0}, {-0.8, -shell, 0}));  // c3
  addCurve(doc, "shell", halfCircle(-0.8, -1.0));      // c4, from the bottom up the front
  const document::Id id =
      run(s, doc, "make_patch", {{"curves", {"c1", "c2", "c3", "c4"}}, {"resolution", {17, 33}}});
  const document::Surface& band = *doc.findSurface(id);
  EXPECT_EQ(band.type, "envelope");
  EXPECT_EQ(band.boundary, (std::vector<document::Id>{"c1", "c2", "c3", "c4", "c5", "c6"}));
  ASSERT_EQ(band.grid.rows, 33u);
  ASSERT_EQ(band.grid.columns, 33u);
  // The back curves are the front ones mirrored to z <= 0, at the same distance from the axis.
  for (const std::string back : {"c5", "c6"}) {
    const document::Curve& c = *doc.findCurve(back);
    EXPECT_EQ(c.type, "envelope_back");
    for (const Vec3& p : c.points) {
      EXPECT_LT(p.z(), 1e-9);
      EXPECT_NEAR(std::hypot(p.y(), p.z()), shell, 2e-3) << back << ": " << p.transpose();
    }
  }
  EXPECT_EQ(doc.findCurve("c5")->points.front(), doc.findCurve("c2")->points.front());
  EXPECT_EQ(doc.findCurve("c5")->points.back(), doc.findCurve("c2")->points.back());
  // Every band vertex is on the shell cylinder (within the half circles' chord sag), and the
  // middle column winds once around the axis.
  for (const Vec3& p : band.vertices) {
    EXPECT_NEAR(std::hypot(p.y(), p.z()), shell, 2e-3) << p.transpose();
  }
  double winding = 0.0;
  for (std::uint32_t i = 0; i + 1 < band.grid.rows; ++i) {
    const Vec3& a = band.vertices[i * 33 + 16];
    const Vec3& b = band.vertices[(i + 1) * 33 + 16];
    winding +=
        std::remainder(std::atan2(b.z(), b.y()) - std::atan2(a.z(), a.y()), 2.0 * std::numbers::pi);
  }
  EXPECT_NEAR(std::abs(winding), 2.0 * std::numbers::pi, 1e-9);
  // Welded, the band is an oriented manifold tube: its only boundary is the two end rings.
  std::map<std::tuple<double, double, double>, int> weld;
  mesh::TriangleMesh welded;
  std::vector<int> to;
  for (const Vec3& p : band.vertices) {
    auto [it, added] = weld.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(weld.size()));
    if (added) {
      welded.vertices.push_back(p);
    }
    to.push_back(it->second);
  }
  for (const Vec3i& t : band.triangles) {
    welded.triangles.emplace_back(to[t[0]], to[t[1]], to[t[2]]);
  }
  const mesh::MeshTopology t = mesh::meshTopology(welded);
  EXPECT_EQ(t.boundaryEdges, 2u * 32u);
  EXPECT_EQ(t.nonManifoldEdges, 0u);
  EXPECT_EQ(t.misorientedEdges, 0u);
  EXPECT_EQ(t.nonManifoldVertices, 0u);
  // The volume it makes with the cylinder: a ring of thickness h, closed and outward.
  const document::Id ring = run(s, doc, "make_volume", {{"surface", id}});
  const document::Volume& v = *doc.findVolume(ring);
  EXPECT_TRUE(v.closed);
  const double analytic = std::numbers::pi * (shell * shell - radius * radius) * 1.6;
  const double volume = mesh::meshTopology({v.vertices, v.triangles}).signedVolume;
  EXPECT_NEAR(volume / analytic, 1.0, 0.02) << volume << " vs " << analytic;
  std::cout << "armband: volume " << volume << ", analytic " << analytic << "\n";
  // Without envelopment, the same loop is one front patch.
  const document::Id plain =
      run(s, doc, "make_patch", {{"curves", {"c1", "c2", "c3", "c4"}}, {"envelope", false}});
  EXPECT_EQ(doc.findSurface(plain)->type, "coons");
}

// Through the session: a circle drawn on a plane above the sphere, its patch and volume.
std::vector<session::Event> circleEvents() {
  const view::Camera cam = view::Camera::lookAt({0, 4, 3}, {0, 1.2, 0}, {0, 1, 0}, 40, 640, 480);
  std::vector<session::Event> events;
  events.emplace_back(session::CameraEvent{cam});
  const Polyline3 circle = circleArc(0.6, 1.2, 0.0, 2.0 * std::numbers::pi, 64);
  events.emplace_back(
      skein::testing::strokeThrough(skein::testing::projectAll(cam, circle), "plane",
                                    skein::testing::planeOptions({0, 1.2, 0}, {0, 1, 0})));
  events.emplace_back(session::CommandEvent{"make_patch", {{"curves", {"c1"}}}});
  events.emplace_back(session::CommandEvent{"make_volume", {{"surface", "s1"}}});
  return events;
}

TEST(SolidTool, CommandsThroughTheSessionReplayUndoAndCascade) {
  session::Session s(sphereScene(48));
  for (const session::Event& e : circleEvents()) {
    s.apply(e);
    s.document().validate();
  }
  ASSERT_NE(s.document().findSurface("s1"), nullptr);
  ASSERT_NE(s.document().findVolume("v1"), nullptr);
  EXPECT_TRUE(s.document().findVolume("v1")->closed);
  const nlohmann::json model = io::modelToJson(s.document());
  // Replay gives the same model, bit for bit.
  session::Session again(sphereScene(48));
  again.applyAll(circleEvents());
  EXPECT_EQ(io::modelToJson(again.document()).dump(), model.dump());
  EXPECT_EQ(again.document(), s.document());
  // Undo takes the volume, then the patch; redo puts them back.
  s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
  s.document().validate();
  EXPECT_EQ(s.document().findVolume("v1"), nullptr);
  ASSERT_NE(s.document().findSurface("s1"), nullptr);
  s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_EQ(s.document().findSurface("s1"), nullptr);
  s.apply(session::CommandEvent{"redo", nlohmann::json::object()});
  s.apply(session::CommandEvent{"redo", nlohmann::json::object()});
  s.document().validate();
  EXPECT_EQ(io::modelToJson(s.document()).dump(), model.dump());
  // Deleting the curve deletes the patch it bounds and the volume made from it.
  s.apply(session::CommandEvent{"delete", {{"ids", {"c1"}}}});
  s.document().validate();
  EXPECT_EQ(s.document().findSurface("s1"), nullptr);
  EXPECT_EQ(s.document().findVolume("v1"), nullptr);
  s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
  s.document().validate();
  EXPECT_EQ(io::modelToJson(s.document()).dump(), model.dump());
  // A failing command leaves the session as it was.
  const std::size_t events = s.events().size();
  EXPECT_THROW(s.apply(session::CommandEvent{"make_volume", {{"surface", "s5"}}}), InputError);
  EXPECT_EQ(s.events().size(), events);
}

}  // namespace solid_tool
}  // namespace
}  // namespace skein::tools::solid
