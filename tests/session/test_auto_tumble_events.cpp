// Auto-tumble recorded as camera events: the path for a chosen sketch surface, applied through
// Session::apply, ends where the surface is sketchable (> 0.8, computed here by hand from the
// plane's normal and the eye), is empty when the view is good already, and replays to the same
// camera from the journal's form of the events.
#include "skein/error.h"
#include "skein/io/session_json.h"
#include "skein/session/auto_tumble_events.h"
#include "skein/session/session.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skein::session {
namespace {

Session sessionFrom(const Vec3& eye) {
  Session s(SceneSpec{});
  s.apply(CameraEvent{view::Camera::lookAt(eye, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800), 0.0});
  return s;
}

// |n . v| for the plane z = 0 through the origin (the empty scene's centre), v towards the eye.
double planeZSketchability(const view::Camera& c) {
  return std::abs((c.eye - Vec3::Zero()).normalized().z());
}

const nlohmann::json kPlaneZ = {{"axis", "z"}};

TEST(AutoTumbleEvents, APlaneSeenNearlyEdgeOnTurnsUntilItIsSketchable) {
  // The plane z = 0 seen at sketchability 0.1.
  Session s = sessionFrom(5.0 * Vec3(std::sqrt(1.0 - 0.01), 0.0, 0.1));
  ASSERT_NEAR(planeZSketchability(s.camera()), 0.1, 1e-12);
  const view::Camera start = s.camera();
  const AutoTumbleEvents path = autoTumbleEvents(s, "ortho_plane", kPlaneZ);
  ASSERT_TRUE(path.startSketchability.has_value());
  EXPECT_NEAR(*path.startSketchability, 0.1, 1e-12);
  EXPECT_TRUE(path.reached);
  EXPECT_TRUE(path.skipped.empty());
  // From 84.3 degrees off the normal to below 36.9 (acos 0.8), 3 degrees a camera: 16 to 20.
  EXPECT_GE(path.events.size(), 16U);
  EXPECT_LE(path.events.size(), 20U);
  double previous = planeZSketchability(start);
  for (const CameraEvent& e : path.events) {
    EXPECT_FALSE(e.atMs.has_value());
    // Each camera turns about the target, keeping its distance; sketchability rises.
    EXPECT_EQ(e.camera.target, start.target);
    EXPECT_NEAR((e.camera.eye - e.camera.target).norm(), 5.0, 1e-9);
    EXPECT_GT(planeZSketchability(e.camera), previous);
    previous = planeZSketchability(e.camera);
    s.apply(CameraEvent{e.camera, 16.0 * static_cast<double>(&e - path.events.data() + 1)});
  }
  EXPECT_GT(planeZSketchability(s.camera()), 0.8);
  EXPECT_NEAR(planeZSketchability(s.camera()), path.finalSketchability, 1e-12);
  // Done: asking again gives no path.
  EXPECT_TRUE(autoTumbleEvents(s, "ortho_plane", kPlaneZ).events.empty());

  // Replayed from the events in their file form, the session reaches the same camera.
  Session replayed(SceneSpec{});
  for (const Event& e : s.events()) {
    const nlohmann::json text = nlohmann::json::parse(io::eventToJson(e).dump());
    replayed.apply(io::eventFromJson(json::JsonReader(text, "event")));
  }
  EXPECT_EQ(replayed.camera(), s.camera());
  EXPECT_EQ(replayed.document(), s.document());
  // And the path is deterministic.
  Session again = sessionFrom(start.eye);
  const AutoTumbleEvents twice = autoTumbleEvents(again, "ortho_plane", kPlaneZ);
  ASSERT_EQ(twice.events.size(), path.events.size());
  EXPECT_EQ(twice.events, path.events);
}

TEST(AutoTumbleEvents, NoPathWhenTheViewIsGoodOrThereIsNoSurface) {
  const Session good = sessionFrom(5.0 * Vec3(0.5, 0.0, std::sqrt(0.75)));  // 0.866 > 0.8
  const AutoTumbleEvents none = autoTumbleEvents(good, "ortho_plane", kPlaneZ);
  EXPECT_TRUE(none.events.empty());
  EXPECT_NEAR(*none.startSketchability, std::sqrt(0.75), 1e-12);
  EXPECT_TRUE(none.reached);
  // Just above the threshold: nothing; just below: a path.
  const double above = 0.8 + 1e-6;
  const double below = 0.8 - 1e-6;
  EXPECT_TRUE(autoTumbleEvents(sessionFrom(5.0 * Vec3(std::sqrt(1 - above * above), 0, above)),
                               "ortho_plane", kPlaneZ)
                  .events.empty());
  EXPECT_EQ(autoTumbleEvents(sessionFrom(5.0 * Vec3(std::sqrt(1 - below * below), 0, below)),
                             "ortho_plane", kPlaneZ)
                .events.size(),
            1U);
  // Tools without a sketch surface now: no sketchability, no path.
  const Session side = sessionFrom({5, 0, 0});
  for (const char* tool : {"ink", "auto", "symmetric", "epipolar"}) {
    const AutoTumbleEvents p = autoTumbleEvents(side, tool, nlohmann::json::object());
    EXPECT_FALSE(p.startSketchability.has_value()) << tool;
    EXPECT_TRUE(p.events.empty()) << tool;
  }
  // Bad input is a clear error.
  EXPECT_THROW(autoTumbleEvents(side, "bogus", nlohmann::json::object()), InputError);
  EXPECT_THROW(autoTumbleEvents(side, "ortho_plane", {{"axis", "w"}}), InputError);
  EXPECT_THROW(autoTumbleEvents(Session(SceneSpec{}), "ortho_plane", kPlaneZ), InputError);
}

TEST(AutoTumbleEvents, APendingSymmetricPairIsNotTurnedAwayFromItsView) {
  // A horizontal first stroke, symmetric about x = 0, from 45 degrees: sketchability 0, but
  // turning the view would make the tool refuse the mirror stroke, so no path is taken.
  Session s = sessionFrom(5.0 * Vec3(std::sqrt(0.5), 0.0, std::sqrt(0.5)));
  StrokeEvent first;
  first.tool = "symmetric";
  for (int i = 0; i < 4; ++i) {
    first.stroke.points.push_back({{440.0 + 120.0 * i, 400.0}, 8.0 * i, 1.0});
  }
  s.apply(first);
  const AutoTumbleEvents p = autoTumbleEvents(s, "symmetric", nlohmann::json::object());
  ASSERT_TRUE(p.startSketchability.has_value());
  EXPECT_LT(*p.startSketchability, 0.2);
  EXPECT_TRUE(p.events.empty());
  EXPECT_NE(p.skipped.find("view changed"), std::string::npos) << p.skipped;
  // Two-view epipolar after its first stroke: turning is what it needs.
  Session two = sessionFrom({0, 0, 5});
  first.tool = "epipolar";
  two.apply(first);
  const AutoTumbleEvents turn = autoTumbleEvents(two, "epipolar", nlohmann::json::object());
  EXPECT_FALSE(turn.events.empty());
  EXPECT_TRUE(turn.reached);
}

}  // namespace
}  // namespace skein::session
