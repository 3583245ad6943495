#include "skein/error.h"
#include "skein/io/camera_json.h"
#include "skein/io/session_json.h"

#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace skein::io {
namespace {

const std::filesystem::path kSessions =
    std::filesystem::path(skein::testing::testDataDir()) / "sessions";

std::string errorOf(const nlohmann::json& session) {
  try {
    parseSession(session, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

nlohmann::json minimal(nlohmann::json event) {
  return {{"skein_session", 1}, {"events", {std::move(event)}}};
}

TEST(SessionJson, ReadsTheDocumentedExample) {
  const SessionFile f = readSessionFile(kSessions / "plane_basic.json");
  ASSERT_EQ(f.scene.layers.size(), 1U);
  EXPECT_EQ(f.scene.layers[0].name, "base");
  ASSERT_EQ(f.scene.layers[0].meshes.size(), 2U);
  EXPECT_EQ(f.scene.layers[0].meshes[0].source, "builtin:sphere");
  EXPECT_EQ(f.scene.layers[0].meshes[0].params.at("radius"), 1.0);
  EXPECT_EQ(f.scene.layers[0].meshes[1].transform(0, 3), 2.0);
  ASSERT_EQ(f.events.size(), 7U);
  const auto& camera = std::get<session::CameraEvent>(f.events[0]).camera;
  EXPECT_EQ(camera.width, 1280);
  EXPECT_EQ(camera.projection, view::Projection::Perspective);
  const auto& stroke = std::get<session::StrokeEvent>(f.events[1]);
  EXPECT_EQ(stroke.tool, "plane");
  EXPECT_EQ(stroke.options.at("plane").at("normal"), nlohmann::json({0, 0, 1}));
  ASSERT_EQ(stroke.stroke.points.size(), 4U);
  EXPECT_EQ(stroke.stroke.points[2].timeMs, 16.0);
  EXPECT_EQ(stroke.stroke.points[2].pressure, 0.8);
  const auto& twoD = std::get<session::StrokeEvent>(f.events[2]);
  EXPECT_EQ(twoD.stroke.points[1].pressure, 1.0);  // [x, y] points default to full pressure
  const auto& ortho = std::get<session::CameraEvent>(f.events[5]).camera;
  EXPECT_EQ(ortho.projection, view::Projection::Orthographic);
  EXPECT_EQ(ortho.orthoHeight, 4.0);
  EXPECT_EQ(f.baseDir, kSessions);
}

TEST(SessionJson, RoundTripsEventsExactly) {
  const SessionFile f = readSessionFile(kSessions / "plane_basic.json");
  const nlohmann::json written = sessionToJson(f.scene, f.events);
  const SessionFile back = parseSession(nlohmann::json::parse(written.dump()), f.baseDir);
  EXPECT_EQ(back.scene, f.scene);
  ASSERT_EQ(back.events.size(), f.events.size());
  for (std::size_t i = 0; i < f.events.size(); ++i) {
    EXPECT_EQ(back.events[i], f.events[i]) << "event " << i;
  }
}

// A tablet's tilt is read and written with its sample; a sample without one is written as before
// (four numbers), so files of pens without tilt, and of mice, do not change.
TEST(SessionJson, TiltIsKeptWithItsSampleAndWrittenOnlyWhenThePenReportedOne) {
  const nlohmann::json stroke = {
      {"type", "stroke"},
      {"tool", "ink"},
      {"points", {{1, 2, 0, 0.5, 0.25, -0.5}, {3, 4, 8, 0.75}, {5, 6, 16, 1, 0, 0.125}}}};
  const SessionFile f = parseSession(minimal(stroke), {});
  const auto& points = std::get<session::StrokeEvent>(f.events.at(0)).stroke.points;
  ASSERT_EQ(points.size(), 3U);
  EXPECT_EQ(points[0].tilt, Vec2(0.25, -0.5));
  EXPECT_EQ(points[1].tilt, Vec2::Zero());
  EXPECT_EQ(points[2].tilt, Vec2(0.0, 0.125));
  const nlohmann::json written = sessionToJson(f.scene, f.events);
  const nlohmann::json& out = written.at("events").at(0).at("points");
  EXPECT_EQ(out.at(0), nlohmann::json({1, 2, 0, 0.5, 0.25, -0.5}));
  EXPECT_EQ(out.at(1), nlohmann::json({3, 4, 8, 0.75}));
  EXPECT_EQ(out.at(2), nlohmann::json({5, 6, 16, 1, 0, 0.125}));
  EXPECT_EQ(parseSession(nlohmann::json::parse(written.dump()), {}).events, f.events);
}

TEST(SessionJson, CameraRoundTripKeepsEveryBit) {
  view::Camera c =
      view::Camera::lookAt({0.1, 0.2 / 3.0, 5}, {1e-7, 0, 0}, {0, 1, 0}, 37.3, 999, 77);
  c.projection = view::Projection::Orthographic;
  c.orthoHeight = 2.0 / 3.0;
  const nlohmann::json j = nlohmann::json::parse(cameraToJson(c).dump());
  EXPECT_EQ(cameraFromJson(JsonReader(j, "camera")), c);
}

TEST(SessionJson, ErrorsNameTheField) {
  const nlohmann::json camera = {{"type", "camera"}, {"eye", {0, 0, 5}}, {"target", {0, 0, 0}}};
  EXPECT_NE(errorOf(nlohmann::json::object()).find("skein_session"), std::string::npos);
  EXPECT_NE(errorOf({{"skein_session", 2}}).find("format version 1"), std::string::npos);
  EXPECT_NE(errorOf(minimal({{"type", "dance"}})).find("events[0].type"), std::string::npos);
  nlohmann::json bad = camera;
  bad["eye"] = {0, 0};
  EXPECT_NE(errorOf(minimal(bad)).find("events[0].eye"), std::string::npos);
  bad = camera;
  bad["target"] = {0, 0, 5};
  EXPECT_NE(errorOf(minimal(bad)).find("coincide"), std::string::npos);
  bad = camera;
  bad["projection"] = "fisheye";
  EXPECT_NE(errorOf(minimal(bad)).find("events[0].projection"), std::string::npos);
  bad = camera;
  bad["viewport"] = {640, -1};
  EXPECT_NE(errorOf(minimal(bad)).find("viewport"), std::string::npos);

  const nlohmann::json stroke = {
      {"type", "stroke"}, {"tool", "plane"}, {"points", {{1, 2}, {3, 4}}}};
  bad = stroke;
  bad["points"] = {{1, 2}};
  EXPECT_NE(errorOf(minimal(bad)).find("expected at least 2 points, found 1"), std::string::npos);
  bad["points"] = nlohmann::json::array();
  EXPECT_NE(errorOf(minimal(bad)).find("found 0"), std::string::npos);
  bad["points"] = {{1, 2}, {3, 4, 5}};
  EXPECT_NE(errorOf(minimal(bad)).find("events[0].points[1]"), std::string::npos);
  bad["points"] = {{1, 2}, {3, "4"}};
  EXPECT_NE(errorOf(minimal(bad)).find("events[0].points[1][1]"), std::string::npos);
  bad["points"] = {{1, 2, 0, 1}, {3, 4, 5, 1.5}};
  EXPECT_NE(errorOf(minimal(bad)).find("pressure"), std::string::npos);
  bad["points"] = {{1, 2, 9, 1}, {3, 4, 5, 1}};
  EXPECT_NE(errorOf(minimal(bad)).find("backwards"), std::string::npos);
  bad["points"] = {{1, 2, 0, 1, 0}, {3, 4, 5, 1}};  // a tilt needs both components
  EXPECT_NE(errorOf(minimal(bad)).find("events[0].points[0]"), std::string::npos);
  bad["points"] = {{1, 2, 0, 1, 0.5, -1.25}, {3, 4, 5, 1}};
  EXPECT_NE(errorOf(minimal(bad)).find("tilt in [-1, 1]"), std::string::npos);
  bad["points"] = {{1, 2}, {1, 2}};
  EXPECT_NE(errorOf(minimal(bad)).find("same pixel"), std::string::npos);
  // A "type" or a command's "name" that is not a string is an error naming it (no library
  // exception).
  EXPECT_NE(errorOf(minimal({{"type", 5}})).find("events[0].type"), std::string::npos);
  EXPECT_NE(errorOf(minimal({{"type", "command"}, {"name", 7}})).find("events[0].name"),
            std::string::npos);
  bad = stroke;
  bad.erase("tool");
  EXPECT_NE(errorOf(minimal(bad)).find("events[0].tool: missing"), std::string::npos);
  // A number too large for a double is bad input, not a crash.
  try {
    parseJsonText(R"({"skein_session": 1, "events": [
        {"type": "stroke", "tool": "plane", "points": [[1, 2], [1e999, 4]]}]})",
                  "huge.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("huge.json: invalid JSON"), std::string::npos) << e.what();
  }
  nlohmann::json layers = {{"skein_session", 1},
                           {"layers", {{{"name", "a"}, {"meshes", {{{"radius", 1}}}}}}}};
  EXPECT_NE(errorOf(layers).find("layers[0].meshes[0].source"), std::string::npos);
}

TEST(SessionJson, InvalidJsonGivesTheLineAndColumn) {
  try {
    parseJsonText("{\n  \"skein_session\": 1,\n  \"events\": [,]\n}", "s.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: invalid JSON at line 3"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(readSessionFile(kSessions / "no_such_session.json"), InputError);
}

}  // namespace
}  // namespace skein::io
