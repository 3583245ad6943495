// Loops from shell strokes through the session: four strokes over a sphere that close a loop, and
// one stroke closed on itself, give the loop's Coons patch as a follow-up edit (its own undo
// step), the same as make_patch on those curves; the live preview shows the 2D loop; replay is
// equal; the patch makes a closed volume with the sphere.
#include "skein/error.h"
#include "skein/session/session.h"
#include "skein/tools/shell/shell_tool.h"

#include "support/session_builders.h"
#include "tools/shell/shell_test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skein::tools::shell {
namespace {
// A namespace of its own: a unity batch (cmake/unity.cmake) compiles this file with other
// tests whose helpers have the same names.
namespace shell_loops {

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

// Pixels on a straight segment, both ends included.
std::vector<Vec2> line(const Vec2& a, const Vec2& b, int n = 30) {
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) {
    out.emplace_back(a + (b - a) * i / n);
  }
  return out;
}

StrokeEvent shellStroke(const std::vector<Vec2>& pixels, nlohmann::json options = {}) {
  return strokeThrough(pixels, "shell", options.is_null() ? nlohmann::json::object() : options);
}

// The corners of a square of 100 px around the centre, all over the sphere, clockwise on screen.
std::vector<Vec2> squareCorners() {
  return {kCentre + Vec2(-50, -50), kCentre + Vec2(50, -50), kCentre + Vec2(50, 50),
          kCentre + Vec2(-50, 50)};
}

// The four sides of the square, each its own stroke from a corner to the next.
std::vector<StrokeEvent> squareStrokes(nlohmann::json options = {}) {
  const std::vector<Vec2> c = squareCorners();
  std::vector<StrokeEvent> out;
  for (std::size_t k = 0; k < 4; ++k) {
    out.push_back(shellStroke(line(c[k], c[(k + 1) % 4]), options));
  }
  return out;
}

// The square as one stroke that ends where it starts.
StrokeEvent closedSquareStroke() {
  const std::vector<Vec2> c = squareCorners();
  std::vector<Vec2> pixels;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::vector<Vec2> side = line(c[k], c[(k + 1) % 4]);
    pixels.insert(pixels.end(), pixels.empty() ? side.begin() : side.begin() + 1, side.end());
  }
  return shellStroke(pixels);
}

