#include "axis_widget_view.h"

#include "skein/error.h"
#include "skein/tools/gestures/auto_tool.h"
#include "skein/tools/gestures/axis_widget.h"

#include <cmath>
#include <numbers>

namespace skein::app {
namespace {

using tools::gestures::AxisWidgetImage;

constexpr std::array<render::Color, 3> kAxisColors = {{
    {0.86f, 0.16f, 0.14f, 1.0f},  // x: red
    {0.16f, 0.62f, 0.18f, 1.0f},  // y: green
    {0.16f, 0.32f, 0.88f, 1.0f},  // z: blue
}};

void addWidget(PaperOverlay& out, const AxisWidgetImage& w, float width, float alpha, bool dot) {
  if (!w.visible) {
    return;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    const tools::gestures::AxisImage& a = w.axes.at(k);
    if (!a.visible) {
      continue;
    }
    PaperShape line;
    line.points = {a.start, a.end};
    line.color = kAxisColors.at(k);
    line.color[3] = alpha;
    line.width = width;
    out.shapes.push_back(std::move(line));
  }
  if (dot) {
    PaperShape disc;
    disc.filled = true;
    disc.color = {0.1f, 0.1f, 0.12f, 0.9f};
    constexpr int kSides = 16;
    for (int i = 0; i < kSides; ++i) {
      const double t = 2.0 * std::numbers::pi * i / kSides;
      disc.points.emplace_back(w.originPx + 4.0 * Vec2(std::cos(t), std::sin(t)));
    }
    out.shapes.push_back(std::move(disc));
  }
}

}  // namespace

PaperOverlay axisWidgetOverlay(const document::Document& doc, const view::Camera& camera) {
  PaperOverlay out;
  const tools::gestures::AxisWidgetOptions options;
  addWidget(out, tools::gestures::axisWidgetImage(camera, Vec3::Zero(), options), 1.5f, 0.45f,
            false);
  if (const auto* sel =
          doc.toolState.get<tools::gestures::Selection>(tools::gestures::kSelectionKey)) {
    addWidget(out, tools::gestures::axisWidgetImage(camera, sel->point, options), 3.0f, 1.0f, true);
  }
  return out;
}

std::string methodLabel(const document::Document& doc) {
  const auto* m = doc.toolState.get<tools::gestures::Method>(tools::gestures::kMethodKey);
  return m == nullptr ? "method: default" : "method: " + tools::gestures::describe(*m);
}

}  // namespace skein::app
