#include "skein/tools/shell/shell_inference.h"

#include "skein/error.h"
#include "skein/geometry/min_skew_plane.h"
#include "skein/geometry/plane.h"
#include "skein/geometry/slab_clip.h"
#include "skein/scene/level_set_ray.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

namespace skein::tools::shell {

namespace {

using geometry::Plane;
using geometry::Polyline2;
using geometry::Ray;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The direction from the eye to p (forward for an orthographic camera): the R of the paper's
// D x (R x D).
Vec3 viewDirection(const view::Camera& camera, const Vec3& p) {
  if (camera.projection == view::Projection::Orthographic) {
    return camera.forward();
  }
  const Vec3 r = p - camera.eye;
  return r.norm() > 1e-12 ? Vec3(r.normalized()) : camera.forward();
}

// The ray parameters [enter, exit] where a ray is inside `box` grown by `margin`; nullopt when it
// misses. enter >= 0.
std::optional<std::pair<double, double>> boxInterval(const Ray& ray,
                                                     const geometry::BoundingBox& box,
                                                     double margin) {
  const Vec3 grow = Vec3::Constant(margin);
  return geometry::clipLineToBox<3>(ray.origin, ray.direction, box.min - grow, box.max + grow, 0.0,
                                    kInfinity);
}

// The outward normal of a hit, turned to face the eye along the ray.
Vec3 facingNormal(const scene::Hit& hit, const Ray& ray) {
  return hit.normal.dot(ray.direction) > 0.0 ? Vec3(-hit.normal) : hit.normal;
}

// A point of a ray nearest the base geometry, and its distance (S_i and d_i).
struct RayClosest {
  Vec3 point = Vec3::Zero();
  double distance = 0.0;
};

// The exact distance to a ray scene for a sequence of nearby query points (a march along a
// ray, a curve's points, neighbouring rays): each query searches only as far as the previous
// closest point (any point of the geometry bounds the distance from above, so the answer stays
// exact) and never beyond the cap, where it answers the cap (never more than the true distance,
// so marches stay safe).
class TrackedDistance {
 public:
  TrackedDistance(const scene::RayScene& scene, double cap, double margin)
      : scene_(scene), cap_(cap), margin_(margin) {}

  double operator()(const Vec3& p) { return capped(p, cap_); }

  // The distance from p, clamped at `cap` (searched no farther).
  double capped(const Vec3& p, double cap) {
    double radius = cap;
    if (hasLast_) {
      radius = std::min(radius, (p - last_).norm() + margin_);
    }
    // The previous query's distance less the step from it is a lower bound (1-Lipschitz): search
    // a quarter of the way from it to the upper bound first, a smaller ball over fewer
    // triangles (sphere tracing towards the surface mostly lands near the lower bound).
    std::optional<scene::ClosestPoint> closest;
    if (hasQuery_) {
      const double lower = lastDistance_ - (p - lastQuery_).norm();
      if (lower > 0.0 && radius - lower > 0.1 * radius) {
        closest = scene_.closestPoint(p, lower + 0.25 * (radius - lower) + margin_);
      }
    }
    if (!closest && !hasLast_) {
      // Nothing bounds the search yet: grow it gently from the distance to the bounds (one
      // search of a large radius would visit most of the triangles).
      const geometry::BoundingBox box = scene_.bounds();
      const double start = (p - p.cwiseMax(box.min).cwiseMin(box.max)).norm();
      const double grow = box.diagonal() / 64.0;
      for (double r = start + grow; r < radius && !closest; r = 1.25 * r + grow) {
        closest = scene_.closestPoint(p, r);
      }
    }
    if (!closest) {
      closest = scene_.closestPoint(p, radius);
    }
    if (!closest && radius < cap) {
      closest = scene_.closestPoint(p, cap);
    }
    found_ = closest.has_value();
    hasQuery_ = true;
    lastQuery_ = p;
    lastDistance_ = closest ? std::min(closest->distance, cap) : cap;  // a lower bound of it
    if (!closest) {
      return cap;
    }
    last_ = closest->point;
    hasLast_ = true;
    return std::min(closest->distance, cap);
  }

  // The closest point the last query found (nullopt when it found none within its cap).
  std::optional<Vec3> found() const { return found_ ? std::optional<Vec3>(last_) : std::nullopt; }

  // Bounds the next query's search by a known point of the geometry (any point will do; a near
  // one makes the search small).
  void seed(const Vec3& point) {
    last_ = point;
    hasLast_ = true;
  }
  // The closest point of the last query that found one, when there was one.
  std::optional<Vec3> lastPoint() const {
    return hasLast_ ? std::optional<Vec3>(last_) : std::nullopt;
  }