std::vector<document::Id> sorted(std::vector<document::Id> ids) {
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<document::Id> curveIds(const document::Layer& layer) {
  std::vector<document::Id> out;
  for (const document::Curve& c : layer.curves) {
    out.push_back(c.id);
  }
  return out;
}

// The largest distance from a point of `points` to the nearest vertex of `vertices`.
double farthestFrom(const Polyline3& points, const std::vector<Vec3>& vertices) {
  double worst = 0.0;
  for (const Vec3& p : points) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& v : vertices) {
      best = std::min(best, (p - v).norm());
    }
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(ShellLoops, FourStrokesClosingALoopOverASphereMakeItsPatch) {
  Session s(sphereScene());
  s.applyAll(setup());
  const std::vector<StrokeEvent> strokes = squareStrokes();
  for (std::size_t k = 0; k < 3; ++k) {
    s.apply(strokes[k]);
    s.document().validate();
    EXPECT_TRUE(s.document().layer("shell").surfaces.empty()) << "stroke " << k;
  }
  s.apply(strokes[3]);
  s.document().validate();
  const document::Layer& layer = s.document().layer("shell");
  ASSERT_EQ(layer.curves.size(), 4U);
  ASSERT_EQ(layer.surfaces.size(), 1U);
  const document::Surface& patch = layer.surfaces[0];
  EXPECT_EQ(patch.type, "coons");
  EXPECT_EQ(sorted(patch.boundary), sorted(curveIds(layer)));
  EXPECT_EQ(patch.boundary.front(), layer.curves.back().id);  // the closing curve first
  EXPECT_EQ(patch.grid.rows, 17U);
  EXPECT_EQ(patch.grid.columns, 17U);
  EXPECT_EQ(patch.vertices.size(), 17U * 17U);
  // The patch passes through its boundary curves (at the grid's resolution) and lies near the
  // sphere (a Coons patch of curves over a sphere sags inside it between them).
  for (const document::Curve& c : layer.curves) {
    EXPECT_LT(farthestFrom(c.points, patch.vertices), 0.05) << c.id;
  }
  for (const Vec3& v : patch.vertices) {
    EXPECT_GT(v.norm(), 0.9);  // measured: down to 0.928 at the middle
    EXPECT_LT(v.norm(), 1.5);
  }
  // The same as make_patch on those curves.
  Session manual(sphereScene());
  manual.applyAll(setup());
  for (const StrokeEvent& e : squareStrokes({{"patch", false}})) {
    manual.apply(e);
  }
  EXPECT_TRUE(manual.document().layer("shell").surfaces.empty());
  nlohmann::json ids = nlohmann::json::array();
  for (const document::Id& id : patch.boundary) {
    ids.push_back(id);
  }
  manual.apply(CommandEvent{"make_patch", {{"curves", ids}}});
  ASSERT_EQ(manual.document().layer("shell").surfaces.size(), 1U);
  EXPECT_EQ(manual.document().layer("shell").surfaces[0].vertices, patch.vertices);
  EXPECT_EQ(manual.document().layer("shell").surfaces[0].boundary, patch.boundary);
}

TEST(ShellLoops, UndoTakesThePatchAwayThenTheCurveAndReplayIsEqual) {
  Session s(sphereScene());
  std::vector<Event> events = setup();
  s.applyAll(events);
  for (const StrokeEvent& e : squareStrokes()) {
    s.apply(e);
    events.emplace_back(e);
  }
  const document::Document closed = s.document();
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  s.document().validate();
  EXPECT_TRUE(s.document().layer("shell").surfaces.empty());
  EXPECT_EQ(s.document().layer("shell").curves.size(), 4U);
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  s.document().validate();
  EXPECT_EQ(s.document().layer("shell").curves.size(), 3U);
  s.apply(CommandEvent{"redo", nlohmann::json::object()});
  s.apply(CommandEvent{"redo", nlohmann::json::object()});
  s.document().validate();
  EXPECT_EQ(s.document(), closed);
  Session replayed(sphereScene());
  replayed.applyAll(events);
  EXPECT_EQ(replayed.document(), closed);
}

TEST(ShellLoops, TheLivePreviewShowsTheLoopAboutToClose) {
  Session s(sphereScene());
  s.applyAll(setup());
  const std::vector<StrokeEvent> strokes = squareStrokes();
  for (std::size_t k = 0; k < 3; ++k) {
    s.apply(strokes[k]);
  }
  // The third stroke's preview (the second one drawn again) closes nothing.
  StrokeEvent header = strokes[3];
  header.stroke.points.clear();
  const auto drawing = s.beginStroke(header, kCamera);
  const std::size_t half = strokes[3].stroke.points.size() / 2;
  for (std::size_t i = 0; i < half; ++i) {
    drawing->extend({&strokes[3].stroke.points[i], 1});
  }
  EXPECT_TRUE(drawing->preview().loops.empty());
  EXPECT_TRUE(drawing->preview().patches.empty());
  for (std::size_t i = half; i < strokes[3].stroke.points.size(); ++i) {
    drawing->extend({&strokes[3].stroke.points[i], 1});
  }
  const Preview preview = drawing->preview();
  ASSERT_EQ(preview.loops.size(), 1U) << preview.message;
  EXPECT_NE(preview.message.find("closes a loop of 4 curves"), std::string::npos)
      << preview.message;
  // A closed pixel polyline through the square's corners.
  const geometry::Polyline2& loop = preview.loops[0];
  ASSERT_GE(loop.size(), 5U);
  EXPECT_EQ(loop.front(), loop.back());
  for (const Vec2& corner : squareCorners()) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& p : loop) {
      best = std::min(best, (p - corner).norm());
    }
    EXPECT_LT(best, 2.0) << corner.transpose();
  }
  // The shaded patch the loop would make: a 9 x 9 Coons grid of the same loop, so its vertices
  // are among the 17 x 17 patch's (every other row and column).
  ASSERT_EQ(preview.patches.size(), 1U);
  EXPECT_EQ(preview.patches[0].vertices.size(), 81U);
  EXPECT_EQ(preview.patches[0].triangles.size(), 2U * 8U * 8U);
  s.apply(strokes[3], drawing.get());
  ASSERT_EQ(s.document().layer("shell").surfaces.size(), 1U);
  const document::Surface& patch = s.document().layer("shell").surfaces[0];
  EXPECT_LT(farthestFrom(preview.patches[0].vertices, patch.vertices), 1e-6);
}

