// The sketch-surface tools of issue 7 (ortho_plane, ortho_extrude, oblique_extrude) against
// known 3D curves on known surfaces, projected into oblique perspective and orthographic cameras
// and replayed through Session::apply.

#include "methods3d_tool_test_util.h"
#include "skein/error.h"
#include "skein/tools/methods3d/ortho_plane_tool.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::tools::methods3d {
namespace {

using namespace testing;
using view::testing::errorTo;
using view::testing::orthographicFrom;
using view::testing::perspectiveFrom;
using view::testing::sizeOf;

// A curve with an inflection in the plane through p orthogonal to unit axis k (about 1.2 units
// across).
Curve3 curveInPlane(const Vec3& p, const Vec3& k) {
  const Vec3 e1 = k.unitOrthogonal();
  const Vec3 e2 = k.cross(e1);
  return [p, e1, e2](double u) {
    const double s = 1.4 * std::numbers::pi * u;
    return Vec3(p + (0.6 * std::cos(s) + 0.12 * std::sin(2 * s)) * e1 + 0.45 * std::sin(s) * e2);
  };
}

// Cameras looking at the origin from 3.6 units along `direction` (perspective, 40 degrees), or
// along it (orthographic, 2.4 units high): the curves span 400-700 px of the 1280 x 800 view,
// as sketched curves do. The ink service fits strokes within 0.5 px (a few px at the ends), so
// the 0.5 % bound needs curves of a few hundred pixels.
view::Camera nearPerspective(const Vec3& direction) {
  return view::Camera::lookAt(3.6 * direction.normalized(), Vec3::Zero(), Vec3::UnitY(), 40.0, 1280,
                              800);
}
view::Camera nearOrthographic(const Vec3& direction) {
  view::Camera c = nearPerspective(direction);
  c.projection = view::Projection::Orthographic;
  c.orthoHeight = 2.4;
  return c;
}

// The generator of the extrusion tests: an arc of radius 0.8 in the plane y = 0, facing the
// cameras below (+x, +z side).
Curve3 generatorArc() {
  return [](double u) {
    const double a = 0.2 + 1.8 * u;
    return Vec3(0.8 * std::cos(a), 0.0, 0.8 * std::sin(a));
  };
}

// A curve on the arc extruded along unit d: the arc's inner part, rising and falling along d.
Curve3 curveOnExtrusion(const Vec3& d) {
  return [d](double u) {
    const double a = 0.35 + 1.5 * u;
    const double h = 0.15 + 0.45 * std::sin(1.4 * std::numbers::pi * u);
    return Vec3(Vec3(0.8 * std::cos(a), 0.0, 0.8 * std::sin(a)) + h * d);
  };
}

std::vector<view::Camera> cameras() {
  return {nearPerspective({3.5, 2.0, 5.0}), nearOrthographic({3.5, 2.0, 5.0}),
          nearPerspective({1.5, 3.0, 4.5}), nearOrthographic({2.0, -1.5, 5.0})};
}

std::string cameraName(const view::Camera& c) {
  return (c.projection == view::Projection::Perspective ? "perspective from "
                                                        : "orthographic from ") +
         std::to_string(c.eye.x()) + "," + std::to_string(c.eye.y()) + "," +
         std::to_string(c.eye.z());
}

TEST(OrthoPlaneTool, KnownCurvesComeBackWithinHalfAPercentAndOnThePlane) {
  const Vec3 point(0.2, -0.1, 0.3);
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 k = Vec3::Unit(axis);
    const Curve3 truth = curveInPlane(point, k);
    const char* name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
    // Oblique views of the plane at sketchability 0.81 and 0.71 (the paper tumbles to 0.8).
    const Vec3 e1 = Vec3::Unit((axis + 1) % 3);
    const Vec3 e2 = Vec3::Unit((axis + 2) % 3);
    for (const view::Camera& camera :
         {nearPerspective(k + 0.6 * e1 + 0.4 * e2), nearOrthographic(k + 0.6 * e1 + 0.4 * e2),
          nearPerspective(k - 0.5 * e1 + 0.5 * e2), nearOrthographic(k - 0.5 * e1 + 0.5 * e2)}) {
      SCOPED_TRACE(std::string(name) + " " + cameraName(camera));
      session::Session s = sessionWithCamera(camera);
      s.apply(strokeEvent(camera, truth, 500, "ortho_plane",
                          {{"point", {point.x(), point.y(), point.z()}}, {"axis", name}}));
      s.document().validate();
      ASSERT_EQ(s.document().curveCount(), 1U);
      const document::Curve& c = s.document().layers[0].curves[0];
      EXPECT_EQ(c.tool, "ortho_plane");
      EXPECT_EQ(c.type, "planar");
      const double size = sizeOf(truth);
      expectClean(c.points, truth);
      for (const Vec3& p : c.points) {
        EXPECT_NEAR(p[axis], point[axis], 1e-9);
      }
      // Its ends are the curve's ends.
      EXPECT_LT((c.points.front() - truth(0.0)).norm(), 0.015 * size);
      EXPECT_LT((c.points.back() - truth(1.0)).norm(), 0.015 * size);
    }
  }
}

