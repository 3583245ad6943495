// What the app draws of the axis widget: the global axes always, the selection's widget when
// there is one (red, green, blue), and the chosen method's name and sketch surface.
#include "app/axis_widget_view.h"

#include "skein/tools/gestures/auto_tool.h"

#include <gtest/gtest.h>

namespace skein::app {
namespace {

const view::Camera kCamera =
    view::Camera::lookAt({3, 2.5, 6}, {0, 0, 0}, {0, 1, 0}, 40.0, 1600, 1000);

TEST(AxisWidgetView, GlobalAxesAlwaysAndTheSelectionsWidgetWhenSelected) {
  document::Document doc;
  const PaperOverlay none = axisWidgetOverlay(doc, kCamera);
  ASSERT_EQ(none.shapes.size(), 3U);  // the global x, y, z
  const Vec2 origin = kCamera.project(Vec3::Zero()).head<2>();
  for (const PaperShape& line : none.shapes) {
    EXPECT_LT((line.points.front() - origin).norm(), 1e-9);
    EXPECT_LT(line.color[3], 1.0f);  // pale
  }
  EXPECT_GT(none.shapes[0].color[0], none.shapes[0].color[2]);  // x red
  EXPECT_GT(none.shapes[1].color[1], none.shapes[1].color[0]);  // y green
  EXPECT_GT(none.shapes[2].color[2], none.shapes[2].color[1]);  // z blue
  EXPECT_EQ(methodLabel(doc), "method: default");
  // A selection and a method chosen on it (tool state as the auto tool leaves it).
  tools::gestures::Selection sel;
  sel.point = Vec3(0.2, 0.3, 0.1);
  const tools::gestures::Method m{
      "ortho_plane", {{"point", {0.2, 0.3, 0.1}}, {"axis", "x"}}, "span", kCamera};
  doc.toolState.set(tools::gestures::kMethodKey,
                    document::makeData(tools::gestures::kMethodKey, m));
  doc.toolState.set(tools::gestures::kSelectionKey,
                    document::makeData(tools::gestures::kSelectionKey, sel));
  const PaperOverlay both = axisWidgetOverlay(doc, kCamera);
  ASSERT_EQ(both.shapes.size(), 3U + 3U + 1U);  // and a dot at the selected point
  EXPECT_LT((both.shapes[3].points.front() - Vec2(kCamera.project(sel.point).head<2>())).norm(),
            1e-9);
  EXPECT_EQ(both.shapes[3].color[3], 1.0f);
  EXPECT_TRUE(both.shapes.back().filled);
  EXPECT_EQ(methodLabel(doc), "method: ortho_plane (normal x through (0.2, 0.3, 0.1))");
}

// The auto tool shows the chosen method's sketch surface: its guides, fill and sketchability.
TEST(AxisWidgetView, TheChosenMethodsSketchSurfaceIsDrawn) {
  session::Session s(session::SceneSpec{});
  s.apply(session::CameraEvent{kCamera});
  const tools::Tool& autoTool = s.tools().get("auto");
  const tools::OptionsPtr options = tools::parseToolOptions(autoTool, nlohmann::json::object());
  const auto methodGuides = [&](const session::Session& session, const view::Camera& camera) {
    return autoTool.guides(session.toolContext(camera), *options);
  };
  EXPECT_TRUE(methodGuides(s, kCamera).empty());
  EXPECT_FALSE(autoTool.sketchability(s.toolContext(kCamera), *options));
  // A span across the global x and y axes (through their middles) picks the plane z = 0.
  const tools::gestures::AxisWidgetImage w =
      tools::gestures::axisWidgetImage(kCamera, Vec3::Zero());
  const Vec2 a = 0.5 * (w.axes[0].start + w.axes[0].end);
  const Vec2 b = 0.5 * (w.axes[1].start + w.axes[1].end);
  session::StrokeEvent span;
  span.tool = "auto";
  for (int i = 0; i < 40; ++i) {
    const double t = i / 39.0;
    const double f = t * t * t * (10 - 15 * t + 6 * t * t);
    span.stroke.points.push_back({a + 0.3 * (a - b) + f * 1.6 * (b - a), 15.0 * i, 1.0});
  }
  s.apply(span);
  ASSERT_EQ(methodLabel(s.document()), "method: ortho_plane (normal z through (0, 0, 0))");
  const std::vector<Polyline3> grid = methodGuides(s, kCamera);
  ASSERT_FALSE(grid.empty());
  // The plane z = 0 through the origin seen from (3, 2.5, 6): |n . v| = 6 / |(3, 2.5, 6)|.
  const std::optional<double> seen = autoTool.sketchability(s.toolContext(kCamera), *options);
  ASSERT_TRUE(seen);
  EXPECT_NEAR(*seen, 6.0 / std::sqrt(9.0 + 6.25 + 36.0), 1e-12);
  EXPECT_FALSE(autoTool.surfaceFill(s.toolContext(kCamera), *options).vertices.empty());
  for (const Polyline3& line : grid) {
    for (const Vec3& p : line) {
      EXPECT_NEAR(p.z(), 0.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace skein::app
