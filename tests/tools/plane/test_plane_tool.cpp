#include "skein/error.h"
#include "skein/session/session.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/plane/plane_tool.h"

#include "support/polyline_distance.h"
#include "support/session_builders.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace skein::tools::plane {
namespace {

using skein::testing::farthestFrom;
using skein::testing::planeOptions;
using skein::testing::projectAll;
using skein::testing::rmsFrom;
using skein::testing::strokeThrough;

// A wavy closed-ish curve in the plane through `origin` spanned by unit u, v: the ground truth.
std::vector<Vec3> curveInPlane(const Vec3& origin, const Vec3& u, const Vec3& v, int n) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    const double s = 1.8 * std::numbers::pi * i / (n - 1);
    pts.push_back(origin + (1.2 * std::cos(s) + 0.1 * std::sin(5 * s)) * u + 0.7 * std::sin(s) * v);
  }
  return pts;
}

session::Session sessionWithCamera(const view::Camera& camera) {
  session::Session s(session::SceneSpec{});
  s.apply(session::CameraEvent{camera});
  return s;
}

// The result polyline of the live preview of a stroke fed all at once (empty when none).
Polyline3 previewPoints(const session::Session& s, const session::StrokeEvent& e) {
  const auto live = s.beginStroke(e, s.camera());
  live->extend(e.stroke.points);
  const std::vector<Polyline3> result = live->preview().curvesOf(PreviewRole::Result);
  return result.empty() ? Polyline3{} : result.front();
}

double sceneSize(const std::vector<Vec3>& pts) {
  geometry::BoundingBox b;
  for (const Vec3& p : pts) {
    b.extend(p);
  }
  return b.diagonal();
}

// Where the camera sees the points, as (x, y, 0) pixels.
std::vector<Vec3> inPixels(const view::Camera& camera, const std::vector<Vec3>& points) {
  std::vector<Vec3> out;
  for (const Vec2& p : projectAll(camera, points)) {
    out.emplace_back(p.x(), p.y(), 0.0);
  }
  return out;
}

// The truth, densely: curveInPlane at 20 times the samples.
std::vector<Vec3> dense(const Vec3& origin, const Vec3& u, const Vec3& v, int n) {
  return curveInPlane(origin, u, v, 20 * n);
}

// The curve follows the truth both ways (its points near the truth, and the truth near it)
// within 0.5 % of the truth's size, and has its world B-spline.
void expectRecovers(const document::Curve& c, const std::vector<Vec3>& truth) {
  const double size = sceneSize(truth);
  EXPECT_LE(farthestFrom(c.points, truth), 0.005 * size);
  EXPECT_LE(farthestFrom(truth, c.points), 0.005 * size);
  EXPECT_NE(c.data.get<ink::WorldSpline>(ink::kSplineKey), nullptr);
}

TEST(PlaneTool, RecoversAKnownPlanarCurve) {
  const Vec3 point(0.2, 0.1, 0.3);
  const Vec3 normal = Vec3(0.3, 1.0, 0.2).normalized();
  const Vec3 u = normal.cross(Vec3::UnitZ()).normalized();
  const Vec3 v = normal.cross(u);
  const std::vector<Vec3> truth = curveInPlane(point, u, v, 200);

  view::Camera persp = view::Camera::lookAt({1.0, 4.0, 5.0}, point, {0, 1, 0}, 40.0, 1280, 800);
  view::Camera ortho = persp;
  ortho.projection = view::Projection::Orthographic;
  ortho.orthoHeight = 4.0;
  for (const view::Camera& camera : {persp, ortho}) {
    session::Session s = sessionWithCamera(camera);
    // The file normal need not be unit length.
    s.apply(strokeThrough(projectAll(camera, truth), "plane", planeOptions(point, 3.0 * normal)));
    s.document().validate();
    ASSERT_EQ(s.document().curveCount(), 1U);
    const document::Curve& c = s.document().layers[0].curves[0];
    EXPECT_EQ(c.tool, "plane");
    EXPECT_EQ(c.type, "planar");
    expectRecovers(c, dense(point, u, v, 200));
    for (const Vec3& p : c.points) {
      EXPECT_NEAR(normal.dot(p - point), 0.0, 1e-9);  // on the plane
    }
  }
}