 private:
  const scene::RayScene& scene_;
  double cap_ = kInfinity;
  double margin_ = 0.0;
  Vec3 last_ = Vec3::Zero();  // the previous closest point, when hasLast_
  bool hasLast_ = false;
  bool found_ = false;     // the last query found last_
  bool hasQuery_ = false;  // a query was made: at lastQuery_, the distance lastDistance_
  Vec3 lastQuery_ = Vec3::Zero();
  double lastDistance_ = 0.0;  // exact, or the cap it was searched to (then a lower bound)
};

// The first t >= t0 where the ray is within `radius` of q, or nullopt.
std::optional<double> ballEntry(const Ray& ray, double t0, const Vec3& q, double radius) {
  const Vec3 oq = q - ray.origin;
  const double along = oq.dot(ray.direction);
  const double across = oq.squaredNorm() - along * along;
  const double r2 = radius * radius;
  if (across > r2) {
    return std::nullopt;
  }
  const double half = std::sqrt(r2 - across);
  if (along + half < t0) {
    return std::nullopt;
  }
  return std::max(t0, along - half);
}

// The distance from p to a box (0 inside): a lower bound of the distance to what it bounds.
double boxDistance(const geometry::BoundingBox& box, const Vec3& p) {
  return (p - p.cwiseMax(box.min).cwiseMin(box.max)).norm();
}

// A lower bound of the distance from p to a distance field's mesh from its coarse far level
// (scene::DistanceField::farDistance), 0 when it has none. The far level is OpenVDB's distance to
// a proxy mesh (vertices clustered on cells of farProxyCell(): every point of the mesh is within
// a cell diagonal c of it) at voxel corners, interpolated trilinearly. The proxy's
// distance is the minimum of convex distances to its triangles, so the interpolation reads at most
// as high as that of the nearest triangle's distance f: by at most (v^2 / 8) * sum |f_kk| <=
// 3 v^2 / (8 m) for voxels of v, m the least f over the voxel (f's curvature is at most 1 / f),
// and never more than sqrt(3) / 2 v (f is 1-Lipschitz). So the far value less that, c and a
// float rounding allowance never exceeds the true distance.
double farLowerBound(const scene::DistanceField& field, const Vec3& p) {
  if (field.farBandWidth() <= field.bandWidth()) {
    return 0.0;
  }
  const double v = field.farVoxelSize();
  const double cell = std::sqrt(3.0) * field.farProxyCell();
  const double far = field.farDistance(p);
  const double lipschitz = 0.5 * std::sqrt(3.0) * v;
  const double least = far - lipschitz - std::sqrt(3.0) * v - cell;  // m, when positive
  const double interpolation =
      least > 0.0 ? std::min(lipschitz, 3.0 * v * v / (8.0 * least)) : lipschitz;
  return std::max(0.0, far - interpolation - cell - 1e-5 * field.farBandWidth());
}

// Everything inference reads from the scene, for one piece.
class Context {
 public:
  Context(const Polyline2& pixels, const ShellScene& scene, const InferenceOptions& options)
      : pixels_(pixels),
        scene_(scene),
        options_(options),
        base_(*scene.base),
        bounds_(scene.base->bounds()),
        diagonal_(bounds_.diagonal()),
        nearest_(*scene.base, kInfinity, 1e-6 * diagonal_) {
    // The far level's bound reads low by up to about a coarse voxel: the march switches to exact
    // queries when it is within a quarter of that of the level (nearer, its steps would be small).
    for (const scene::DistanceField* field : scene_.baseFields) {
      farMargin_ = std::min(farMargin_, 0.25 * field->farVoxelSize());
    }
    rays_.reserve(pixels.size());
    for (const Vec2& pixel : pixels) {
      rays_.push_back(scene.camera.rayThroughPixel(pixel));
    }
    hits_.resize(pixels.size());
    hitsDone_.assign(pixels.size(), false);
    closest_.resize(pixels.size());
    // 2D arc-length fractions of the samples.
    fractions_.assign(pixels.size(), 0.0);
    double length = 0.0;
    for (std::size_t i = 1; i < pixels.size(); ++i) {
      length += (pixels[i] - pixels[i - 1]).norm();
      fractions_[i] = length;
    }
    for (double& f : fractions_) {
      f = length > 0.0 ? f / length : 0.0;
    }
  }

  std::size_t size() const { return pixels_.size(); }
  const view::Camera& camera() const { return scene_.camera; }
  const Ray& ray(std::size_t i) const { return rays_[i]; }
  double fraction(std::size_t i) const { return fractions_[i]; }
  double diagonal() const { return diagonal_; }
  const InferenceOptions& options() const { return options_; }

  // B_i, the first hit of ray i on the base geometry (refined), or nullopt.
  const std::optional<scene::Hit>& hit(std::size_t i) {
    if (!hitsDone_[i]) {
      const auto h = base_.firstHit(rays_[i]);
      hits_[i] = h ? std::optional<scene::Hit>(base_.refine(rays_[i], *h)) : std::nullopt;
      hitsDone_[i] = true;
    }
    return hits_[i];
  }

  // The distance of p to the base geometry (exact).
  double distanceTo(const Vec3& p) const { return nearest_(p); }

  // h_i (Sec. 3.2): the height above the base geometry of I_i, the nearest hit of ray i on any
  // geometric layer, when that is a layer above the base (ShellScene::above); 0 when the ray
  // meets the base first or no layer above.
  double aboveHeight(std::size_t i) {
    if (scene_.above == nullptr || scene_.above->objectCount() == 0) {
      return 0.0;
    }
    const auto h = scene_.above->firstHit(rays_[i]);
    if (!h) {
      return 0.0;
    }
    const scene::Hit upper = scene_.above->refine(rays_[i], *h);
    if (const auto& b = hit(i); b && b->t <= upper.t) {
      return 0.0;
    }
    return distanceTo(upper.point);
  }

  // S_i and d_i: the point of ray i nearest the base geometry (B_i with d_i = 0 when it hits),
  // computed once per ray.
  const RayClosest& closestOnRay(std::size_t i) {
    if (!closest_[i]) {
      closest_[i] = computeClosestOnRay(i);
    }
    return *closest_[i];
  }

  // The distance to the base geometry that offset surfaces are marched on, clamped at `reach`
  // (1-Lipschitz, never above the true distance) and never below the distance to the bounds:
  // options.offsetDistance when set; else the base meshes' fields where their bands decide (as
  // scene::bandedDistance) and the exact distance within `reach` elsewhere; else the exact
  // distance. Exact queries search only as far as the previous closest point (TrackedDistance).
  double marchDistance(const Vec3& p, double reach, double level,
                       std::optional<Vec3>* closest = nullptr) const {
    if (closest != nullptr) {
      closest->reset();
    }
    const double box = boxDistance(bounds_, p);
    if (options_.offsetDistance) {
      return std::max(box, options_.offsetDistance(p));
    }
    double inBand = kInfinity;
    double cap = kInfinity;     // the smallest band a field leaves undecided
    double beyond = kInfinity;  // the undecided fields' lower bounds (band or far level)
    for (const scene::DistanceField* field : scene_.baseFields) {
      const double d = field->distance(p);
      if (d < field->bandWidth()) {
        inBand = std::min(inBand, d);
      } else {
        cap = std::min(cap, field->bandWidth());
        beyond = std::min(beyond, std::max(field->bandWidth(), farLowerBound(*field, p)));
      }
    }
    if (inBand <= cap && inBand < kInfinity) {
      return std::max(box, inBand);
    }
    // Beyond the bands the true distance is at least the smallest of them, and at least the far
    // levels' safe lower bound (farLowerBound). While that shows p beyond `reach`, or clearly
    // outside the level set (above `level` by farMargin_), the march steps on it without an exact
    // query; a value at or below the level always comes from a fine band or an exact query, so
    // the march's inside test stays exact and no step passes a crossing.
    const double lower = std::min(inBand, beyond);
    if (lower < kInfinity && (lower >= reach || lower > level + farMargin_)) {
      return std::max(box, lower);
    }
    const double exact = nearest_.capped(p, reach);
    if (closest != nullptr) {
      *closest = nearest_.found();
    }
    if (firstOfRay_) {
      // The next ray's march starts near this one's start: its first search is bounded by it.
      rayStartSeed_ = nearest_.lastPoint();
      firstOfRay_ = false;
    }
    return std::max({box, lower < kInfinity ? lower : 0.0, exact});
  }

