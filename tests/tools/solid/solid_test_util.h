#pragma once
// Documents of known curves for the solid tool's tests.
#include "skein/document/document.h"
#include "skein/document/edit.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace skein::tools::solid::testing {

// Adds a curve through `points` to `layer` and returns its id.
inline document::Id addCurve(document::Document& doc, const std::string& layer, Polyline3 points) {
  document::Curve c;
  c.id = doc.allocateId(document::ItemKind::Curve);
  c.points = std::move(points);
  c.tool = "test";
  c.type = "planar";
  document::Edit e;
  e.additions.push_back({layer, 0, c});
  document::applyEdit(doc, e);
  return c.id;
}

// The circle of radius r about the y axis at height y, from angle a0 to a1, n segments.
inline Polyline3 circleArc(double r, double y, double a0, double a1, int n) {
  Polyline3 out;
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    out.emplace_back(r * std::cos(a), y, r * std::sin(a));
  }
  return out;
}

inline Polyline3 line(const Vec3& a, const Vec3& b) {
  return {a, 0.5 * (a + b), b};
}

}  // namespace skein::tools::solid::testing