TEST(OrthoPlaneTool, NoisyStrokesStayWithinOnePercent) {
  const Curve3 truth = curveInPlane({0.0, 0.0, 0.0}, Vec3::UnitY());
  for (const view::Camera& camera : cameras()) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(cameraName(camera) + " seed " + std::to_string(seed));
      session::Session s = sessionWithCamera(camera);
      s.apply(strokeEvent(camera, truth, 500, "ortho_plane", {{"axis", "y"}}, 1.0, seed));
      const document::Curve& c = s.document().layers[0].curves[0];
      expectWithin(c.points, truth, 0.01, 0.03);
    }
  }
}

TEST(OrthoPlaneTool, RaysMissingThePlaneNameTheSample) {
  // The plane z = 9 lies behind a camera at z = 5 looking down -z.
  const view::Camera camera = perspectiveFrom({0.0, 0.0, 5.0});
  session::Session s = sessionWithCamera(camera);
  const auto e = skein::testing::strokeThrough({{10, 10}, {40, 60}, {90, 80}}, "ortho_plane",
                                               {{"point", {0, 0, 9}}, {"axis", "z"}});
  const std::string message = errorOf([&] { s.apply(e); });
  EXPECT_NE(message.find("sample 0"), std::string::npos) << message;
  EXPECT_EQ(s.document().curveCount(), 0U);
  // Seen edge-on by an orthographic camera, the plane y = 0 misses every ray.
  const view::Camera edgeOn = orthographicFrom({0.0, 0.0, 5.0});
  session::Session o = sessionWithCamera(edgeOn);
  const std::string edge = errorOf([&] {
    o.apply(
        skein::testing::strokeThrough({{300, 200}, {500, 420}}, "ortho_plane", {{"axis", "y"}}));
  });
  EXPECT_NE(edge.find("sample"), std::string::npos) << edge;
}