TEST(ShellLoops, AStrokeClosedOnItselfIsALoopOfItsPiecesAndAPatch) {
  Session s(sphereScene());
  s.applyAll(setup());
  s.apply(closedSquareStroke());
  s.document().validate();
  const document::Layer& layer = s.document().layer("shell");
  ASSERT_GE(layer.curves.size(), 2U);
  ASSERT_EQ(layer.surfaces.size(), 1U);
  EXPECT_EQ(layer.surfaces[0].boundary, curveIds(layer));  // the pieces in stroke order
  EXPECT_EQ(layer.surfaces[0].grid.rows, 17U);
  // The pieces share their joints exactly: each starts at the point where the one before it
  // ends, the last ends at the first's start.
  for (std::size_t k = 0; k < layer.curves.size(); ++k) {
    const Vec3& end = layer.curves[k].points.back();
    const Vec3& next = layer.curves[(k + 1) % layer.curves.size()].points.front();
    EXPECT_EQ(end, next) << k;
  }
  s.apply(CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_TRUE(s.document().layer("shell").surfaces.empty());
  EXPECT_FALSE(s.document().layer("shell").curves.empty());
}

// A square of 180 px, its corners just outside the silhouette (in the air, about 0.12 from the
// sphere), its sides read as shell projections (shift swaps the tangent-plane reading of a
// straight stroke): curves on the offset sphere at the corners' height, whose patch stays over
// the sphere. (Strokes wholly over the sphere would have height 0: curves on the sphere.)
std::vector<StrokeEvent> shellProjectionSquare() {
  const std::vector<Vec2> c = {kCentre + Vec2(-90, -90), kCentre + Vec2(90, -90),
                               kCentre + Vec2(90, 90), kCentre + Vec2(-90, 90)};
  std::vector<StrokeEvent> strokes;
  for (std::size_t k = 0; k < 4; ++k) {
    strokes.push_back(shellStroke(line(c[k], c[(k + 1) % 4])));
    strokes.back().stroke.modifiers = {"shift"};
  }
  return strokes;
}

TEST(ShellLoops, ThePatchOfShellProjectionsMakesAClosedVolumeWithTheSphere) {
  Session s(sphereScene());
  s.applyAll(setup());
  for (const StrokeEvent& e : shellProjectionSquare()) {
    s.apply(e);
  }
  const document::Layer& layer = s.document().layer("shell");
  for (const document::Curve& c : layer.curves) {
    EXPECT_EQ(c.type, "shell_projection") << c.id;
  }
  for (const Vec3& v : layer.surfaces.at(0).vertices) {
    EXPECT_GT(v.norm(), 1.05);  // over the sphere everywhere (measured: down to 1.124)
  }
  const document::Id surface = layer.surfaces.at(0).id;
  s.apply(CommandEvent{"make_volume", {{"surface", surface}}});
  s.document().validate();
  ASSERT_EQ(s.document().layer("shell").volumes.size(), 1U);
  EXPECT_TRUE(s.document().layer("shell").volumes[0].closed);
}

TEST(ShellLoops, APatchDippingIntoTheSphereMakesNoClosedVolume) {
  // Straight strokes read as tangent-plane curves: four straight lines touching the shell, whose
  // Coons patch (nearly flat) cuts into the sphere in the middle; its volume folds over itself.
  Session s(sphereScene());
  s.applyAll(setup());
  for (const StrokeEvent& e : squareStrokes()) {
    s.apply(e);
  }
  const document::Layer& layer = s.document().layer("shell");
  double lowest = 2.0;
  for (const Vec3& v : layer.surfaces.at(0).vertices) {
    lowest = std::min(lowest, v.norm());
  }
  EXPECT_LT(lowest, 0.98);  // measured: 0.928
  s.apply(CommandEvent{"make_volume", {{"surface", layer.surfaces.at(0).id}}});
  s.document().validate();
  ASSERT_EQ(s.document().layer("shell").volumes.size(), 1U);
  EXPECT_FALSE(s.document().layer("shell").volumes[0].closed);
}

TEST(ShellLoops, PatchFalseMakesNoPatchAndBadValuesAreErrors) {
  Session s(sphereScene());
  s.applyAll(setup());
  for (const StrokeEvent& e : squareStrokes({{"patch", false}})) {
    s.apply(e);
  }
  EXPECT_EQ(s.document().layer("shell").curves.size(), 4U);
  EXPECT_TRUE(s.document().layer("shell").surfaces.empty());
  try {
    s.apply(shellStroke(line(kCentre, kCentre + Vec2(30, 30)), {{"patch", 3}}));
    ADD_FAILURE() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("true or false"), std::string::npos) << err.what();
  }
}

}  // namespace shell_loops
}  // namespace
}  // namespace skein::tools::shell