  // The first point from the eye where ray i enters the offset surface at `height` (the base
  // surface itself at height 0), or nullopt.
  std::optional<Vec3> offsetCrossing(std::size_t i, double height) {
    const double flat = 1e-9 * diagonal_;
    const auto& h = hit(i);
    if (height <= flat) {
      return h ? std::optional<Vec3>(h->point) : std::nullopt;
    }
    const Ray& r = rays_[i];
    const auto interval = boxInterval(r, bounds_, height);
    if (!interval) {
      return std::nullopt;
    }
    const double start = interval->first;
    // The crossing is at least `height` before the hit (the distance falls by at most 1 per
    // unit along the ray), so the march stops there.
    const double stop = h ? std::min(h->t - height, interval->second) : interval->second;
    if (stop <= start) {
      return std::nullopt;
    }
    // The distance clamped to height + reach (still 1-Lipschitz; each exact query searches only
    // that far, or as far as the previous closest point).
    const double reach = height + options_.crossingReach * diagonal_;
    // A ray whose nearest point S_i is known (the end rays, for max(d_1, d_n)): at its height it
    // touches the offset surface there (the ray comes no nearer; marching to a tangency would
    // creep), and below it S_i is a point inside, which bounds the crossing.
    std::optional<double> inside;
    if (closest_[i] && !h) {
      const double tolerance = std::max(options_.crossingTolerance * diagonal_, 1e-12);
      if (std::abs(closest_[i]->distance - height) <= tolerance) {
        return closest_[i]->point;
      }
      if (closest_[i]->distance < height) {
        inside = (closest_[i]->point - r.origin).dot(r.direction);
      }
    }
    // Neighbouring rays start their marches at nearby points: the closest point found at the
    // previous ray's start bounds this ray's first exact search (else the search would reach
    // from wherever the last query was, a large ball over many triangles).
    if (rayStartSeed_) {
      nearest_.seed(*rayStartSeed_);
    }
    firstOfRay_ = true;
    return firstEntering(r, start, stop, height, reach, inside);
  }

  // The first point of r for t in [start, stop] where the march distance (clamped at `reach`)
  // falls to `height`: sphere tracing (steps of d - height, no crossing can be nearer; at least
  // crossingMinStep, so a crossing that grazes the offset surface by less may be missed), with
  // an upper bound from every exact query: the offset surface holds the ball of radius `height`
  // around the closest point found, so the crossing is no farther than where the ray enters it.
  // The crossing is bracketed to crossingTolerance (by bisection once a step lands inside).
  // After an exact query the march also probes ahead of its safe step (see below); `inside`, when
  // set, is a t known to be inside (an upper bound of the crossing).
  std::optional<Vec3> firstEntering(const Ray& r, double start, double stop, double height,
                                    double reach, std::optional<double> inside) const {
    const double tolerance = std::max(options_.crossingTolerance * diagonal_, 1e-12);
    const double minStep = std::max(options_.crossingMinStep * diagonal_, 1e-12);
    std::optional<Vec3> closest;
    double safe = start;       // no crossing in [start, safe] (certified outside, see below)
    double upper = kInfinity;  // d <= height there (a ball entry), when finite
    if (crossingFoot_) {
      // The ball around the previous ray's crossing's closest point is inside this offset
      // surface too, and a neighbouring ray enters it near its own crossing.
      if (const auto entry = ballEntry(r, start, *crossingFoot_, height)) {
        upper = *entry;
      }
    }
    if (inside && *inside >= start) {
      upper = std::min(upper, *inside);
    }
    // A certified stretch beyond `safe` (a probe's, below), empty when aheadLo > aheadHi.
    double aheadLo = kInfinity;
    double aheadHi = -kInfinity;
    bool probe = false;  // t is a probe beyond `safe`
    double t = start;
    for (int step = 0; step < 100'000; ++step) {
      const Vec3 p = r.at(t);
      const double d = marchDistance(p, reach, height, &closest);
      if (d <= height) {
        // Inside: a crossing is in (safe, t]; bisect it. The distance changes by at most 1
        // per unit along the ray, so an outside value d > height also certifies (d - height)
        // past it outside, and an inside one (height - d) before it inside: both ends move by
        // that too (a steep crossing brackets in a few queries).
        double lo = std::min(t, safe);
        double hi = std::max(lo, t - (height - d));
        while (hi - lo > tolerance) {
          const double mid = 0.5 * (lo + hi);
          const double dm = marchDistance(r.at(mid), reach, height);
          if (dm > height) {
            lo = std::min(hi, mid + (dm - height));
          } else {
            hi = std::max(lo, mid - (height - dm));
          }
        }
        crossingFoot_ = nearest_.lastPoint();
        return r.at(0.5 * (lo + hi));
      }
      // Outside: no crossing within `gap` of t either way (1-Lipschitz). A march step (t <= safe,
      // or at most crossingMinStep past it) and a probe whose stretch reaches back to within
      // crossingMinStep of `safe` extend `safe` (a crossing that grazes the offset surface by less
      // than the minimum step may be missed, as with the steps); a probe's stretch farther ahead
      // is kept aside until `safe` reaches it.
      const double gap = d - height;
      if (!probe || t - gap <= safe + minStep) {
        safe = std::max(safe, t + gap);
      } else if (t - gap <= aheadHi && t + gap >= aheadLo) {
        aheadLo = std::min(aheadLo, t - gap);
        aheadHi = std::max(aheadHi, t + gap);
      } else if (t - gap < aheadLo) {
        aheadLo = t - gap;  // the nearer stretch; a farther one would be probed again
        aheadHi = t + gap;
      }
      if (aheadLo <= safe) {
        safe = std::max(safe, aheadHi);
        aheadLo = kInfinity;
        aheadHi = -kInfinity;
      }
      if (closest) {
        if (const auto entry = ballEntry(r, safe, *closest, height)) {
          upper = std::min(upper, *entry);
        }
      }
      if (upper <= stop && upper - safe <= tolerance) {
        crossingFoot_ = nearest_.lastPoint();
        return r.at(upper >= safe ? 0.5 * (safe + upper) : upper);
      }
      if (safe >= stop) {
        return std::nullopt;
      }
      // The march step: to `safe`, at least crossingMinStep (a crossing that grazes the offset
      // surface by less may be missed); after a probe that left a gap, back to `safe`.
      double next = probe ? safe : std::max(safe, t + minStep);
      probe = false;
      if (closest && aheadLo > aheadHi) {
        // After an exact query, probe farther than `safe`: with s = -d'(t) (the closest point's
        // direction along the ray) the distance is d(t) - s (u - t) to first order, so the
        // crossing is near e = t + gap / s (not beyond it when the distance is convex along the
        // ray, as near a convex base), and the point u = (safe + m + s e) / (1 + s) (m the
        // minimum step) is one whose certified stretch reaches back to within m of `safe`
        // (exactly so when the distance is convex; the probe's value decides, never this model).
        // So each query covers about (1 + s) / (1 - s) of the remaining distance instead of
        // 1 / (1 - s), and within m of e the probe is e itself (a Newton step).
        const Vec3 foot = p - *closest;
        const double norm = foot.norm();
        const double slope = norm > 0.0 ? std::clamp(-r.direction.dot(foot) / norm, 0.0, 1.0) : 0.0;
        if (slope > 1e-3) {
          const double target = std::min({t + gap / slope, upper, stop});
          const double u = std::min(
              target, safe + (1.0 - 1e-3) * (minStep + slope * (target - safe)) / (1.0 + slope));
          if (u > next + tolerance) {
            next = u;
            probe = true;
          }
        }
      }
      if (next >= upper) {
        // The step passes the ball's entry: the crossing is in (safe, upper], evaluate there.
        next = std::max(safe, std::min(upper, next));
        probe = false;
      }
      t = std::min(stop, next);
    }
    return std::nullopt;
  }