TEST(OrthoPlaneTool, BadOptionsAreClearErrors) {
  const view::Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  session::Session s = sessionWithCamera(camera);
  const auto stroke = [](nlohmann::json options) {
    return skein::testing::strokeThrough({{100, 100}, {300, 200}}, "ortho_plane",
                                         std::move(options));
  };
  const std::string unknown = errorOf([&] { s.apply(stroke({{"axis", "x"}, {"bogus", 1}})); });
  EXPECT_NE(unknown.find("bogus"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("point"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("axis"), std::string::npos) << unknown;
  const std::string badAxis = errorOf([&] { s.apply(stroke({{"axis", "w"}})); });
  EXPECT_NE(badAxis.find("axis"), std::string::npos) << badAxis;
  EXPECT_NE(badAxis.find("\"x\""), std::string::npos) << badAxis;
  const std::string noAxis = errorOf([&] { s.apply(stroke(nlohmann::json::object())); });
  EXPECT_NE(noAxis.find("axis"), std::string::npos) << noAxis;
  const std::string badPoint = errorOf([&] {
    s.apply(stroke({{"axis", "x"}, {"point", {1, 2}}}));
  });
  EXPECT_NE(badPoint.find("point"), std::string::npos) << badPoint;
  EXPECT_EQ(s.events().size(), 1U);
}

TEST(OrthoPlaneTool, PresetsGuidesAndTheLiveStroke) {
  const view::Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  session::Session s = sessionWithCamera(camera);
  const Tool& tool = s.tools().get("ortho_plane");
  const auto presets = tool.presets(s.toolContext());
  ASSERT_EQ(presets.size(), 3U);
  EXPECT_EQ(presets[0].options.at("axis"), "x");
  const OptionsPtr options = parseToolOptions(tool, {{"axis", "z"}});
  for (const Polyline3& line : tool.guides(s.toolContext(), *options)) {
    for (const Vec3& p : line) {
      EXPECT_NEAR(p.z(), 0.0, 1e-12);  // the grid lies on z = 0 through the (empty) scene centre
    }
  }
  const Curve3 truth = curveInPlane({0, 0, 0}, Vec3::UnitZ());
  const auto e = strokeEvent(camera, truth, 300, "ortho_plane", {{"axis", "z"}}, 0.7, 4);
  const auto live = s.beginStroke(e, camera);
  live->extend(e.stroke.points);
  const auto result = live->preview().curvesOf(PreviewRole::Result);
  ASSERT_EQ(result.size(), 1U);
  EXPECT_EQ(result[0].size(), e.stroke.points.size());
  EXPECT_NE(live->preview().message.find("sketchability"), std::string::npos);
  session::Session replayed = sessionWithCamera(camera);
  session::Session livePath = sessionWithCamera(camera);
  expectLiveEqualsReplay(livePath, replayed, e);
}

// A session holding the generator arc as a curve ("c1"), drawn with the plane tool on y = 0
// (exactly: the plane tool projects every sample).
session::Session sessionWithGenerator(const view::Camera& camera) {
  const view::Camera drawn = perspectiveFrom({1.0, 4.0, 3.0});
  session::Session s = sessionWithCamera(drawn);
  s.apply(skein::testing::strokeThrough(
      skein::testing::projectAll(drawn, view::testing::sample3(generatorArc(), 300)), "plane",
      skein::testing::planeOptions({0, 0, 0}, {0, 1, 0})));
  s.apply(session::CameraEvent{camera});
  return s;
}

void expectExtrusionRecovers(const std::string& tool, const nlohmann::json& options,
                             const Vec3& d) {
  const Curve3 truth = curveOnExtrusion(d.normalized());
  for (const view::Camera& camera : cameras()) {
    for (unsigned seed = 0; seed <= 3; ++seed) {
      SCOPED_TRACE(tool + " " + cameraName(camera) + " seed " + std::to_string(seed));
      session::Session s = sessionWithGenerator(camera);
      ASSERT_EQ(s.document().curveCount(), 1U);
      const std::string generator = s.document().layers[0].curves[0].id;
      nlohmann::json o = options;
      o["curve"] = generator;
      s.apply(strokeEvent(camera, truth, 500, tool, o, seed == 0 ? 0.0 : 1.0, seed));
      s.document().validate();
      ASSERT_EQ(s.document().curveCount(), 2U);
      const document::Curve& c = s.document().layers[0].curves[1];
      EXPECT_EQ(c.tool, tool);
      EXPECT_EQ(c.type, "extruded");
      const double size = sizeOf(truth);
      if (seed == 0) {
        expectClean(c.points, truth);
        EXPECT_LT((c.points.front() - truth(0.0)).norm(), 0.015 * size);
        EXPECT_LT((c.points.back() - truth(1.0)).norm(), 0.015 * size);
      } else {
        expectWithin(c.points, truth, 0.01, 0.03);
      }
    }
  }
}

TEST(OrthoExtrudeTool, KnownCurvesOnTheExtrusionComeBack) {
  expectExtrusionRecovers("ortho_extrude", {{"axis", "y"}}, Vec3::UnitY());
}

TEST(ObliqueExtrudeTool, KnownCurvesOnTheExtrusionComeBack) {
  const Vec3 d(0.3, 1.0, 0.2);
  expectExtrusionRecovers("oblique_extrude", {{"direction", {d.x(), d.y(), d.z()}}}, d);
}

TEST(OrthoExtrudeTool, NeedsACurve) {
  const view::Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  session::Session empty = sessionWithCamera(camera);
  for (const std::string tool : {"ortho_extrude", "oblique_extrude"}) {
    const std::optional<std::string> why = empty.tools().get(tool).poll(empty.toolContext());
    ASSERT_TRUE(why.has_value());
    EXPECT_NE(why->find("no curve"), std::string::npos) << *why;
    EXPECT_TRUE(empty.tools().get(tool).presets(empty.toolContext()).empty());
  }
  session::Session s = sessionWithGenerator(camera);
  const auto stroke = [](nlohmann::json options) {
    return skein::testing::strokeThrough({{600, 300}, {700, 400}}, "ortho_extrude",
                                         std::move(options));
  };
  const std::string missing = errorOf([&] { s.apply(stroke({{"curve", "c99"}, {"axis", "y"}})); });
  EXPECT_NE(missing.find("c99"), std::string::npos) << missing;
  // Without a curve option and without a selection: says what it expected.
  const std::string none = errorOf([&] { s.apply(stroke({{"axis", "y"}})); });
  EXPECT_NE(none.find("curve"), std::string::npos) << none;
  const std::string unknown = errorOf([&] {
    s.apply(stroke({{"curve", "c1"}, {"axis", "y"}, {"height", 2}}));
  });
  EXPECT_NE(unknown.find("height"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("curve, axis"), std::string::npos) << unknown;
  const std::string zero = errorOf([&] {
    s.apply(skein::testing::strokeThrough({{600, 300}, {700, 400}}, "oblique_extrude",
                                          {{"curve", "c1"}, {"direction", {0, 0, 0}}}));
  });
  EXPECT_NE(zero.find("direction"), std::string::npos) << zero;
  // Presets offer the newest curve along each axis.
  const auto presets = s.tools().get("ortho_extrude").presets(s.toolContext());
  ASSERT_EQ(presets.size(), 3U);
  EXPECT_EQ(presets[1].options.at("curve"), s.document().layers[0].curves[0].id);
}

TEST(OrthoExtrudeTool, RaysBesideTheSurfaceNameTheSample) {
  const view::Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  session::Session s = sessionWithGenerator(camera);
  const std::string id = s.document().layers[0].curves[0].id;
  // A stroke in the viewport's corner, far beside the arc's extrusion along y.
  const std::string message = errorOf([&] {
    s.apply(skein::testing::strokeThrough({{5, 400}, {20, 420}, {40, 430}}, "ortho_extrude",
                                          {{"curve", id}, {"axis", "y"}}));
  });
  EXPECT_NE(message.find("sample 0"), std::string::npos) << message;
}

TEST(ExtrudeTools, TheLiveStrokeGivesTheEditOfReplay) {
  const view::Camera camera = orthographicFrom({3.5, 2.0, 5.0});
  const Vec3 d = Vec3(0.3, 1.0, 0.2).normalized();
  for (const std::string tool : {"ortho_extrude", "oblique_extrude"}) {
    session::Session live = sessionWithGenerator(camera);
    session::Session replayed = sessionWithGenerator(camera);
    const std::string id = live.document().layers[0].curves[0].id;
    nlohmann::json options = {{"curve", id}};
    if (tool == "ortho_extrude") {
      options["axis"] = "y";
    } else {
      options["direction"] = {d.x(), d.y(), d.z()};
    }
    const auto e =
        strokeEvent(camera, curveOnExtrusion(tool == "ortho_extrude" ? Vec3::UnitY() : d), 400,
                    tool, options, 0.8, 2);
    const auto op = live.beginStroke(e, camera);
    op->extend(e.stroke.points);
    EXPECT_EQ(op->preview().curvesOf(PreviewRole::Result).front().size(), e.stroke.points.size());
    EXPECT_FALSE(live.tools()
                     .get(tool)
                     .guides(live.toolContext(), *parseToolOptions(live.tools().get(tool), options))
                     .empty());
    expectLiveEqualsReplay(live, replayed, e);
  }
}

}  // namespace
}  // namespace skein::tools::methods3d
