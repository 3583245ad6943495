// The shell tool through the session: a stroke over a sphere on a new layer becomes curves of the
// drawing layer with SecondSkin's types; replay, the live stroke and undo agree; modifiers,
// force_type and symmetry do what they say; bad options and strokes are clear errors.
#include "skein/error.h"
#include "skein/io/model_json.h"
#include "skein/session/session.h"
#include "skein/tools/shell/shell_tool.h"

#include "support/session_builders.h"
#include "tools/shell/shell_test_scene.h"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

namespace skein::tools::shell {
namespace {

using session::CameraEvent;
using session::CommandEvent;
using session::Event;
using session::Session;
using session::StrokeEvent;
using skein::testing::strokeThrough;

using testing::kCamera;
using testing::kCentre;
using testing::setup;
using testing::sphereScene;

Session shellSession() {
  Session s(sphereScene());
  s.applyAll(setup());
  return s;
}

// Pixels on a circular arc about `centre` of radius `r` px from angle a0 to a1 (radians, y down).
std::vector<Vec2> arc(const Vec2& centre, double r, double a0, double a1, int n = 40) {
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    out.emplace_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

// Pixels on a straight segment.
std::vector<Vec2> line(const Vec2& a, const Vec2& b, int n = 30) {
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) {
    out.emplace_back(a + (b - a) * i / n);
  }
  return out;
}

StrokeEvent shellStroke(const std::vector<Vec2>& pixels, nlohmann::json options = {},
                        std::vector<std::string> modifiers = {}) {
  StrokeEvent e =
      strokeThrough(pixels, "shell", options.is_null() ? nlohmann::json::object() : options);
  e.stroke.modifiers = std::move(modifiers);
  return e;
}

// A gentle stroke across the sphere, both ends off it: a tangent plane curve.
StrokeEvent acrossStroke(std::vector<std::string> modifiers = {}) {
  return shellStroke(
      arc(kCentre + Vec2(0, 400), 400, -std::numbers::pi / 2 - 0.45, -std::numbers::pi / 2 + 0.45),
      {}, std::move(modifiers));
}

// A stroke from inside the silhouette straight out along the projected normal: a normal plane.
StrokeEvent normalStroke() {
  return shellStroke(line(kCentre + Vec2(60, -20), kCentre + Vec2(200, -20 * 200.0 / 60)));
}

// Half a circle 20 px outside the silhouette, all off the sphere: a (matched) shell contour.
StrokeEvent contourStroke() {
  return shellStroke(arc(kCentre, 131, -std::numbers::pi * 0.9, -std::numbers::pi * 0.1));
}

const ShellInfo& infoOf(const document::Curve& c) {
  const auto* info = c.data.get<ShellInfo>("shell.info");
  if (info == nullptr) {
    throw std::logic_error("curve " + c.id + " has no shell.info");
  }
  return *info;
}

std::string errorOf(Session& s, const Event& e) {
  try {
    s.apply(e);
  } catch (const InputError& err) {
    return err.what();
  }
  return "";
}

// The largest distance of a point from the best plane through the points (smallest singular
// direction of the centred points).
double planarity(const Polyline3& points) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) {
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& p : points) {
    cov += (p - mean) * (p - mean).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
  const Vec3 n = eig.eigenvectors().col(0);
  double worst = 0.0;
  for (const Vec3& p : points) {
    worst = std::max(worst, std::abs(n.dot(p - mean)));
  }
  return worst;
}

TEST(ShellTool, AStrokeOverTheSphereBecomesCurvesOfTheDrawingLayer) {
  Session s = shellSession();
  EXPECT_EQ(s.baseLayer(), "base");
  s.apply(acrossStroke());
  s.document().validate();
  const document::Layer& shell = s.document().layer("shell");
  ASSERT_FALSE(shell.curves.empty());
  EXPECT_TRUE(s.document().layer("base").curves.empty());
  for (const document::Curve& c : shell.curves) {
    EXPECT_EQ(c.tool, "shell");
    const ShellInfo& info = infoOf(c);
    EXPECT_EQ(c.type, curveTypeName(info.inferred));
    EXPECT_EQ(info.baseLayer, "base");
    EXPECT_EQ(info.pieces, shell.curves.size());
    ASSERT_NE(c.data.get<double>("shell.height"), nullptr);
    EXPECT_GE(*c.data.get<double>("shell.height"), 0.0);
    const auto* heights = c.data.get<std::vector<double>>("shell.heights");
    ASSERT_NE(heights, nullptr);
    EXPECT_EQ(heights->size(), c.points.size());
  }
  // The model's event entry has the stages and the pieces' types.
  const nlohmann::json model = io::modelToJson(s);
  const nlohmann::json& stages = model["events"][0]["stages"];
  for (const char* stage : {"classify", "context", "infer", "fitness"}) {
    EXPECT_TRUE(stages.contains(stage)) << stage;
  }
  EXPECT_EQ(model["curves"][0]["data"]["shell.info"]["value"]["base_layer"], "base");
}

TEST(ShellTool, ReplayAndTheLiveStrokeGiveTheSameDocument) {
  const std::vector<StrokeEvent> strokes = {acrossStroke(), normalStroke(), contourStroke()};
  Session direct = shellSession();
  Session live = shellSession();
  std::vector<Event> events = setup();
  for (const StrokeEvent& e : strokes) {
    direct.apply(e);
    events.emplace_back(e);
    StrokeEvent header = e;
    header.stroke.points.clear();
    const auto drawing = live.beginStroke(header, kCamera);
    for (const document::StrokePoint& p : e.stroke.points) {
      drawing->extend({&p, 1});
    }
    EXPECT_FALSE(drawing->preview().curves.empty());
    EXPECT_EQ(drawing->preview().message.rfind("shell:", 0), 0U) << drawing->preview().message;
    live.apply(e, drawing.get());
    EXPECT_TRUE(live.timings().back().reusedLiveStroke);
  }
  Session replayed(sphereScene());
  replayed.applyAll(events);
  EXPECT_EQ(replayed.document(), direct.document());
  EXPECT_EQ(live.document(), direct.document());
}

// The incremental preview reads the stroke in full on fullPreviewDue's schedule only (every 4
// samples up to 32, then after 1/8 more: about 30 readings for 400 samples, not 400); at each
// full reading it is ShellTool::preview of the stroke so far, and in between that reading with
// the new samples appended to its last curve. finish() equals apply() (the test above).
TEST(ShellTool, ThePreviewReadsTheStrokeInFullOnlyNowAndThen) {
  EXPECT_FALSE(tools::shell::fullPreviewDue(1, 0));
  EXPECT_TRUE(tools::shell::fullPreviewDue(2, 0));
  EXPECT_FALSE(tools::shell::fullPreviewDue(5, 2));
  EXPECT_TRUE(tools::shell::fullPreviewDue(6, 2));
  EXPECT_FALSE(tools::shell::fullPreviewDue(224, 200));
  EXPECT_TRUE(tools::shell::fullPreviewDue(225, 200));
  std::size_t readings = 0;
  std::size_t last = 0;
  for (std::size_t n = 1; n <= 400; ++n) {
    if (tools::shell::fullPreviewDue(n, last)) {
      ++readings;
      last = n;
    }
  }
  EXPECT_GE(readings, 10U);
  EXPECT_LE(readings, 32U);

  Session live = shellSession();
  const StrokeEvent e = acrossStroke();
  StrokeEvent header = e;
  header.stroke.points.clear();
  const auto drawing = live.beginStroke(header, kCamera);
  std::size_t lastFull = 0;
  tools::Preview full;
  std::size_t checkedFull = 0;
  std::size_t checkedBetween = 0;
  for (const document::StrokePoint& p : e.stroke.points) {
    drawing->extend({&p, 1});
    const std::size_t n = drawing->event().stroke.distinctPositions().size();
    if (tools::shell::fullPreviewDue(n, lastFull)) {
      // A stroke fed the samples so far at once reads them in full.
      const auto whole = live.beginStroke(header, kCamera);
      whole->extend(drawing->event().stroke.points);
      full = whole->preview();
      lastFull = n;
      EXPECT_EQ(drawing->preview(), full) << n << " samples";
      ++checkedFull;
    } else if (!full.curves.empty() && n > lastFull) {
      const tools::Preview& now = drawing->preview();
      ASSERT_EQ(now.curves.size(), full.curves.size());
      EXPECT_EQ(now.curves.back().points.size(), full.curves.back().points.size() + n - lastFull);
      EXPECT_EQ(now.curves.front().points.front(), full.curves.front().points.front());
      ++checkedBetween;
    }
  }
  EXPECT_GE(checkedFull, 3U);
  EXPECT_GE(checkedBetween, 3U);
}

TEST(ShellTool, TheStrokesAreReadAsTheTypesAViewerSees) {
  Session s = shellSession();
  s.apply(acrossStroke());
  const std::size_t across = s.document().layer("shell").curves.size();
  EXPECT_EQ(infoOf(s.document().layer("shell").curves.front()).classified, CurveType::TangentPlane);
  s.apply(normalStroke());
  const document::Curve& normal = s.document().layer("shell").curves.at(across);
  EXPECT_EQ(infoOf(normal).classified, CurveType::NormalPlane);
  s.apply(contourStroke());
  const document::Curve& contour = s.document().layer("shell").curves.back();
  EXPECT_EQ(infoOf(contour).classified, CurveType::ShellContour);
  EXPECT_TRUE(infoOf(contour).matched);
}

TEST(ShellTool, AKnownNormalCurveProjectedIntoTheViewComesBack) {
  // Ground truth: the segment leaving the unit sphere along its normal at p, 0.8 units long,
  // projected into the camera and drawn; it must come back within 1 % of the base's bounding-box
  // diagonal (2 sqrt(3)).
  session::SceneSpec scene;
  scene.layers.push_back(
      {"base", {{"builtin:sphere", {{"radius", 1.0}, {"resolution", 256}}, Mat4::Identity()}}});
  Session s(scene);
  s.applyAll(setup());
  const Vec3 p = Vec3(0.55, 0.35, 0.0).normalized() * 1.0;
  const Vec3 onSphere = Vec3(p.x(), p.y(), std::sqrt(1.0 - p.squaredNorm() * 0.5)).normalized();
  std::vector<Vec3> truth;
  for (int i = 0; i <= 40; ++i) {
    truth.emplace_back(onSphere * (1.0 + 0.8 * i / 40.0));
  }
  s.apply(shellStroke(skein::testing::projectAll(kCamera, truth)));
  const std::vector<document::Curve>& curves = s.document().layer("shell").curves;
  ASSERT_EQ(curves.size(), 1U);
  EXPECT_EQ(curves[0].type, "normal_plane");
  ASSERT_EQ(curves[0].points.size(), truth.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    worst = std::max(worst, (curves[0].points[i] - truth[i]).norm());
  }
  EXPECT_LT(worst, 0.01 * 2.0 * std::sqrt(3.0)) << worst;
}

TEST(ShellTool, ShiftSwapsShellProjectionAndTangentPlane) {
  Session s = shellSession();
  s.apply(acrossStroke({"shift"}));
  const document::Curve& c = s.document().layer("shell").curves.front();
  EXPECT_TRUE(infoOf(c).swapped);
  EXPECT_EQ(infoOf(c).classified, CurveType::TangentPlane);
  if (!infoOf(c).fellBack) {
    EXPECT_EQ(c.type, "shell_projection");
  }
}

TEST(ShellTool, SpaceForcesThePlanarReading) {
  Session s = shellSession();
  s.apply(acrossStroke({"space"}));
  for (const document::Curve& c : s.document().layer("shell").curves) {
    EXPECT_TRUE(infoOf(c).planar);
    EXPECT_LT(planarity(c.points), 1e-6) << c.type;
  }
}

TEST(ShellTool, ForceTypeOverridesTheType) {
  Session s = shellSession();
  s.apply(
      shellStroke(acrossStroke().stroke.distinctPositions(), {{"force_type", "shell_projection"}}));
  ASSERT_EQ(s.document().layer("shell").curves.size(), 1U);
  const document::Curve& c = s.document().layer("shell").curves.front();
  EXPECT_TRUE(infoOf(c).forced);
  EXPECT_TRUE(c.type == "shell_projection" || c.type == "planar_fallback") << c.type;

  const std::string fallback = errorOf(s, shellStroke(acrossStroke().stroke.distinctPositions(),
                                                      {{"force_type", "planar_fallback"}}));
  EXPECT_NE(fallback.find("force_type"), std::string::npos) << fallback;
  const std::string unknown = errorOf(
      s, shellStroke(acrossStroke().stroke.distinctPositions(), {{"force_type", "spiral"}}));
  EXPECT_NE(unknown.find("force_type"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("spiral"), std::string::npos) << unknown;
  const std::string bogus =
      errorOf(s, shellStroke(acrossStroke().stroke.distinctPositions(), {{"bogus", 1}}));
  EXPECT_NE(bogus.find("tool 'shell' has no option 'bogus'"), std::string::npos) << bogus;
  const std::string plane =
      errorOf(s, shellStroke(acrossStroke().stroke.distinctPositions(),
                             {{"symmetry", {{"point", {0, 0, 0}}, {"normal", {0, 0, 0}}}}}));
  EXPECT_NE(plane.find("symmetry.normal: expected a non-zero normal"), std::string::npos) << plane;
  EXPECT_EQ(s.document().layer("shell").curves.size(), 1U);  // nothing else was added
}

TEST(ShellTool, SymmetryMirrorsEveryNewCurve) {
  Session s = shellSession();
  s.apply(shellStroke(normalStroke().stroke.distinctPositions(),
                      {{"symmetry", {{"point", {0, 0, 0}}, {"normal", {2, 0, 0}}}}}));
  const std::vector<document::Curve>& curves = s.document().layer("shell").curves;
  ASSERT_EQ(curves.size() % 2, 0U);
  ASSERT_FALSE(curves.empty());
  for (std::size_t i = 0; i < curves.size(); i += 2) {
    EXPECT_FALSE(infoOf(curves[i]).mirrored);
    EXPECT_TRUE(infoOf(curves[i + 1]).mirrored);
    ASSERT_EQ(curves[i].points.size(), curves[i + 1].points.size());
    for (std::size_t k = 0; k < curves[i].points.size(); ++k) {
      const Vec3 p = curves[i].points[k];
      EXPECT_LT((curves[i + 1].points[k] - Vec3(-p.x(), p.y(), p.z())).norm(), 1e-12);
    }
  }
}

TEST(ShellTool, AStrokeStartingAtACurveEndSnapsToIt) {
  Session s = shellSession();
  s.apply(normalStroke());
  const document::Curve first = s.document().layer("shell").curves.back();
  // From the normal curve's outer end, a stroke around the sphere.
  const Vec2 end = kCamera.project(first.points.back()).head<2>();
  std::vector<Vec2> pixels = line(end + Vec2(3, 2), end + Vec2(40, 140));
  s.apply(shellStroke(pixels));
  EXPECT_TRUE(infoOf(s.document().layer("shell").curves.at(1)).snappedStart);
  EXPECT_EQ(infoOf(s.document().layer("shell").curves.at(1)).startAnchor, first.id);
  EXPECT_LT((s.document().layer("shell").curves.at(1).points.front() - first.points.back()).norm(),
            1e-6);
}

TEST(ShellTool, UndoAndRedoTakeTheCurvesAwayAndBack) {
  Session s = shellSession();
  const document::Document before = s.document();
  s.apply(acrossStroke());
  const document::Document after = s.document();
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_EQ(s.document().layers, before.layers);  // ids are never reused: the counters moved on
  s.apply(CommandEvent{"redo", nlohmann::json::object()});
  EXPECT_EQ(s.document(), after);
}

TEST(ShellTool, DegenerateStrokesAreClearErrors) {
  Session s = shellSession();
  StrokeEvent tap = shellStroke({kCentre, kCentre});
  EXPECT_NE(errorOf(s, tap).find("points"), std::string::npos);
  StrokeEvent nan = shellStroke({kCentre, {std::nan(""), 3.0}});
  EXPECT_NE(errorOf(s, nan).find("points"), std::string::npos);
  // A preview of one point is empty, never an error.
  const auto drawing = s.beginStroke(shellStroke({}), kCamera);
  const document::StrokePoint one{kCentre, 0.0, 1.0};
  drawing->extend({&one, 1});
  EXPECT_TRUE(drawing->preview().curves.empty());
  // A locked drawing layer refuses the stroke.
  s.apply(CommandEvent{"set_layer_locked", {{"layer", "shell"}, {"locked", true}}});
  EXPECT_NE(errorOf(s, acrossStroke()).find("locked"), std::string::npos);
  EXPECT_TRUE(s.document().layer("shell").curves.empty());
}

}  // namespace
}  // namespace skein::tools::shell