TEST(ViewPlaneTool, ProjectsOntoThePlaneFacingTheCameraThroughThePoint) {
  const view::Camera camera = view::Camera::lookAt({2, 1, 6}, {0, 0, 0}, {0, 1, 0}, 35.0, 800, 600);
  const Vec3 point(0.5, -0.2, 0.4);
  const Vec3 n = -camera.forward();
  const Vec3 u = camera.right();
  const Vec3 v = camera.trueUp();
  const std::vector<Vec3> truth = curveInPlane(point, u, v, 50);
  session::Session s = sessionWithCamera(camera);
  s.apply(strokeThrough(projectAll(camera, truth), "view_plane",
                        {{"point", {point.x(), point.y(), point.z()}}}));
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_EQ(c.tool, "view_plane");
  expectRecovers(c, dense(point, u, v, 50));
  for (const Vec3& p : c.points) {
    EXPECT_NEAR(n.dot(p - point), 0.0, 1e-9);
  }
}

TEST(ViewPlaneTool, DefaultsToTheSceneCentre) {
  session::SceneSpec scene;
  scene.layers.push_back({"base", {{"builtin:box", {{"center", {1, 2, 3}}}, Mat4::Identity()}}});
  session::Session s(scene);
  const view::Camera camera = view::Camera::lookAt({1, 2, 9}, {1, 2, 3}, {0, 1, 0}, 40, 640, 480);
  s.apply(session::CameraEvent{camera});
  s.apply(
      strokeThrough({{100, 100}, {200, 120}, {300, 200}}, "view_plane", nlohmann::json::object()));
  for (const Vec3& p : s.document().layers[0].curves[0].points) {
    EXPECT_NEAR(p.z(), 3.0, 1e-9);  // the plane z = 3 through the box centre faces the camera
  }
}