  // The point where ray i meets `plane` in front of the camera, or nullopt.
  std::optional<Vec3> onPlane(std::size_t i, const Plane& plane) const {
    const auto t = geometry::intersect(rays_[i], plane);
    if (!t) {
      return std::nullopt;
    }
    const Vec3 p = rays_[i].at(*t);
    if (scene_.camera.viewDepth(p) <= 0.0) {
      return std::nullopt;
    }
    return p;
  }

  // Every sample on `plane`, or nullopt when a ray misses it.
  std::optional<Polyline3> projectAll(const Plane& plane) const {
    Polyline3 out;
    out.reserve(rays_.size());
    for (std::size_t i = 0; i < rays_.size(); ++i) {
      auto p = onPlane(i, plane);
      if (!p) {
        return std::nullopt;
      }
      out.push_back(*p);
    }
    return out;
  }

 private:
  // The base fields' reading at p (the least over the fields: a fine value in its band, else the
  // far level's), infinite without fields. An estimate, not a bound.
  double fieldValue(const Vec3& p) const {
    double v = kInfinity;
    for (const scene::DistanceField* field : scene_.baseFields) {
      const double d = field->distance(p);
      v = std::min(v, d < field->bandWidth() ? d : field->farDistance(p));
    }
    return v;
  }

  // A lower bound of the distance from p to the base from its fields (farLowerBound beyond a
  // field's band, 0 within it: a fine value is no strict bound), 0 without fields.
  double fieldLowerBound(const Vec3& p) const {
    double lower = kInfinity;
    for (const scene::DistanceField* field : scene_.baseFields) {
      lower = std::min(lower, field->distance(p) < field->bandWidth()
                                  ? 0.0
                                  : std::max(field->bandWidth(), farLowerBound(*field, p)));
    }
    return lower < kInfinity ? lower : 0.0;
  }

  // S_i of a ray that misses the base: the minimum of the distance along the ray's stretch
  // across the bounds. A scan with safe steps (the distance is 1-Lipschitz, so no point within
  // d(t) - best of t is nearer than the best so far; at most the sample spacing of
  // closestRaySamples, and the distance to the bounds skips without a query), then a
  // golden-section search around the best.
  RayClosest computeClosestOnRay(std::size_t i) {
    if (const auto& h = hit(i)) {
      return {h->point, 0.0};
    }
    const Ray& r = rays_[i];
    // The nearest ray point lies between the projections of the bounds' corners on the ray.
    double lo = kInfinity;
    double hi = -kInfinity;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c((corner & 1) != 0 ? bounds_.max.x() : bounds_.min.x(),
                   (corner & 2) != 0 ? bounds_.max.y() : bounds_.min.y(),
                   (corner & 4) != 0 ? bounds_.max.z() : bounds_.min.z());
      const double t = (c - r.origin).dot(r.direction);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    lo = std::max(lo, 0.0);
    hi = std::max(hi, lo);
    const int samples = std::max(3, options_.closestRaySamples);
    auto at = [&](double t) { return nearest_(r.at(t)); };
    const double step = (hi - lo) / (samples - 1);
    double best = kInfinity;
    double bestT = lo;
    if (!options_.offsetDistance && !scene_.baseFields.empty()) {
      // The fields first (no exact query): the exact distance at the sample where they read
      // least starts `best` near the minimum, so that the scan below skips the samples whose
      // lower bound shows them farther (the whole approach to it).
      double least = kInfinity;
      for (int k = 0; k < samples; ++k) {
        const double t = lo + step * k;
        const double v = fieldValue(r.at(t));
        if (v < least) {
          least = v;
          bestT = t;
        }
      }
      if (least < kInfinity) {
        best = at(bestT);
      }
    }
    for (double t = lo;;) {
      const double lower = std::max(boxDistance(bounds_, r.at(t)), fieldLowerBound(r.at(t)));
      double skip = lower - best;  // no point within it is nearer than the best
      if (!(skip > step)) {
        const double d = at(t);
        if (d < best) {
          best = d;
          bestT = t;
        }
        skip = std::max(step, d - best);
      }
      if (t >= hi) {
        break;
      }
      t = std::min(hi, t + skip);
    }
    // Golden-section search around the best sample.
    double a = std::max(lo, bestT - step);
    double b = std::min(hi, bestT + step);
    constexpr double kGolden = 0.6180339887498949;
    double x1 = b - kGolden * (b - a);
    double x2 = a + kGolden * (b - a);
    double f1 = at(x1);
    double f2 = at(x2);
    const double tolerance = std::max(options_.crossingTolerance * diagonal_, 1e-12);
    for (int iteration = 0; iteration < 200 && b - a > tolerance; ++iteration) {
      if (f1 < f2) {
        b = x2;
        x2 = x1;
        f2 = f1;
        x1 = b - kGolden * (b - a);
        f1 = at(x1);
      } else {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + kGolden * (b - a);
        f2 = at(x2);
      }
    }
    const double t = 0.5 * (a + b);
    const double d = at(t);
    if (d <= best) {
      return {r.at(t), d};
    }
    return {r.at(bestT), best};
  }

