#include "skein/tools/skip/segment_pick.h"

#include "skein/tools/skip/skip_tool.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace skein::tools::skip {

namespace {

// The distance from `p` to the screen segment a-b and the parameter of its nearest point.
std::pair<double, double> segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return {(a + t * d - p).norm(), t};
}

// The on segment of curve vertex `i` (-1 off or outside the inferred part).
int segmentOfVertex(const SkipCurveRecord& record, std::size_t vertexCount, std::size_t i) {
  const std::size_t begin = record.before.size();
  const std::size_t tail = record.after.size();
  if (vertexCount < begin + tail || i < begin || i >= vertexCount - tail) {
    return -1;
  }
  const std::size_t part = vertexCount - begin - tail;
  std::size_t j = i - begin;
  if (record.reversed) {
    j = part - 1 - j;
  }
  return j < record.vertexSegment.size() ? record.vertexSegment[j] : -1;
}

}  // namespace

std::optional<SegmentPick> pickSegment(const document::Document& document,
                                       const view::Camera& camera, const Vec2& pixel,
                                       double radiusPx) {
  std::optional<SegmentPick> best;
  double bestDepth = std::numeric_limits<double>::infinity();
  for (const document::Layer& layer : document.layers) {
    if (!layer.visible) {
      continue;
    }
    for (const document::Curve& curve : layer.curves) {
      const auto* record = curve.data.get<SkipCurveRecord>("skip.inference");
      if (record == nullptr || curve.points.size() < 2) {
        continue;
      }
      const std::size_t n = curve.points.size();
      const auto usable = [&](int k) {
        return k >= 0 && static_cast<std::size_t>(k) < record->alternatives.size() &&
               record->alternatives[static_cast<std::size_t>(k)] > 1;
      };
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const Vec3 a = camera.project(curve.points[i]);
        const Vec3 b = camera.project(curve.points[i + 1]);
        if (a.z() <= 0.0 || b.z() <= 0.0) {
          continue;  // behind the camera
        }
        const auto [distance, t] = segmentDistance(pixel, a.head<2>(), b.head<2>());
        if (distance > radiusPx) {
          continue;
        }
        // The nearer end's segment, or the other's when the nearer end is off.
        int k = segmentOfVertex(*record, n, t < 0.5 ? i : i + 1);
        if (!usable(k)) {
          k = segmentOfVertex(*record, n, t < 0.5 ? i + 1 : i);
        }
        if (!usable(k)) {
          continue;
        }
        const double depth = (1.0 - t) * a.z() + t * b.z();
        const bool closer = !best || distance < best->distancePx - 1e-9 ||
                            (distance <= best->distancePx + 1e-9 && depth < bestDepth);
        if (closer) {
          best = SegmentPick{curve.id, k, distance};
          bestDepth = depth;
        }
      }
    }
  }
  return best;
}

}  // namespace skein::tools::skip
