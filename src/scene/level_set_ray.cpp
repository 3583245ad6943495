#include "skein/scene/level_set_ray.h"

#include "skein/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace skein::scene {

std::vector<LevelCrossing> levelCrossings(const geometry::Ray& ray, double tMax, double level,
                                          const DistanceFunction& distance,
                                          const LevelSetRayOptions& options) {
  if (!std::isfinite(tMax) || tMax < 0.0) {
    throw InputError("levelCrossings: expected a finite, non-negative tMax, got " +
                     std::to_string(tMax));
  }
  if (!std::isfinite(level) || level < 0.0) {
    throw InputError("levelCrossings: expected a finite level >= 0, got " + std::to_string(level));
  }
  if (!allFinite(ray.origin) || !allFinite(ray.direction)) {
    throw InputError("levelCrossings: the ray is not finite");
  }
  const double minStep =
      options.minStep > 0.0 ? options.minStep : 1e-3 * (level + tMax / 1000.0) + 1e-12;
  auto f = [&](double t) { return distance(ray.at(t)) - level; };

  std::vector<LevelCrossing> out;
  double t0 = 0.0;
  double f0 = f(t0);
  for (std::size_t step = 0; step < options.maxSteps && t0 < tMax; ++step) {
    const double t1 = std::min(tMax, t0 + std::max(std::abs(f0), minStep));
    const double f1 = f(t1);
    if ((f0 > 0.0) != (f1 > 0.0)) {
      // Bracketed: bisect to the tolerance.
      double lo = t0;
      double hi = t1;
      const bool loPositive = f0 > 0.0;
      while (hi - lo > options.tolerance) {
        const double mid = 0.5 * (lo + hi);
        if ((f(mid) > 0.0) == loPositive) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      const double t = 0.5 * (lo + hi);
      out.push_back({t, ray.at(t), loPositive});
    }
    t0 = t1;
    f0 = f1;
  }
  return out;
}

DistanceFunction sceneDistance(const RayScene& scene) {
  return [&scene](const Vec3& p) {
    const auto closest = scene.closestPoint(p);
    return closest ? closest->distance : std::numeric_limits<double>::max();
  };
}

DistanceFunction fieldDistance(std::vector<const DistanceField*> fields) {
  return [fields = std::move(fields)](const Vec3& p) {
    double d = std::numeric_limits<double>::max();
    for (const DistanceField* field : fields) {
      d = std::min(d, field->distance(p));
    }
    return d;
  };
}

double bandedDistance(const std::vector<const DistanceField*>& fields, const RayScene* exact,
                      const Vec3& p, double maxDistance) {
  constexpr double kNone = std::numeric_limits<double>::max();
  double inBand = kNone;
  double cap = kNone;  // the smallest band a field leaves undecided
  for (const DistanceField* f : fields) {
    const double d = f->distance(p);
    if (d < f->bandWidth()) {
      inBand = std::min(inBand, d);
    } else {
      cap = std::min(cap, f->bandWidth());
    }
  }
  if (inBand <= cap && inBand < kNone) {
    return inBand;
  }
  // Beyond the bands the true distance is at least the smallest of them (and the in-band value).
  const double lower = std::min(inBand, cap);
  if (exact == nullptr) {
    return lower;
  }
  if (lower < kNone && lower >= maxDistance) {
    return lower;
  }
  if (const auto closest = exact->closestPoint(p, maxDistance)) {
    return closest->distance;
  }
  return std::isfinite(maxDistance) ? std::max(maxDistance, lower < kNone ? lower : 0.0) : kNone;
}

DistanceFunction bandedDistanceFunction(std::vector<const DistanceField*> fields,
                                        const RayScene* exact, double maxDistance) {
  return [fields = std::move(fields), exact, maxDistance](const Vec3& p) {
    return bandedDistance(fields, exact, p, maxDistance);
  };
}

}  // namespace skein::scene