  const Polyline2& pixels_;
  const ShellScene& scene_;
  const InferenceOptions& options_;
  const scene::RayScene& base_;
  geometry::BoundingBox bounds_;
  double diagonal_ = 0.0;
  double farMargin_ = kInfinity;  // marchDistance goes exact within this of the level (far level)
  // The exact distance, tracked across every query of the piece (see TrackedDistance).
  mutable TrackedDistance nearest_;
  mutable std::optional<Vec3> rayStartSeed_;  // the closest point at the last march's start
  mutable bool firstOfRay_ = false;           // the next exact march query starts a ray
  mutable std::optional<Vec3> crossingFoot_;  // the closest point near the last crossing found
  std::vector<Ray> rays_;
  std::vector<std::optional<scene::Hit>> hits_;
  std::vector<bool> hitsDone_;
  std::vector<std::optional<RayClosest>> closest_;
  std::vector<double> fractions_;
};

void requirePixels(const Polyline2& pixels) {
  if (pixels.size() < 2) {
    throw InputError("shell inference: expected a piece of at least 2 pixel samples, found " +
                     std::to_string(pixels.size()));
  }
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    if (!pixels[i].allFinite()) {
      throw InputError("shell inference: pixel sample " + std::to_string(i) +
                       " is not finite (NaN or infinity)");
    }
  }
  const bool distinct = std::any_of(pixels.begin(), pixels.end(),
                                    [&](const Vec2& p) { return (p - pixels.front()).norm() > 0; });
  if (!distinct) {
    throw InputError(
        "shell inference: expected at least 2 distinct pixel samples, found one "
        "point repeated");
  }
}

void requireScene(const ShellScene& scene) {
  scene.camera.validate();
  if (scene.base == nullptr || scene.base->objectCount() == 0) {
    throw InputError(
        "shell inference: expected base geometry (a layer with meshes or sketched "
        "surfaces up to the base layer), found none");
  }
}

void requireConstraint(const EndConstraint& constraint, const char* which) {
  if (constraint.point && !constraint.point->allFinite()) {
    throw InputError(std::string("shell inference: the ") + which +
                     " end's known point is not finite");
  }
  if (constraint.height && (!std::isfinite(*constraint.height) || *constraint.height < 0.0)) {
    throw InputError(std::string("shell inference: expected the ") + which +
                     " end's known height to be finite and >= 0, found " +
                     std::to_string(*constraint.height));
  }
}

// The known height of an end: given, else the distance of its known point, else nullopt.
std::optional<double> knownHeight(const EndConstraint& constraint, const Context& context) {
  if (constraint.height) {
    return constraint.height;
  }
  if (constraint.point) {
    return context.distanceTo(*constraint.point);
  }
  return std::nullopt;
}

// Shell heights per sample (Sec. 3.2, shell projection): interpolated along the stroke between
// the ends' known heights; an unknown end takes the constant max(d1, dn, h1..hn).
struct ShellHeights {
  std::vector<double> heights;
  std::string detail;
};

ShellHeights shellHeights(Context& context, const EndConstraint& start, const EndConstraint& end) {
  const std::size_t n = context.size();
  const auto known1 = knownHeight(start, context);
  const auto knownN = knownHeight(end, context);
  double fallback = 0.0;
  std::string detail;
  if (!known1 || !knownN) {
    const double d1 = context.closestOnRay(0).distance;
    const double dn = context.closestOnRay(n - 1).distance;
    double h = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      h = std::max(h, context.aboveHeight(i));
    }
    fallback = std::max({d1, dn, h});
    detail = std::string(h > std::max(d1, dn) ? "height max(h1..hn)" : "height max(d1, dn)") +
             " = " + std::to_string(fallback);
  }
  const double h1 = known1.value_or(fallback);
  const double hn = knownN.value_or(fallback);
  if (known1 && knownN) {
    detail = "heights interpolated between the known ends";
  } else if (known1 || knownN) {
    detail = "heights interpolated from the known end to max(d1, dn, h1..hn) = " +
             std::to_string(fallback);
  }
  ShellHeights out;
  out.heights.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = context.fraction(i);
    out.heights[i] = (1.0 - u) * h1 + u * hn;
  }
  out.detail = std::move(detail);
  return out;
}

// The anchor of an end for bridging and planes: the known point, else S_1 / S_n.
Vec3 endAnchor(Context& context, const EndConstraint& constraint, std::size_t index) {
  if (constraint.point) {
    return *constraint.point;
  }
  return context.closestOnRay(index).point;
}

// The sample on the minimum-skew view plane through a and b, or the ray point nearest the chord
// when its ray misses that plane.
Vec3 onBridge(Context& context, std::size_t i, const Vec3& a, const Vec3& b) {
  const Plane plane = geometry::minimumSkewPlaneThrough(a, b, viewDirection(context.camera(), a));
  if (auto p = context.onPlane(i, plane)) {
    return *p;
  }
  const Ray& r = context.ray(i);
  const Vec3 mid = 0.5 * (a + b);
  return r.at(std::max(0.0, (mid - r.origin).dot(r.direction)));
}

// ---- The types (Sec. 3.2) ----

// The segment's view depths smoothed along its own rays (each point keeps its pixel), with
// `iterations` passes of z_k <- (z_{k-1} + 2 z_k + z_{k+1}) / 4 on the interior points: a mesh's
// occluding contour follows its edges, zigzagging in depth across the silhouette's triangles.
Polyline3 depthSmoothedSegment(const Polyline3& segment, const view::Camera& camera,
                               int iterations) {
  const std::size_t n = segment.size();
  if (n < 3 || iterations <= 0) {
    return segment;
  }
  std::vector<double> z(n);
  std::vector<Vec2> pixels(n);
  for (std::size_t k = 0; k < n; ++k) {
    z[k] = camera.viewDepth(segment[k]);
    pixels[k] = camera.project(segment[k]).head<2>();
    if (!(z[k] > 0.0) || !pixels[k].allFinite()) {
      return segment;  // a point not in front of the eye: leave the segment as it is
    }
  }
  std::vector<double> next = z;
  for (int pass = 0; pass < iterations; ++pass) {
    for (std::size_t k = 1; k + 1 < n; ++k) {
      next[k] = 0.25 * (z[k - 1] + 2.0 * z[k] + z[k + 1]);
    }
    std::swap(z, next);
  }
  Polyline3 out = segment;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    out[k] = camera.unproject(pixels[k], z[k]);
  }
  return out;
}

Polyline3 matchedContour(Context& context, const ContourMatch& match) {
  if (match.segment.size() < 2) {
    throw InputError(
        "shell inference: expected a contour match segment of at least 2 points, "
        "found " +
        std::to_string(match.segment.size()));
  }
  const Polyline3 segment = depthSmoothedSegment(match.segment, context.camera(),
                                                 context.options().contourSmoothingIterations);
  // Resample the segment at the stroke samples' arc-length fractions, measured in the view (its
  // projection), or in 3D when it projects to a point.
  std::vector<double> along(segment.size(), 0.0);
  for (std::size_t k = 1; k < segment.size(); ++k) {
    const Vec3 a = context.camera().project(segment[k - 1]);
    const Vec3 b = context.camera().project(segment[k]);
    along[k] = along[k - 1] + (b.head<2>() - a.head<2>()).norm();
  }
  if (!(along.back() > 1e-9)) {
    for (std::size_t k = 1; k < segment.size(); ++k) {
      along[k] = along[k - 1] + (segment[k] - segment[k - 1]).norm();
    }
  }
  const double total = along.back();
  Polyline3 out;
  out.reserve(context.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < context.size(); ++i) {
    const double s = context.fraction(i) * total;
    while (k + 2 < segment.size() && along[k + 1] < s) {
      ++k;
    }
    const double span = along[k + 1] - along[k];
    const double u = span > 0.0 ? std::clamp((s - along[k]) / span, 0.0, 1.0) : 0.0;
    const Vec3 q = (1.0 - u) * segment[k] + u * segment[k + 1];
    const Ray& r = context.ray(i);
    out.push_back(r.at(std::max(0.0, (q - r.origin).dot(r.direction))));
  }
  return out;
}

