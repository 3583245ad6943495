#include "skein/scene/layered_distance.h"

#include <algorithm>
#include <limits>
#include <optional>

namespace skein::scene {

namespace {

constexpr double kNone = std::numeric_limits<double>::max();

// What the fields' levels say at p.
struct Layered {
  double value = kNone;                  // the smallest decided value
  double lower = kNone;                  // the smallest lower bound (beyond a field's far band)
  const DistanceField* field = nullptr;  // the field of `value`
  bool fine = false;                     // `value` is from its fine band
};

Layered layered(const std::vector<const DistanceField*>& fields, const Vec3& p) {
  Layered out;
  for (const DistanceField* f : fields) {
    const double d = f->distance(p);
    // Within two voxels of the band's edge the trilinear lookup mixes in the background (the band
    // width) and reads low: the far level, when there is one, answers there.
    const bool hasFar = f->farBandWidth() > f->bandWidth();
    if (d < (hasFar ? f->bandWidth() - 2.0 * f->voxelSize() : f->bandWidth())) {
      if (d < out.value) {
        out = {d, out.lower, f, true};
      }
      continue;
    }
    // Beyond the fine band: the coarse value.
    const double far = f->farDistance(p);
    if (hasFar && far < f->farBandWidth()) {
      const double v = far;
      if (v < out.value) {
        out = {v, out.lower, f, false};
      }
    } else {
      out.lower = std::min(out.lower, hasFar ? f->farBandWidth() : d);
    }
  }
  return out;
}

}  // namespace

double layeredDistance(const std::vector<const DistanceField*>& fields, const RayScene* exact,
                       const Vec3& p, double maxDistance) {
  const Layered l = layered(fields, p);
  if (l.value <= l.lower && l.value < kNone) {
    return l.value;
  }
  const double lower = std::min(l.value, l.lower);
  if (exact == nullptr || (lower < kNone && lower >= maxDistance)) {
    return lower;
  }
  if (const auto closest = exact->closestPoint(p)) {
    return closest->distance;
  }
  return lower;
}

Vec3 layeredGradient(const std::vector<const DistanceField*>& fields, const RayScene* exact,
                     const Vec3& p) {
  // The fused query makes an exact query only where the gradient alone would need one.
  return layeredDistanceAndGradient(fields, exact, p).gradient;
}

DistanceAndGradient layeredDistanceAndGradient(const std::vector<const DistanceField*>& fields,
                                               const RayScene* exact, const Vec3& p, double reach) {
  const Layered l = layered(fields, p);
  std::optional<ClosestPoint> closest;
  bool queried = false;
  const auto closestPoint = [&]() -> const std::optional<ClosestPoint>& {
    if (!queried && exact != nullptr) {
      if (reach < std::numeric_limits<double>::infinity()) {
        closest = exact->closestPoint(p, reach);
      }
      if (!closest) {
        closest = exact->closestPoint(p);
      }
    }
    queried = true;
    return closest;
  };
  DistanceAndGradient out;
  // The distance, as layeredDistance.
  if (l.value <= l.lower && l.value < kNone) {
    out.distance = l.value;
  } else {
    const double lower = std::min(l.value, l.lower);
    const auto& hit = closestPoint();
    out.distance = hit ? hit->distance : lower;
    if (hit) {
      out.closest = hit->point;
    }
  }
  // The gradient, as layeredGradient.
  if (l.field != nullptr && l.value <= l.lower) {
    const Vec3 g = l.fine ? l.field->gradient(p) : l.field->farGradient(p);
    const double n = g.norm();
    if (n > 1e-12) {
      out.gradient = g / n;
      return out;
    }
  }
  if (const auto& hit = closestPoint(); hit && hit->distance > 1e-12) {
    out.gradient = (p - hit->point) / hit->distance;
  }
  return out;
}

}  // namespace skein::scene
