// The axis widget's geometry and the classification of spans and flicks on it, against
// hand-built cameras; the widget's image is computed here independently (by hand for an
// orthographic view, by projecting the world axes for perspective ones).
#include "skein/error.h"
#include "skein/tools/gestures/axis_widget.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::tools::gestures {
namespace {

using geometry::Axis;

constexpr double kDeg = std::numbers::pi / 180.0;

// Front view, orthographic, 2 units high in 1000 px: 500 px a unit, origin at (800, 500).
view::Camera frontOrtho() {
  view::Camera c = view::Camera::lookAt({0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 40.0, 1600, 1000);
  c.projection = view::Projection::Orthographic;
  c.orthoHeight = 2.0;
  c.validate();
  return c;
}

view::Camera oblique() {
  return view::Camera::lookAt({4, 3, 5}, {0, 0, 0}, {0, 1, 0}, 40.0, 1600, 1000);
}

// The tip pixel of an axis of the widget at p, computed without the widget code: the world
// length is 80 px at p's depth (focal length h / (2 tan(fov / 2)) px), then projected.
Vec2 tipPx(const view::Camera& camera, const Vec3& p, Axis axis, double lengthPx = 80.0) {
  const Vec3 forward = (camera.target - camera.eye).normalized();
  const double depth = forward.dot(p - camera.eye);
  const double focal = camera.height / (2.0 * std::tan(0.5 * camera.fovYDeg * kDeg));
  const double world = lengthPx * depth / focal;
  return camera.project(p + world * geometry::axisVector(axis)).head<2>();
}

Vec2 rotated(const Vec2& v, double deg) {
  const double c = std::cos(deg * kDeg);
  const double s = std::sin(deg * kDeg);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// Whether the segments cross (own test: opposite signs of the 2D cross products).
bool crosses(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const auto side = [](const Vec2& o, const Vec2& e, const Vec2& p) {
    const Vec2 u = e - o;
    const Vec2 w = p - o;
    return u.x() * w.y() - u.y() * w.x();
  };
  return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

TEST(AxisWidget, ImageInAFrontOrthographicViewByHand) {
  const AxisWidgetImage w = axisWidgetImage(frontOrtho(), {0.2, 0.1, 0.0});
  ASSERT_TRUE(w.visible);
  EXPECT_NEAR(w.worldLength, 80.0 / 500.0, 1e-12);
  EXPECT_LT((w.originPx - Vec2(900, 450)).norm(), 1e-9);
  EXPECT_LT((w.axes[0].end - Vec2(980, 450)).norm(), 1e-9);  // x to the right
  EXPECT_LT((w.axes[1].end - Vec2(900, 370)).norm(), 1e-9);  // y up (pixel y down)
  EXPECT_LT(w.axes[2].lengthPx(), 1e-9);                     // z seen end-on
  const auto segments = axisWidgetSegments(w);
  EXPECT_LT((segments[1].second - Vec3(0.2, 0.1 + 0.16, 0.0)).norm(), 1e-12);
}

TEST(AxisWidget, ImageInAnObliquePerspectiveViewMatchesTheProjectedAxes) {
  const view::Camera k = oblique();
  const Vec3 p(0.3, 0.2, -0.1);
  const AxisWidgetImage w = axisWidgetImage(k, p);
  EXPECT_LT((w.originPx - Vec2(k.project(p).head<2>())).norm(), 1e-9);
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT((w.axes.at(a).end - tipPx(k, p, static_cast<Axis>(a))).norm(), 1e-6) << a;
  }
  // Behind the eye: not visible, and nothing is chosen on it.
  const AxisWidgetImage behind = axisWidgetImage(k, {8, 6, 10});
  EXPECT_FALSE(behind.visible);
  EXPECT_EQ(classifySpan(k, behind, {0, 0}, {100, 100}).kind, WidgetChoiceKind::None);
  EXPECT_THROW(axisWidgetImage(k, {std::nan(""), 0, 0}), InputError);
}

TEST(AxisWidget, ASpanAcrossTwoAxesPicksThePlaneNormalToTheThird) {
  const view::Camera k = oblique();
  const Vec3 p(0.3, 0.2, -0.1);
  const AxisWidgetImage w = axisWidgetImage(k, p);
  const Vec2 o = k.project(p).head<2>();
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3;
    const int third = (a + 2) % 3;
    const Vec2 ta = tipPx(k, p, static_cast<Axis>(a));
    const Vec2 tb = tipPx(k, p, static_cast<Axis>(b));
    // From beyond the 60 % point of one axis to beyond that of the other.
    const Vec2 pa = o + 0.6 * (ta - o);
    const Vec2 pb = o + 0.6 * (tb - o);
    const Vec2 start = pa + 0.3 * (pa - pb);
    const Vec2 end = pb + 0.3 * (pb - pa);
    ASSERT_TRUE(crosses(start, end, o, ta));
    ASSERT_TRUE(crosses(start, end, o, tb));
    ASSERT_FALSE(crosses(start, end, o, tipPx(k, p, static_cast<Axis>(third))));
    const WidgetChoice c = classifySpan(k, w, start, end);
    EXPECT_EQ(c.kind, WidgetChoiceKind::OrthoPlane) << c.reason;
    EXPECT_EQ(c.axis, static_cast<Axis>(third)) << c.reason;
    // Drawn the other way: the same plane.
    EXPECT_EQ(classifySpan(k, w, end, start).axis, static_cast<Axis>(third));
  }
  // Across one axis only, or beside the widget: nothing.
  const Vec2 tx = tipPx(k, p, Axis::X);
  const Vec2 mid = o + 0.5 * (tx - o);
  const Vec2 normal = rotated((tx - o).normalized(), 90.0);
  const Vec2 s0 = mid + 10.0 * normal;
  const Vec2 s1 = mid - 10.0 * normal;
  ASSERT_FALSE(crosses(s0, s1, o, tipPx(k, p, Axis::Y)));
  ASSERT_FALSE(crosses(s0, s1, o, tipPx(k, p, Axis::Z)));
  EXPECT_EQ(classifySpan(k, w, s0, s1).kind, WidgetChoiceKind::None);
  EXPECT_EQ(classifySpan(k, w, o + Vec2(300, 300), o + Vec2(400, 300)).kind,
            WidgetChoiceKind::None);
}

TEST(AxisWidget, ASpanThroughTheOriginPicksThePlaneFacingTheView) {
  // Seen from (1, 2, 5): of the three axis planes the one normal to z faces the eye most
  // (|n . v| = 5 / sqrt(30) against 2 / sqrt(30) and 1 / sqrt(30)).
  const view::Camera k = view::Camera::lookAt({1, 2, 5}, {0, 0, 0}, {0, 1, 0}, 40.0, 1600, 1000);
  const AxisWidgetImage w = axisWidgetImage(k, Vec3::Zero());
  const Vec2 o = w.originPx;
  const Vec2 d = rotated((tipPx(k, Vec3::Zero(), Axis::X) - o).normalized(), 40.0);
  const WidgetChoice c = classifySpan(k, w, o - 60.0 * d, o + 60.0 * d);
  EXPECT_EQ(c.kind, WidgetChoiceKind::OrthoPlane);
  EXPECT_EQ(c.axis, Axis::Z) << c.reason;
}

TEST(AxisWidget, FlicksAlongAnAxisWithin15DegreesExtrudeAlongIt) {
  const view::Camera k = oblique();
  const Vec3 p(0.3, 0.2, -0.1);
  const AxisWidgetImage w = axisWidgetImage(k, p);
  const Vec2 o = k.project(p).head<2>();
  for (int a = 0; a < 3; ++a) {
    const auto axis = static_cast<Axis>(a);
    const Vec2 dir = (tipPx(k, p, axis) - o).normalized();
    // Across the widget, 14 degrees off the axis, either way.
    for (const double sign : {1.0, -1.0}) {
      const Vec2 d = sign * rotated(dir, 14.0);
      const WidgetChoice c = classifyFlick(k, w, o + 20.0 * rotated(dir, 90.0) - 40.0 * d,
                                           o + 20.0 * rotated(dir, 90.0) + 60.0 * d);
      EXPECT_EQ(c.kind, WidgetChoiceKind::OrthoExtrude) << c.reason;
      EXPECT_EQ(c.axis, axis) << c.reason;
    }
  }
  // 16 degrees off y (and further from x and z), not from the origin: nothing.
  const Vec2 ydir = (tipPx(k, p, Axis::Y) - o).normalized();
  const Vec2 off = rotated(ydir, 16.0);
  for (int a = 0; a < 3; ++a) {
    const Vec2 axisDir = (tipPx(k, p, static_cast<Axis>(a)) - o).normalized();
    ASSERT_GT(std::acos(std::min(1.0, std::abs(off.dot(axisDir)))), 15.5 * kDeg);
  }
  const Vec2 away = o + 30.0 * rotated(ydir, 90.0);
  EXPECT_EQ(classifyFlick(k, w, away, away + 70.0 * off).kind, WidgetChoiceKind::None);
  // Far from the widget: nothing either, even along an axis.
  EXPECT_EQ(classifyFlick(k, w, o + Vec2(300, 0), o + Vec2(300, 0) + 70.0 * ydir).kind,
            WidgetChoiceKind::None);
}

TEST(AxisWidget, AFlickFromTheOriginOffTheAxesIsAnObliqueDirectionInTheViewPlane) {
  for (const view::Camera& k : {oblique(), frontOrtho()}) {
    const Vec3 p(0.3, 0.2, -0.1);
    const AxisWidgetImage w = axisWidgetImage(k, p);
    const Vec2 o = k.project(p).head<2>();
    // The first direction (from x's image, in 5 degree steps) at least 25 degrees off every
    // axis' image line.
    const Vec2 dx = (w.axes[0].end - o).normalized();
    Vec2 d = dx;
    for (double deg = 0.0; deg < 180.0; deg += 5.0) {
      d = rotated(dx, deg);
      double nearest = 90.0;
      for (const AxisImage& a : w.axes) {
        if (a.lengthPx() > 8.0) {
          const double cosine = std::min(1.0, std::abs(d.dot((a.end - o).normalized())));
          nearest = std::min(nearest, std::acos(cosine) / kDeg);
        }
      }
      if (nearest >= 25.0) {
        break;
      }
    }
    const WidgetChoice c = classifyFlick(k, w, o + Vec2(3, -2), o + Vec2(3, -2) + 70.0 * d);
    ASSERT_EQ(c.kind, WidgetChoiceKind::ObliqueExtrude) << c.reason;
    EXPECT_NEAR(c.direction.norm(), 1.0, 1e-12);
    // In the view plane, and seen along the flick.
    const Vec3 forward = (k.target - k.eye).normalized();
    EXPECT_NEAR(c.direction.dot(forward), 0.0, 1e-9);
    const Vec2 seen = (k.project(p + 0.01 * c.direction) - k.project(p)).head<2>().normalized();
    EXPECT_GT(seen.dot(d), std::cos(0.5 * kDeg));
  }
  // A front view: the flick up and to the right is (1, 1, 0) / sqrt 2.
  const view::Camera f = frontOrtho();
  const AxisWidgetImage w = axisWidgetImage(f, Vec3::Zero());
  const WidgetChoice c = classifyFlick(f, w, w.originPx, w.originPx + Vec2(50, -50));
  EXPECT_LT((c.direction - Vec3(1, 1, 0).normalized()).norm(), 1e-12);
  EXPECT_THROW(liftedDirection(f, {3, 3}, {3, 3}, Vec3::Zero()), InputError);
}

TEST(AxisWidget, SegmentCrossing) {
  const auto x = segmentCrossing({0, 0}, {2, 0}, {1, -1}, {1, 3});
  ASSERT_TRUE(x);
  EXPECT_NEAR(x->first, 0.5, 1e-15);
  EXPECT_NEAR(x->second, 0.25, 1e-15);
  EXPECT_FALSE(segmentCrossing({0, 0}, {2, 0}, {3, -1}, {3, 3}));
  EXPECT_FALSE(segmentCrossing({0, 0}, {2, 0}, {0, 1}, {2, 1}));  // parallel
}

}  // namespace
}  // namespace skein::tools::gestures