std::optional<Polyline3> unmatchedContour(Context& context, const EndConstraint& start,
                                          const EndConstraint& end) {
  const Vec3 s1 = endAnchor(context, start, 0);
  const Vec3 sn = endAnchor(context, end, context.size() - 1);
  const Plane plane =
      geometry::minimumSkewPlaneThrough(s1, sn, viewDirection(context.camera(), s1));
  return context.projectAll(plane);
}

// Bends the depths of a bridge's samples out[p + 1 .. q - 1] (on their rays, on the minimum-skew
// plane) between its joins p and q by a cubic Hermite correction in the bridge's parameter
// s = (u_k - u_p) / (u_q - u_p) (u the stroke's arc-length fraction): zero at both joins, with
// end slopes that give the bridge's first (last) segment the depth slope of the projected part's
// last (first) segment, where that part has two projected samples (InferenceOptions::
// hermiteBridges). Each sample stays on its ray; a bridge whose correction would put a sample
// behind its ray's origin is left on the plane.
void blendBridge(Context& context, const std::vector<std::optional<Vec3>>& projected, std::size_t p,
                 std::size_t q, Polyline3& out) {
  const std::size_t n = context.size();
  const double span = context.fraction(q) - context.fraction(p);
  if (q <= p + 1 || !(span > 0.0)) {
    return;
  }
  auto depth = [&context, &out](std::size_t k) {
    const Ray& r = context.ray(k);
    return (out[k] - r.origin).dot(r.direction);
  };
  // Ray depth per unit of the stroke's arc-length fraction from sample a to sample b.
  auto slope = [&context, &depth](std::size_t a, std::size_t b) -> std::optional<double> {
    const double du = context.fraction(b) - context.fraction(a);
    if (!(du > 0.0)) {
      return std::nullopt;
    }
    return (depth(b) - depth(a)) / du;
  };
  double length = 0.0;
  for (std::size_t k = p; k < q; ++k) {
    length += (out[k + 1] - out[k]).norm();
  }
  const double limit = context.options().bridgeSlopeLimit * length;
  // The correction's slopes at s = 0 and s = 1 (ray depth per unit s).
  double m0 = 0.0;
  double m1 = 0.0;
  if (p >= 1 && projected[p - 1] && projected[p]) {
    const std::optional<double> part = slope(p - 1, p);
    const std::optional<double> plane = slope(p, p + 1);
    if (part && plane) {
      m0 = std::clamp((*part - *plane) * span, -limit, limit);
    }
  }
  if (q + 1 < n && projected[q] && projected[q + 1]) {
    const std::optional<double> part = slope(q, q + 1);
    const std::optional<double> plane = slope(q - 1, q);
    if (part && plane) {
      m1 = std::clamp((*part - *plane) * span, -limit, limit);
    }
  }
  if (m0 == 0.0 && m1 == 0.0) {
    return;
  }
  std::vector<double> bent(q - p - 1);
  for (std::size_t k = p + 1; k < q; ++k) {
    const double u = (context.fraction(k) - context.fraction(p)) / span;
    const double h10 = u * (u - 1.0) * (u - 1.0);  // Hermite basis of the slope at s = 0
    const double h11 = u * u * (u - 1.0);          // and at s = 1
    bent[k - p - 1] = depth(k) + m0 * h10 + m1 * h11;
    if (!(bent[k - p - 1] > 0.0)) {
      return;
    }
  }
  for (std::size_t k = p + 1; k < q; ++k) {
    out[k] = context.ray(k).at(bent[k - p - 1]);
  }
}

Polyline3 shellProjection(Context& context, const EndConstraint& start, const EndConstraint& end,
                          const std::vector<double>& heights, std::string& detail) {
  const std::size_t n = context.size();
  std::vector<std::optional<Vec3>> projected(n);
  std::size_t failures = 0;
  for (std::size_t i = 0; i < n; ++i) {
    projected[i] = context.offsetCrossing(i, heights[i]);
    if (!projected[i]) {
      ++failures;
    }
  }
  // Bridge each run of failures on the minimum-skew view plane between its neighbours that
  // project (the piece's end anchors at its ends).
  Polyline3 out(n);
  std::vector<std::pair<std::size_t, std::size_t>> bridges;  // the joins of each bridge
  std::size_t i = 0;
  while (i < n) {
    if (projected[i]) {
      out[i] = *projected[i];
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && !projected[j]) {
      ++j;
    }
    const Vec3 a = i > 0 ? *projected[i - 1] : endAnchor(context, start, 0);
    const Vec3 b = j < n ? *projected[j] : endAnchor(context, end, n - 1);
    for (std::size_t k = i; k < j; ++k) {
      if (k == 0) {
        out[k] = a;  // S_1 (on the first ray) or the known start
      } else if (k == n - 1 && j == n) {
        out[k] = b;  // S_n or the known end
      } else {
        out[k] = onBridge(context, k, a, b);
      }
    }
    bridges.emplace_back(i > 0 ? i - 1 : 0, j < n ? j : n - 1);
    i = j;
  }
  if (context.options().hermiteBridges) {
    for (const auto& [p, q] : bridges) {  // now that every projected point is in `out`
      blendBridge(context, projected, p, q, out);
    }
  }
  if (failures > 0) {
    detail += "; " + std::to_string(failures) + " samples bridged on minimum-skew view planes";
  }
  return out;
}

// The mean of the facing normals of the samples on the base geometry; nullopt when none is on.
std::optional<Vec3> averageNormal(Context& context) {
  Vec3 sum = Vec3::Zero();
  bool any = false;
  for (std::size_t i = 0; i < context.size(); ++i) {
    if (const auto& h = context.hit(i)) {
      sum += facingNormal(*h, context.ray(i));
      any = true;
    }
  }
  if (!any || sum.norm() < 1e-12) {
    return std::nullopt;
  }
  return sum.normalized();
}

