#include "skein/document/document.h"
#include "skein/document/stroke.h"

#include <gtest/gtest.h>

namespace skein::document {
namespace {

Stroke pressed(std::initializer_list<double> pressures) {
  Stroke s;
  double x = 0.0;
  for (const double p : pressures) {
    s.points.push_back({Vec2(x, 0.0), x, p});
    x += 1.0;
  }
  return s;
}

TEST(StrokePressure, AStrokesMeanPressureAndACurvesOverItsStrokes) {
  EXPECT_EQ(Stroke{}.meanPressure(), 1.0);  // no samples: as a mouse
  EXPECT_DOUBLE_EQ(pressed({0.2, 0.4, 0.9}).meanPressure(), 0.5);
  Curve curve;
  EXPECT_EQ(drawnPressure(curve), 1.0);                     // no strokes
  curve.strokes.push_back({pressed({0.2, 0.4, 0.9}), {}});  // 0.5
  curve.strokes.push_back({pressed({1.0}), {}});            // 1.0
  curve.strokes.push_back({Stroke{}, {}});                  // no samples: left out
  EXPECT_DOUBLE_EQ(drawnPressure(curve), 0.75);
}

}  // namespace
}  // namespace skein::document
