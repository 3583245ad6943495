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

TEST(AxisWidgetView, TheChosenMethodsSketchSurfaceIsDrawn) {
  session::Session s(session::SceneSpec{});
  s.apply(session::CameraEvent{kCamera});
  EXPECT_TRUE(methodGuides(s, kCamera).empty());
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
  for (const Polyline3& line : grid) {
    for (const Vec3& p : line) {
      EXPECT_NEAR(p.z(), 0.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace skein::app