std::optional<Polyline3> tangentPlane(Context& context, const EndConstraint& start,
                                      const EndConstraint& end, const std::vector<double>& heights,
                                      double& height, std::string& detail) {
  if (start.point && end.point) {
    detail = "tangent plane through two known ends: minimum-skew view plane";
    return context.projectAll(geometry::minimumSkewPlaneThrough(
        *start.point, *end.point, viewDirection(context.camera(), *start.point)));
  }
  if (start.point || end.point) {
    const Vec3 p = start.point ? *start.point : *end.point;
    detail = "tangent plane through one known end: least-foreshortened XYZ plane";
    return context.projectAll(
        geometry::leastForeshortenedAxisPlane(p, viewDirection(context.camera(), p)));
  }
  double sum = 0.0;
  for (double h : heights) {
    sum += h;
  }
  height = sum / static_cast<double>(heights.size());
  auto normal = averageNormal(context);
  // The plane of the average normal, tangent to the offset surface at `height` over the samples
  // on the base: the supporting plane max_i (n . B_i) + height.
  double offset = -kInfinity;
  if (normal) {
    for (std::size_t i = 0; i < context.size(); ++i) {
      if (const auto& h = context.hit(i)) {
        offset = std::max(offset, normal->dot(h->point));
      }
    }
  } else {
    // No sample on the base (a forced type): the direction from the base to the middle
    // sample's nearest ray point.
    const RayClosest s = context.closestOnRay(context.size() / 2);
    const Ray& r = context.ray(context.size() / 2);
    normal = -r.direction;
    offset = normal->dot(s.point) - s.distance;
  }
  detail += "; tangent plane at height " + std::to_string(height);
  return context.projectAll(Plane{*normal * (offset + height), *normal});
}

std::optional<Polyline3> normalPlane(Context& context, std::string& detail) {
  const std::size_t n = context.size();
  const auto& h1 = context.hit(0);
  const auto& hn = context.hit(n - 1);
  if (!h1 && !hn) {
    throw InputError(
        "shell inference: a normal plane curve needs an end on the base geometry; "
        "found both ends off it");
  }
  Plane plane;
  if (h1 && hn) {
    const Vec3 n1 = facingNormal(*h1, context.ray(0));
    const Vec3 nn = facingNormal(*hn, context.ray(n - 1));
    const Vec3 average = n1 + nn;
    const Vec3 point = 0.5 * (h1->point + hn->point);
    const Vec3 across = hn->point - h1->point;
    const Vec3 normal = average.cross(across);
    if (average.norm() > 1e-9 && normal.norm() > 1e-9 * std::max(across.norm(), 1e-300)) {
      // The plane of the two attachments and their average normal (Sec. 3.1).
      plane = Plane{point, normal.normalized()};
      detail = "normal plane through both attachments and their average normal";
    } else {
      plane = geometry::minimumSkewPlane(point, average, viewDirection(context.camera(), point));
      detail = "normal plane: minimum-skew view plane of the averaged attachments";
    }
  } else {
    const std::size_t i = h1 ? 0 : n - 1;
    const scene::Hit& hit = h1 ? *h1 : *hn;
    plane = geometry::minimumSkewPlane(hit.point, facingNormal(hit, context.ray(i)),
                                       viewDirection(context.camera(), hit.point));
    detail = std::string("normal plane: minimum-skew view plane through I") + (h1 ? "1" : "n") +
             " along its normal";
  }
  return context.projectAll(plane);
}

// Neighbour averaging of the interior points' view depths along their rays.
void smoothDepths(Polyline3& points, const Polyline2& pixels, const view::Camera& camera,
                  int iterations) {
  const std::size_t n = points.size();
  if (n < 3 || iterations <= 0) {
    return;
  }
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) {
    z[i] = camera.viewDepth(points[i]);
  }
  std::vector<double> next = z;
  for (int pass = 0; pass < iterations; ++pass) {
    for (std::size_t i = 1; i + 1 < n; ++i) {
      next[i] = 0.25 * (z[i - 1] + 2.0 * z[i] + z[i + 1]);
    }
    std::swap(z, next);
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    points[i] = camera.unproject(pixels[i], z[i]);
  }
}

struct DepthStats {
  double variation = kInfinity;  // max |z_{i+1} - z_i| / z_max
  double ratio = 0.0;            // z_min / z_max
  bool valid = false;            // every point in front of the camera
};

DepthStats depthStats(const Polyline3& points, const view::Camera& camera) {
  DepthStats stats;
  if (points.size() < 2) {
    return stats;
  }
  double zMin = kInfinity;
  double zMax = -kInfinity;
  double step = 0.0;
  double previous = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double z = camera.viewDepth(points[i]);
    if (!(z > 0.0) || !std::isfinite(z)) {
      return stats;
    }
    zMin = std::min(zMin, z);
    zMax = std::max(zMax, z);
    if (i > 0) {
      step = std::max(step, std::abs(z - previous));
    }
    previous = z;
  }
  stats.variation = step / zMax;
  stats.ratio = zMin / zMax;
  stats.valid = true;
  return stats;
}

bool fitStats(const DepthStats& stats, const InferenceOptions& options) {
  return stats.valid && stats.variation <= options.depthVariation &&
         stats.ratio >= options.depthRatio;
}

// Fills heights (each point's distance to the base) and, when unset, the mean height.
void finish(InferredCurve& curve, Context& context, std::optional<double> shellHeight) {
  curve.heights.resize(curve.points.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    curve.heights[i] = context.distanceTo(curve.points[i]);
    sum += curve.heights[i];
  }
  curve.height = shellHeight
                     ? *shellHeight
                     : sum / static_cast<double>(std::max<std::size_t>(1, curve.points.size()));
}

InferredCurve planarCurve(Context& context, const Vec3& first, const std::optional<Vec3>& last) {
  struct Candidate {
    Plane plane;
    bool throughBoth = false;
    std::string name;
  };
  std::vector<Candidate> candidates;
  const bool two = last && (*last - first).norm() > 1e-9 * std::max(1.0, context.diagonal());
  if (two) {
    candidates.push_back(
        {geometry::minimumSkewPlaneThrough(first, *last, viewDirection(context.camera(), first)),
         true, "minimum-skew view plane through both ends"});
  }
  const char* axes = "xyz";
  for (const Plane& plane : geometry::axisPlanes(first)) {
    const int axis = plane.normal.x() != 0.0 ? 0 : (plane.normal.y() != 0.0 ? 1 : 2);
    const bool both = two && std::abs(plane.signedDistance(*last)) <= 1e-9 * context.diagonal();
    candidates.push_back(
        {plane, both, std::string(1, axes[axis]) + " plane through the first end"});
  }
  if (last) {
    for (const Plane& plane : geometry::axisPlanes(*last)) {
      const int axis = plane.normal.x() != 0.0 ? 0 : (plane.normal.y() != 0.0 ? 1 : 2);
      const bool both = two && std::abs(plane.signedDistance(first)) <= 1e-9 * context.diagonal();
      candidates.push_back(
          {plane, both, std::string(1, axes[axis]) + " plane through the last end"});
    }
  }
  // Fit before unfit; then through both ends; then least foreshortened (largest z_min / z_max).
  std::optional<Polyline3> best;
  std::string bestName;
  bool bestFit = false;
  bool bestBoth = false;
  double bestRatio = -1.0;
  for (const Candidate& candidate : candidates) {
    auto points = context.projectAll(candidate.plane);
    if (!points) {
      continue;
    }
    const DepthStats stats = depthStats(*points, context.camera());
    if (!stats.valid) {
      continue;
    }
    const bool fit = fitStats(stats, context.options());
    const bool better = !best || (fit != bestFit                      ? fit
                                  : candidate.throughBoth != bestBoth ? candidate.throughBoth
                                                                      : stats.ratio > bestRatio);
    if (better) {
      best = std::move(points);
      bestName = candidate.name;
      bestFit = fit;
      bestBoth = candidate.throughBoth;
      bestRatio = stats.ratio;
    }
  }
  if (!best) {
    throw InputError(
        "shell inference: no planar reading of the stroke: no minimum-skew view "
        "plane or XYZ plane through its ends meets every sample's ray in front of "
        "the camera");
  }
  InferredCurve curve;
  curve.points = std::move(*best);
  curve.type = CurveType::PlanarFallback;
  curve.fellBack = true;
  curve.detail = "planar: " + bestName + (bestFit ? "" : " (no candidate is fit)");
  finish(curve, context, std::nullopt);
  return curve;
}

}  // namespace