TEST(PlaneTool, RaysMissingThePlaneAreAClearError) {
  // A plane behind the camera (perspective), and a plane seen exactly edge-on (orthographic).
  const view::Camera camera = view::Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  session::Session s = sessionWithCamera(camera);
  const auto stroke =
      strokeThrough({{10, 10}, {20, 20}}, "plane", planeOptions({0, 0, 9}, {0, 0, 1}));
  try {
    s.apply(stroke);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stroke point 0"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.document().curveCount(), 0U);
  EXPECT_EQ(s.events().size(), 1U);  // the failed stroke was not recorded
  view::Camera ortho = camera;
  ortho.projection = view::Projection::Orthographic;
  EXPECT_THROW(projectOntoPlane(ortho, {{10, 10}}, {{0, 0, 0}, {0, 1, 0}}), InputError);
  // The preview of the same stroke is empty rather than an error.
  EXPECT_TRUE(previewPoints(s, stroke).empty());
}

TEST(PlaneTool, BadOptionsNameTheField) {
  auto expectError = [](const nlohmann::json& options, const std::string& fragment) {
    try {
      parsePlaneToolOptions(json::JsonReader(options, ""));
      FAIL() << "expected an InputError mentioning " << fragment;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError(nlohmann::json::object(), "plane");
  expectError({{"plane", {{"point", {0, 0, 0}}}}}, "plane.normal");
  expectError({{"plane", {{"point", {0, 0}}, {"normal", {0, 0, 1}}}}}, "plane.point");
  expectError({{"plane", {{"point", {0, 0, 0}}, {"normal", {0, 0, 0}}}}}, "plane.normal");
  expectError({{"plane", {{"point", {0, "x", 0}}, {"normal", {0, 0, 1}}}}}, "plane.point[1]");
}

TEST(PlaneTool, PreviewOfAPartialStrokeFollowsThePlane) {
  const view::Camera camera = view::Camera::lookAt({0, 3, 5}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  session::Session s = sessionWithCamera(camera);
  auto stroke = strokeThrough({{320, 240}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0}));
  const Polyline3 one = previewPoints(s, stroke);  // a single point is fine for a preview
  ASSERT_EQ(one.size(), 1U);
  EXPECT_NEAR(one[0].y(), 0.0, 1e-12);
  EXPECT_LE(one[0].norm(), 1e-9);  // the centre pixel looks at the target
}

TEST(PlaneTool, TheLiveOperationFedInPiecesGivesTheEditOfApply) {
  // Fed sample by sample, in uneven chunks, the operation's preview grows by the new samples
  // only, and its finished edit is the very edit that replaying the event gives.
  const view::Camera camera = view::Camera::lookAt({1, 3, 5}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  for (const std::string tool : {"plane", "view_plane"}) {
    session::Session live = sessionWithCamera(camera);
    session::Session replayed = sessionWithCamera(camera);
    const std::vector<Vec3> truth = curveInPlane({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 40);
    session::StrokeEvent e = strokeThrough(
        projectAll(camera, truth), tool,
        tool == "plane" ? planeOptions({0, 0, 0}, {0, 1, 0}) : nlohmann::json::object());
    e.stroke.points.insert(e.stroke.points.begin() + 5, e.stroke.points[5]);  // a repeated pixel
    for (std::size_t i = 6; i < e.stroke.points.size(); ++i) {
      e.stroke.points[i].timeMs += 8.0;
    }
    const auto stroke = live.beginStroke(e, camera);
    std::size_t fed = 0;
    for (std::size_t chunk = 1; fed < e.stroke.points.size(); chunk = chunk % 3 + 1) {
      const std::size_t n = std::min(chunk, e.stroke.points.size() - fed);
      const Polyline3 before = stroke->preview().curvesOf(PreviewRole::Result).front();
      stroke->extend(std::span(e.stroke.points).subspan(fed, n));
      fed += n;
      const Polyline3 after = stroke->preview().curvesOf(PreviewRole::Result).front();
      ASSERT_GE(after.size(), before.size());
      EXPECT_TRUE(std::equal(before.begin(), before.end(), after.begin()));  // only appended
    }
    EXPECT_EQ(stroke->event().stroke, e.stroke);
    live.apply(stroke->event(), stroke.get());
    replayed.apply(e);
    ASSERT_TRUE(live.timings().back().reusedLiveStroke);
    EXPECT_FALSE(replayed.timings().back().reusedLiveStroke);
    EXPECT_EQ(live.document(), replayed.document()) << tool;
    // The preview was the raw stroke, one point a distinct sample.
    EXPECT_EQ(stroke->preview().curvesOf(PreviewRole::Result).front().size(), truth.size());
    EXPECT_EQ(live.document().layers[0].curves[0].strokes[0].camera, camera);
  }
}

TEST(PlaneTool, ALiveStrokeBegunBeforeAnEditIsNotReused) {
  const view::Camera camera = view::Camera::lookAt({0, 3, 5}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  session::Session s = sessionWithCamera(camera);
  const auto e = strokeThrough({{100, 300}, {300, 320}, {500, 300}}, "plane",
                               planeOptions({0, 0, 0}, {0, 1, 0}));
  // A stroke elsewhere (over the first one it would oversketch it).
  const auto other = strokeThrough({{100, 400}, {300, 420}, {500, 400}}, "plane",
                                   planeOptions({0, 0, 0}, {0, 1, 0}));
  const auto stale = s.beginStroke(other, camera);
  stale->extend(other.stroke.points);
  s.apply(e);  // the document changed since the live stroke began
  s.apply(stale->event(), stale.get());
  EXPECT_FALSE(s.timings().back().reusedLiveStroke);
  EXPECT_EQ(s.document().curveCount(), 2U);
}

TEST(PlaneTool, APlaneThroughTheEyeIsAnError) {
  const view::Camera camera = view::Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  session::Session s = sessionWithCamera(camera);
  // The plane y = 0 contains the eye (0, 0, 5): every ray meets it at the eye.
  const auto e =
      strokeThrough({{100, 300}, {300, 320}}, "plane", planeOptions({0, 0, 0}, {0, 1, 0}));
  try {
    s.apply(e);
    FAIL() << "expected an InputError";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("passes through the camera's eye"), std::string::npos)
        << err.what();
  }
  const auto live = s.beginStroke(e, camera);
  live->extend(e.stroke.points);
  tools::StageTimes stages;
  EXPECT_THROW(s.apply(live->event(), live.get()), InputError);
  EXPECT_EQ(s.document().curveCount(), 0U);
}

TEST(PlaneTool, AnUnknownOptionIsAnErrorListingTheKnownOnes) {
  const view::Camera camera = view::Camera::lookAt({0, 3, 5}, {0, 0, 0}, {0, 1, 0}, 40, 640, 480);
  session::Session s = sessionWithCamera(camera);
  nlohmann::json options = planeOptions({0, 0, 0}, {0, 1, 0});
  options["bogus"] = 1;
  try {
    s.apply(strokeThrough({{100, 300}, {300, 320}}, "plane", options));
    FAIL() << "expected an InputError";
  } catch (const InputError& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("bogus: tool 'plane' has no option 'bogus'; its options are: plane"),
              std::string::npos)
        << what;
  }
  EXPECT_THROW(s.apply(strokeThrough({{100, 300}, {300, 320}}, "view_plane", {{"plane", 1}})),
               InputError);
}

TEST(PlaneTool, PresetsAndGuidesComeFromTheTool) {
  session::SceneSpec scene;
  scene.layers.push_back({"base", {{"builtin:sphere", {{"center", {1, 2, 3}}}, Mat4::Identity()}}});
  session::Session s(scene);
  const auto context = s.toolContext(view::Camera{});
  const PlaneTool tool;
  const std::vector<ToolPreset> presets = tool.presets(context);
  ASSERT_EQ(presets.size(), 3U);
  EXPECT_EQ(presets[0].label, "XY plane");
  const OptionsPtr xy = parseToolOptions(tool, presets[0].options);
  EXPECT_TRUE(optionsAs<PlaneToolOptions>(*xy).plane.normal.isApprox(Vec3::UnitZ()));
  for (const Polyline3& line : tool.guides(context, *xy)) {
    for (const Vec3& p : line) {
      EXPECT_NEAR(p.z(), 3.0, 1e-9);  // the grid lies in z = 3, through the sphere's centre
    }
  }
  EXPECT_TRUE(ViewPlaneTool().guides(context, ViewPlaneToolOptions{}).empty());
}

// A timed stroke event (at_ms) through the projected curve, with seeded pixel noise.
session::StrokeEvent timedStroke(const view::Camera& camera, const std::vector<Vec3>& curve,
                                 const std::string& tool, const nlohmann::json& options,
                                 double atMs, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Vec2> pixels = projectAll(camera, curve);
  for (Vec2& p : pixels) {
    p += Vec2(noise(rng), noise(rng));
  }
  session::StrokeEvent e = strokeThrough(pixels, tool, options);
  for (std::size_t i = 0; i < e.stroke.points.size(); ++i) {
    e.stroke.points[i].timeMs = static_cast<double>(i);  // 1 ms a sample: under a second
  }
  e.atMs = atMs;
  return e;
}

TEST(PlaneTool, StrokesAlongTheWetCurveRefineItInPlace) {
  // Three noisy strokes along a known planar curve, drawn in rhythm on the same plane: one
  // curve, replaced in place (same id), each stroke one undo step; a fourth stroke on another
  // plane starts a new curve (and dries the first).
  const view::Camera camera = view::Camera::lookAt({1, 3, 5}, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800);
  const Vec3 point(0, 0, 0);
  const Vec3 u(1, 0, 0);
  const Vec3 v(0, 0, 1);
  const std::vector<Vec3> truth = curveInPlane(point, u, v, 900);
  const nlohmann::json ground = planeOptions(point, {0, 1, 0});
  for (const std::string tool : {"plane", "view_plane"}) {
    session::Session s = sessionWithCamera(camera);
    const nlohmann::json options =
        tool == "plane" ? ground : nlohmann::json{{"point", {0.0, 0.0, 0.0}}};
    std::vector<Vec3> onPlane = truth;
    if (tool == "view_plane") {
      // The same curve on the view plane through the origin.
      onPlane = curveInPlane(point, camera.right(), camera.trueUp(), 900);
    }
    s.apply(timedStroke(camera, onPlane, tool, options, 1000, 1));
    const document::Id id = s.document().layers[0].curves[0].id;
    s.apply(timedStroke(camera, onPlane, tool, options, 2500, 2));
    s.apply(timedStroke(camera, onPlane, tool, options, 4000, 3));
    s.document().validate();
    ASSERT_EQ(s.document().curveCount(), 1U) << tool;
    const document::Curve& c = s.document().layers[0].curves[0];
    EXPECT_EQ(c.id, id);
    EXPECT_EQ(c.strokes.size(), 3U);
    EXPECT_NE(c.data.get<ink::WorldSpline>(ink::kSplineKey), nullptr);
    // In the camera's pixels (where the noise is, sigma = 1 px a stroke), the averaged curve is
    // within 0.75 px of the truth (RMS over its polyline's points, which crowd at the tight
    // bends; measured 0.55 and 0.63: the fit lets a miss below 4 sigma / sqrt(m) stand at a bend,
    // and the strokes share it) and covers all of it; its worst point is at an end (measured
    // 2.8 and 3.0 px, where the far end of the curve is drawn slowly: 0.4 px a sample).
    const std::vector<Vec3> seen = inPixels(camera, c.points);
    const std::vector<Vec3> seenTruth =
        inPixels(camera, curveInPlane(point, tool == "plane" ? u : camera.right(),
                                      tool == "plane" ? v : camera.trueUp(), 6000));
    EXPECT_LE(rmsFrom(seen, seenTruth), 0.75) << tool;
    EXPECT_LE(farthestFrom(seen, seenTruth), 3.5) << tool;
    EXPECT_LE(farthestFrom(seenTruth, seen), 3.5) << tool;
    const auto* wet = s.document().toolState.get<ink::WetCurve>(ink::kWetCurveKey);
    ASSERT_NE(wet, nullptr);
    EXPECT_EQ(wet->tool, tool);
    EXPECT_EQ(wet->spans.size(), 3U);
    // Undo steps back one stroke: the same curve with two strokes.
    s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
    ASSERT_EQ(s.document().curveCount(), 1U);
    EXPECT_EQ(s.document().layers[0].curves[0].strokes.size(), 2U);
    s.apply(session::CommandEvent{"redo", nlohmann::json::object()});
    // A stroke on another plane (for view_plane: through another point) is a new curve; after a
    // tap (ink_dry) dries that one, a stroke along it in rhythm oversketches it: it is redrawn,
    // in place.
    const nlohmann::json other = tool == "plane" ? planeOptions({0, 0.5, 0}, {0, 1, 0})
                                                 : nlohmann::json{{"point", {0.0, 0.5, 0.0}}};
    s.apply(timedStroke(camera, onPlane, tool, other, 5500, 4));
    s.document().validate();
    EXPECT_EQ(s.document().curveCount(), 2U) << tool;
    EXPECT_EQ(s.document().layers[0].curves[0].data.get<ink::StrokeCurves>(ink::kStrokeCurvesKey),
              nullptr);  // dried
    s.apply(session::CommandEvent{"ink_dry", nlohmann::json::object()});
    EXPECT_EQ(s.document().toolState.get<ink::WetCurve>(ink::kWetCurveKey), nullptr);
    const document::Id dried = s.document().layers[0].curves[1].id;
    s.apply(timedStroke(camera, onPlane, tool, other, 7000, 5));
    s.document().validate();
    ASSERT_EQ(s.document().curveCount(), 2U) << tool;
    EXPECT_EQ(s.document().layers[0].curves[1].id, dried) << tool;
    EXPECT_EQ(s.document().layers[0].curves[1].strokes.size(), 2U) << tool;
  }
}

// The wet curve after the events, checked: the document is valid after each.
const ink::WetCurve* applyAll(session::Session& s, const std::vector<session::Event>& events) {
  for (const session::Event& e : events) {
    s.apply(e);
    s.document().validate();
  }
  return s.document().toolState.get<ink::WetCurve>(ink::kWetCurveKey);
}

TEST(PlaneTool, AnotherCameraOnTheSamePlaneRefinesTheWetCurveAnEdgeOnOneDoesNot) {
  // The plane y = 0 seen from {1, 3, 5} (53 to 62 degrees off its normal over the curve); a stroke
  // along a known curve on it, then a second one from a camera moved a little (at most 57): the
  // second is mapped into the first camera through the plane and refines the same curve. From a
  // camera 80 degrees off the normal (near edge-on, past
  // InkOptions::maxPlaneViewAngleDeg = 70; 78 to 85 over the curve), it does not.
  const view::Camera first = view::Camera::lookAt({1, 3, 5}, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800);
  const view::Camera moved =
      view::Camera::lookAt({1.5, 3.4, 4.6}, {0.1, 0, 0}, {0, 1, 0}, 40, 1280, 800);
  const view::Camera edgeOn =
      view::Camera::lookAt({0, 0.9, 5.1}, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800);
  const Vec3 point(0, 0, 0);
  const std::vector<Vec3> truth = curveInPlane(point, {1, 0, 0}, {0, 0, 1}, 900);
  const nlohmann::json ground = planeOptions(point, {0, 1, 0});
  {
    session::Session s = sessionWithCamera(first);
    const ink::WetCurve* wet = applyAll(s, {timedStroke(first, truth, "plane", ground, 1000, 1),
                                            session::CameraEvent{moved, 2000.0},
                                            timedStroke(moved, truth, "plane", ground, 2500, 2)});
    ASSERT_EQ(s.document().curveCount(), 1U);
    ASSERT_NE(wet, nullptr);
    EXPECT_EQ(wet->spans.size(), 2U);
    EXPECT_TRUE(wet->camera == first);
    EXPECT_EQ(s.document().layers[0].curves[0].strokes.size(), 2U);
    // In the first camera's pixels (where the estimate is; sigma = 1 px a stroke), within the
    // bounds of the three strokes of one camera above: 0.75 px RMS, 3.5 px at worst both ways.
    const std::vector<Vec3> seen = inPixels(first, s.document().layers[0].curves[0].points);
    const std::vector<Vec3> seenTruth = inPixels(first, dense(point, {1, 0, 0}, {0, 0, 1}, 300));
    EXPECT_LE(rmsFrom(seen, seenTruth), 0.75);
    EXPECT_LE(farthestFrom(seen, seenTruth), 3.5);
    EXPECT_LE(farthestFrom(seenTruth, seen), 3.5);
    session::Session replayed(session::SceneSpec{});
    replayed.applyAll(s.events());
    EXPECT_EQ(replayed.document(), s.document());
  }
  {
    session::Session s = sessionWithCamera(first);
    const ink::WetCurve* wet = applyAll(s, {timedStroke(first, truth, "plane", ground, 1000, 1),
                                            session::CameraEvent{edgeOn, 2000.0},
                                            timedStroke(edgeOn, truth, "plane", ground, 2500, 2)});
    // Not refined: a new wet curve, or (run along the first, now dry) an oversketch of it.
    EXPECT_TRUE(wet == nullptr || wet->spans.size() == 1U);
  }
  {
    // Another plane from the moved camera: a new curve.
    session::Session s = sessionWithCamera(first);
    const ink::WetCurve* wet = applyAll(
        s,
        {timedStroke(first, truth, "plane", ground, 1000, 1), session::CameraEvent{moved, 2000.0},
         timedStroke(moved, truth, "plane", planeOptions({0, 0.3, 0}, {0, 1, 0}), 2500, 2)});
    EXPECT_EQ(s.document().curveCount(), 2U);
    ASSERT_NE(wet, nullptr);
    EXPECT_EQ(wet->spans.size(), 1U);
  }
}

TEST(ViewPlaneTool, ARollOfTheCameraKeepsTheViewPlaneAndRefinesAnOrbitDoesNot) {
  // The view plane through the origin is the same plane after a roll of the camera about its
  // view direction (the surface is the plane, not the camera); an orbit gives another plane.
  const view::Camera first = view::Camera::lookAt({1, 3, 5}, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800);
  view::Camera rolled = first;
  const double a = 25.0 * std::numbers::pi / 180.0;
  rolled.up = std::cos(a) * first.trueUp() + std::sin(a) * first.right();
  const view::Camera orbit =
      view::Camera::lookAt({1.3, 3, 4.8}, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800);
  const nlohmann::json options{{"point", {0.0, 0.0, 0.0}}};
  const std::vector<Vec3> onPlane = curveInPlane({0, 0, 0}, first.right(), first.trueUp(), 900);
  {
    session::Session s = sessionWithCamera(first);
    const ink::WetCurve* wet =
        applyAll(s, {timedStroke(first, onPlane, "view_plane", options, 1000, 1),
                     session::CameraEvent{rolled, 2000.0},
                     timedStroke(rolled, onPlane, "view_plane", options, 2500, 2)});
    ASSERT_EQ(s.document().curveCount(), 1U);
    ASSERT_NE(wet, nullptr);
    EXPECT_EQ(wet->spans.size(), 2U);
    const std::vector<Vec3> seen = inPixels(first, s.document().layers[0].curves[0].points);
    const std::vector<Vec3> seenTruth =
        inPixels(first, dense({0, 0, 0}, first.right(), first.trueUp(), 300));
    EXPECT_LE(rmsFrom(seen, seenTruth), 0.75);
    EXPECT_LE(farthestFrom(seen, seenTruth), 3.5);
    EXPECT_LE(farthestFrom(seenTruth, seen), 3.5);
  }
  {
    session::Session s = sessionWithCamera(first);
    const ink::WetCurve* wet =
        applyAll(s, {timedStroke(first, onPlane, "view_plane", options, 1000, 1),
                     session::CameraEvent{orbit, 2000.0},
                     timedStroke(orbit, onPlane, "view_plane", options, 2500, 2)});
    EXPECT_TRUE(wet == nullptr || wet->spans.size() == 1U);
  }
}

TEST(PlaneTool, AWavyPlanarCurveComesBackWithItsWaves) {
  // A wavy curve (ten waves around an ellipse, 4 % of its size high) drawn cleanly: the fitted
  // curve keeps the waves (within 0.5 % of its size), the fairness does not flatten them.
  const view::Camera camera =
      view::Camera::lookAt({0, 5, 0.01}, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800);
  std::vector<Vec3> truth;
  for (int i = 0; i < 4000; ++i) {
    const double a = 1.8 * std::numbers::pi * i / 3999;
    const double r = 1.0 + 0.05 * std::sin(10 * a);
    truth.emplace_back(1.2 * r * std::cos(a), 0.0, 0.8 * r * std::sin(a));
  }
  std::vector<Vec3> samples;
  for (std::size_t i = 0; i < truth.size(); i += 8) {
    samples.push_back(truth[i]);
  }
  session::Session s = sessionWithCamera(camera);
  s.apply(strokeThrough(projectAll(camera, samples), "plane", planeOptions({0, 0, 0}, {0, 1, 0})));
  expectRecovers(s.document().layers[0].curves[0], truth);
}

}  // namespace
}  // namespace skein::tools::plane
