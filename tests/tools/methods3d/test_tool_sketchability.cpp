// Tool::sketchability and Tool::surfaceFill of the issue-7 tools, against values computed by hand
// from the Appendix's ratio (docs/methods3d.md): the sketch surface's bounding-box faces seen
// along the view vector from the surface's centre to the eye.

#include "methods3d_tool_test_util.h"
#include "skein/tools/methods3d/extrusion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::tools::methods3d {
namespace {

using namespace testing;
using view::testing::orthographicFrom;
using view::testing::perspectiveFrom;

std::optional<double> sketchabilityOf(const session::Session& s, const std::string& tool,
                                      const nlohmann::json& options, const view::Camera& camera) {
  const Tool& t = s.tools().get(tool);
  return t.sketchability(s.toolContext(camera), *parseToolOptions(t, options));
}

mesh::TriangleMesh fillOf(const session::Session& s, const std::string& tool,
                          const nlohmann::json& options) {
  const Tool& t = s.tools().get(tool);
  return t.surfaceFill(s.toolContext(), *parseToolOptions(t, options));
}

// The eye 5 units from `centre` along the unit direction at `degrees` from +z towards +x.
Vec3 eyeAt(const Vec3& centre, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return centre + 5.0 * Vec3(std::sin(a), 0.0, std::cos(a));
}

TEST(ToolSketchability, OrthoPlaneIsTheCosineOfTheNormalToTheView) {
  session::Session s = sessionWithCamera(perspectiveFrom({0, 0, 5}));
  // The plane z = 0 through the (empty) scene's centre, the origin: seen 60 degrees off its
  // normal, n . v = cos 60 = 0.5, perspective or orthographic.
  const nlohmann::json z = {{"axis", "z"}};
  EXPECT_NEAR(*sketchabilityOf(s, "ortho_plane", z, perspectiveFrom(eyeAt({0, 0, 0}, 60))), 0.5,
              1e-12);
  EXPECT_NEAR(*sketchabilityOf(s, "ortho_plane", z, orthographicFrom(eyeAt({0, 0, 0}, 60))), 0.5,
              1e-12);
  EXPECT_NEAR(*sketchabilityOf(s, "ortho_plane", z, perspectiveFrom({0, 0, -5})), 1.0, 1e-12);
  // Seen from the side: edge-on.
  EXPECT_NEAR(*sketchabilityOf(s, "ortho_plane", z, perspectiveFrom({5, 0, 0})), 0.0, 1e-12);
  // A plane through a point: v runs from that point to the eye. x = 1 through (1, 2, 3), eye
  // above it at 45 degrees in the x-y plane: cos 45.
  const nlohmann::json x = {{"axis", "x"}, {"point", {1, 2, 3}}};
  const view::Camera c = view::Camera::lookAt({4, 5, 3}, {1, 2, 3}, {0, 0, 1}, 40, 1280, 800);
  EXPECT_NEAR(*sketchabilityOf(s, "ortho_plane", x, c), std::sqrt(0.5), 1e-12);
  // The eye at that point: undefined, not an error.
  view::Camera at = c;
  at.eye = {1, 2, 3};
  at.target = {1, 2, 0};
  EXPECT_FALSE(sketchabilityOf(s, "ortho_plane", x, at).has_value());
  // Tools without a sketch surface have none.
  EXPECT_FALSE(sketchabilityOf(s, "ink", nlohmann::json::object(), c).has_value());
}

// A session holding one straight curve along x from (-0.6, 0, 0) to (0.6, 0, 0), drawn with the
// plane tool on y = 0 (fitted: straight within a fraction of a pixel, ~1e-3 units).
session::Session sessionWithLine() {
  const view::Camera drawn = perspectiveFrom({0.5, 3.0, 3.0});
  session::Session s = sessionWithCamera(drawn);
  Polyline3 line;
  for (int i = 0; i <= 60; ++i) {
    line.push_back({-0.6 + 1.2 * i / 60.0, 0.0, 0.0});
  }
  s.apply(skein::testing::strokeThrough(skein::testing::projectAll(drawn, line), "plane",
                                        skein::testing::planeOptions({0, 0, 0}, {0, 1, 0})));
  EXPECT_EQ(s.document().curveCount(), 1U);
  return s;
}

TEST(ToolSketchability, ExtrusionsOfALineAreTheCosineOfTheirNormalToTheView) {
  session::Session s = sessionWithLine();
  const std::string id = s.document().layers[0].curves[0].id;
  // Along y: the box has l = z (extent ~0), m = x (extent 1.2), so S = |z . v|. Eye in the y-z
  // plane with v = (0, 0.6, 0.8): 0.8.
  const nlohmann::json y = {{"curve", id}, {"axis", "y"}};
  EXPECT_NEAR(*sketchabilityOf(s, "ortho_extrude", y, perspectiveFrom({0, 3, 4})), 0.8, 5e-3);
  EXPECT_NEAR(*sketchabilityOf(s, "ortho_extrude", y, orthographicFrom({5, 0, 0})), 0.0, 5e-3);
  // Oblique along (0, 1, 1): the line stays the box's long side l = x, m = (0, 1, -1) / sqrt 2:
  // S = |m . v| = 1 from (0, 1, -1), 1 / sqrt 2 from +z, 0 along the line.
  const nlohmann::json d = {{"curve", id}, {"direction", {0, 1, 1}}};
  EXPECT_NEAR(*sketchabilityOf(s, "oblique_extrude", d, perspectiveFrom({0, 4, -4})), 1.0, 5e-3);
  EXPECT_NEAR(*sketchabilityOf(s, "oblique_extrude", d, perspectiveFrom({0, 0, 5})), std::sqrt(0.5),
              5e-3);
  EXPECT_NEAR(*sketchabilityOf(s, "oblique_extrude", d, orthographicFrom({5, 0.1, 0.1})), 0.0,
              5e-3);
  // Exactly the Appendix's ratio on the axis-aligned box of the curve's own points.
  const Polyline3& c = s.document().layers[0].curves[0].points;
  Vec3 lo = c.front();
  Vec3 hi = c.front();
  for (const Vec3& p : c) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double du = hi.z() - lo.z();  // l = z
  const double dv = hi.x() - lo.x();  // m = x
  const Vec3 eye(1, 3, 4);
  const Vec3 v = (eye - 0.5 * (lo + hi)).normalized();
  const double expected = (dv * std::abs(v.z()) + du * std::abs(v.x())) / std::hypot(du, dv);
  EXPECT_NEAR(*sketchabilityOf(s, "ortho_extrude", y, perspectiveFrom(eye)), expected, 1e-12);
  // No such curve: none, not an error.
  EXPECT_FALSE(
      sketchabilityOf(s, "ortho_extrude", {{"curve", "c99"}, {"axis", "y"}}, perspectiveFrom(eye))
          .has_value());
}

TEST(ToolSketchability, TwoCurveMethodsJudgeTheirPendingFirstStroke) {
  // Symmetric about x = 0, drawn 45 degrees off the plane: a vertical first stroke's mirrored
  // surface faces the view (1), a horizontal one runs along the receding lines (0).
  const view::Camera at45 = perspectiveFrom(eyeAt({0, 0, 0}, 45));
  const std::vector<Vec2> vertical = {{640, 250}, {640, 350}, {640, 450}, {640, 550}};
  const std::vector<Vec2> horizontal = {{440, 400}, {560, 400}, {680, 400}, {800, 400}};
  for (const auto& [stroke, expected] : {std::pair{vertical, 1.0}, std::pair{horizontal, 0.0}}) {
    session::Session s = sessionWithCamera(at45);
    EXPECT_FALSE(sketchabilityOf(s, "symmetric", nlohmann::json::object(), at45).has_value());
    s.apply(skein::testing::strokeThrough(stroke, "symmetric", nlohmann::json::object()));
    EXPECT_NEAR(*sketchabilityOf(s, "symmetric", nlohmann::json::object(), at45), expected, 1e-3);
  }
  // Two-view: a horizontal stroke drawn from the front is seen from above (1), from the side (0)
  // and from 45 degrees above (sqrt 1/2).
  const view::Camera front = perspectiveFrom({0, 0, 5});
  session::Session s = sessionWithCamera(front);
  EXPECT_FALSE(sketchabilityOf(s, "epipolar", nlohmann::json::object(), front).has_value());
  s.apply(skein::testing::strokeThrough(horizontal, "epipolar", nlohmann::json::object()));
  const auto from = [](const Vec3& eye, const Vec3& up) {
    return view::Camera::lookAt(eye, {0, 0, 0}, up, 40, 1280, 800);
  };
  EXPECT_NEAR(
      *sketchabilityOf(s, "epipolar", nlohmann::json::object(), from({0, 5, 0}, {0, 0, -1})), 1.0,
      1e-3);
  EXPECT_NEAR(*sketchabilityOf(s, "epipolar", nlohmann::json::object(), from({5, 0, 0}, {0, 1, 0})),
              0.0, 1e-3);
  EXPECT_NEAR(*sketchabilityOf(s, "epipolar", nlohmann::json::object(),
                               from({0, 3.5355, 3.5355}, {0, 1, 0})),
              std::sqrt(0.5), 1e-3);
}

TEST(ToolSurfaceFill, PlaneFillIsTheGuidesSquareAndExtrusionFillTheGuidesBand) {
  session::Session s = sessionWithLine();
  // The plane y = 0.25: two triangles whose four corners end grid lines of the guides.
  const nlohmann::json y = {{"axis", "y"}, {"point", {0, 0.25, 0}}};
  const mesh::TriangleMesh plane = fillOf(s, "ortho_plane", y);
  ASSERT_EQ(plane.vertices.size(), 4U);
  ASSERT_EQ(plane.triangles.size(), 2U);
  EXPECT_NO_THROW(plane.validate());
  const Tool& planeTool = s.tools().get("ortho_plane");
  const auto guides = planeTool.guides(s.toolContext(), *parseToolOptions(planeTool, y));
  for (const Vec3& corner : plane.vertices) {
    EXPECT_NEAR(corner.y(), 0.25, 1e-12);
    double nearest = 1e9;
    for (const Polyline3& g : guides) {
      nearest = std::min({nearest, (g.front() - corner).norm(), (g.back() - corner).norm()});
    }
    EXPECT_NEAR(nearest, 0.0, 1e-12);
  }
  // The extrusion along y: 2 vertices per generator point, each on the surface (the generator
  // point moved along y), the guides' offset copies among them; two triangles per segment.
  const document::Curve& c = s.document().layers[0].curves[0];
  const mesh::TriangleMesh band = fillOf(s, "ortho_extrude", {{"curve", c.id}, {"axis", "y"}});
  ASSERT_EQ(band.vertices.size(), 2 * c.points.size());
  EXPECT_EQ(band.triangles.size(), 2 * (c.points.size() - 1));
  EXPECT_NO_THROW(band.validate());
  const auto copies =
      extrusionGuides(geometry::ExtrudedSurface::fromCurve(c.points, Vec3::UnitY()));
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const Vec3 below = band.vertices[2 * i] - c.points[i];
    const Vec3 above = band.vertices[2 * i + 1] - c.points[i];
    EXPECT_NEAR(below.cross(Vec3::UnitY()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((below + above).norm(), 0.0, 1e-12);
    EXPECT_EQ(band.vertices[2 * i], copies[0][i]);
    EXPECT_EQ(band.vertices[2 * i + 1], copies[1][i]);
  }
  // No fill without a surface.
  EXPECT_TRUE(fillOf(s, "ortho_extrude", {{"curve", "c99"}, {"axis", "y"}}).vertices.empty());
  EXPECT_TRUE(fillOf(s, "symmetric", nlohmann::json::object()).vertices.empty());
}

}  // namespace
}  // namespace skein::tools::methods3d