bool isFit(const InferredCurve& curve, const view::Camera& camera,
           const InferenceOptions& options) {
  return fitStats(depthStats(curve.points, camera), options);
}

InferredCurve fittestPlanarCurve(const Polyline2& pixels, const Vec3& first,
                                 const std::optional<Vec3>& last, const ShellScene& scene,
                                 const InferenceOptions& options) {
  requirePixels(pixels);
  requireScene(scene);
  if (!first.allFinite() || (last && !last->allFinite())) {
    throw InputError("fittestPlanarCurve: expected finite end points, found a NaN or infinity");
  }
  Context context(pixels, scene, options);
  return planarCurve(context, first, last);
}

InferredCurve inferCurve(const Polyline2& pixels, CurveType type,
                         const std::optional<ContourMatch>& match, const ShellScene& scene,
                         const EndConstraint& start, const EndConstraint& end, bool forcePlanar,
                         const InferenceOptions& options) {
  requirePixels(pixels);
  requireScene(scene);
  requireConstraint(start, "start");
  requireConstraint(end, "end");
  if (type == CurveType::PlanarFallback) {
    throw InputError(
        "shell inference: expected a curve type to infer, found planar_fallback "
        "(which only the fitness test assigns)");
  }
  Context context(pixels, scene, options);
  const std::size_t n = pixels.size();

  // The space modifier with known ends: the planar reading through them directly.
  if (forcePlanar && (start.point || end.point)) {
    InferredCurve curve;
    std::optional<Polyline3> points;
    if (start.point && end.point) {
      points = context.projectAll(geometry::minimumSkewPlaneThrough(
          *start.point, *end.point, viewDirection(scene.camera, *start.point)));
      curve.detail = "forced planar: minimum-skew view plane through the two known ends";
    } else {
      const Vec3 p = start.point ? *start.point : *end.point;
      points = context.projectAll(
          geometry::leastForeshortenedAxisPlane(p, viewDirection(scene.camera, p)));
      curve.detail = "forced planar: least-foreshortened XYZ plane through the known end";
    }
    if (!points) {
      return planarCurve(context, start.point ? *start.point : *end.point,
                         start.point && end.point ? end.point : std::nullopt);
    }
    curve.points = std::move(*points);
    if (start.point) {
      curve.points.front() = *start.point;
    }
    if (end.point) {
      curve.points.back() = *end.point;
    }
    curve.type = CurveType::PlanarFallback;
    curve.fellBack = true;
    finish(curve, context, std::nullopt);
    return curve;
  }

  InferredCurve curve;
  curve.type = type;
  std::optional<Polyline3> points;
  std::optional<double> shellHeight;
  switch (type) {
    case CurveType::ShellContour:
      if (match) {
        points = matchedContour(context, *match);
        curve.detail = "shell contour through the rays' closest points to the matched segment";
      } else {
        points = unmatchedContour(context, start, end);
        curve.detail = "shell contour on the minimum-skew view plane through S1 and Sn";
      }
      break;
    case CurveType::ShellProjection: {
      ShellHeights heights = shellHeights(context, start, end);
      curve.detail = "shell projection, " + heights.detail;
      points = shellProjection(context, start, end, heights.heights, curve.detail);
      double sum = 0.0;
      for (double h : heights.heights) {
        sum += h;
      }
      shellHeight = sum / static_cast<double>(n);
      break;
    }
    case CurveType::TangentPlane: {
      double height = 0.0;
      std::vector<double> heights;
      if (!start.point || !end.point) {
        ShellHeights shell = shellHeights(context, start, end);
        heights = std::move(shell.heights);
        curve.detail = shell.detail;
      }
      points = tangentPlane(context, start, end, heights, height, curve.detail);
      if (!start.point && !end.point) {
        shellHeight = height;
      }
      break;
    }
    case CurveType::NormalPlane:
      points = normalPlane(context, curve.detail);
      break;
    case CurveType::PlanarFallback:
      break;
  }

  if (points) {
    if (start.point) {
      points->front() = *start.point;
    }
    if (end.point) {
      points->back() = *end.point;
    }
    smoothDepths(*points, pixels, scene.camera, options.depthSmoothingIterations);
    curve.points = std::move(*points);
    finish(curve, context, shellHeight);
  }

  const bool fit = points && isFit(curve, scene.camera, options);
  if (fit && !forcePlanar) {
    return curve;
  }
  // Unfit (or a plane the rays miss), or the space modifier without known ends: the fittest
  // planar reading through the curve's ends (the known ones, else the inferred ones).
  Vec3 first = start.point ? *start.point : Vec3::Zero();
  std::optional<Vec3> last = end.point;
  if (!start.point) {
    first = points ? curve.points.front() : endAnchor(context, start, 0);
  }
  if (!last) {
    last = points ? curve.points.back() : endAnchor(context, end, n - 1);
  }
  const std::string why = forcePlanar ? "forced planar" : (points ? "unfit" : "no projection");
  InferredCurve planar = planarCurve(context, first, last);
  if (start.point || end.point) {
    if (start.point) {
      planar.points.front() = *start.point;
    }
    if (end.point) {
      planar.points.back() = *end.point;
    }
    finish(planar, context, std::nullopt);
  }
  planar.detail =
      std::string(curveTypeName(type)) + " " + why + " (" + curve.detail + "); " + planar.detail;
  return planar;
}

}  // namespace skein::tools::shell
