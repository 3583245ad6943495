#include "skein/tools/gestures/gesture_recognizer.h"

#include "skein/geometry/arc_length.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace skein::tools::gestures {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

struct NamedKind {
  GestureKind kind;
  std::string_view name;
};

constexpr std::array<NamedKind, 8> kKindNames{{
    {GestureKind::None, "none"},
    {GestureKind::Tap, "tap"},
    {GestureKind::ScratchOut, "scratch_out"},
    {GestureKind::RollClockwise, "roll_clockwise"},
    {GestureKind::RollCounterClockwise, "roll_counter_clockwise"},
    {GestureKind::Lasso, "lasso"},
    {GestureKind::Span, "span"},
    {GestureKind::Flick, "flick"},
}};

std::string num(double v, int decimals = 1) {
  std::array<char, 64> buf{};
  std::snprintf(buf.data(), buf.size(), "%.*f", decimals, v);
  return buf.data();
}

// 2D cross product; positive when b turns clockwise from a on screen (pixel y points down).
double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double signedAngle(const Vec2& a, const Vec2& b) {
  return std::atan2(cross(a, b), a.dot(b));
}

// Points at equal arc-length spacing along the polyline (first and last kept), then smoothed
// twice with a [1 2 1] / 4 filter that keeps the end points.
std::vector<Vec2> resample(const std::vector<Vec2>& pts, const std::vector<double>& s,
                           double spacing) {
  const double length = s.back();
  const int segments = std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(segments) + 1);
  std::size_t j = 0;
  for (int k = 0; k <= segments; ++k) {
    const double target = length * k / segments;
    while (j + 2 < pts.size() && s[j + 1] < target) {
      ++j;
    }
    const double seg = s[j + 1] - s[j];
    const double u = seg > 0.0 ? std::clamp((target - s[j]) / seg, 0.0, 1.0) : 0.0;
    out.emplace_back(pts[j] + u * (pts[j + 1] - pts[j]));
  }
  for (int pass = 0; pass < 2 && out.size() > 2; ++pass) {
    std::vector<Vec2> next = out;
    for (std::size_t i = 1; i + 1 < out.size(); ++i) {
      next[i] = 0.25 * (out[i - 1] + 2.0 * out[i] + out[i + 1]);
    }
    out = std::move(next);
  }
  return out;
}

// Convex hull by the monotone chain, counter-clockwise in pixel (x, y) coordinates.
std::vector<Vec2> convexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) {
    return pts;
  }
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (const Vec2& p : pts) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) {
      --k;
    }
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], pts[i - 1] - hull[k - 2]) <= 0.0) {
      --k;
    }
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// Signed shoelace area of a closed polygon.
double signedArea(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    a += cross(poly[i], poly[(i + 1) % poly.size()]);
  }
  return 0.5 * a;
}

// Area centroid of a closed polygon (vertex mean when degenerate).
Vec2 centroid(const std::vector<Vec2>& poly) {
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : poly) {
    mean += p;
  }
  mean /= static_cast<double>(poly.size());
  const double area = signedArea(poly);
  if (std::abs(area) < 1e-9) {
    return mean;
  }
  Vec2 c = Vec2::Zero();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i] - mean;
    const Vec2 b = poly[(i + 1) % poly.size()] - mean;
    c += (a + b) * cross(a, b);
  }
  return mean + c / (6.0 * area);
}

double meanDistance(const std::vector<Vec2>& pts, const Vec2& c) {
  double sum = 0.0;
  for (const Vec2& p : pts) {
    sum += (p - c).norm();
  }
  return sum / static_cast<double>(pts.size());
}

// Parameter u along segment a0-a1 where it properly crosses b0-b1, if it does.
std::optional<double> crossing(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const Vec2 r = a1 - a0;
  const Vec2 q = b1 - b0;
  const double den = cross(r, q);
  if (std::abs(den) < 1e-12) {
    return std::nullopt;
  }
  const double u = cross(b0 - a0, q) / den;
  const double v = cross(b0 - a0, r) / den;
  if (u < 0.0 || u > 1.0 || v < 0.0 || v > 1.0) {
    return std::nullopt;
  }
  return u;
}

// The loop of a curl or lasso: the part between its outermost self-crossing, or the whole stroke
// (closed by its end-to-start gap) when it does not cross itself.
struct Loop {
  std::vector<Vec2> polygon;
  bool crosses = false;
  double gapRatio = 0.0;
  double tailRatio = 0.0;
  double solidity = 0.0;
};

Loop findLoop(const std::vector<Vec2>& q) {
  Loop loop;
  const std::vector<double> qs = geometry::cumulativeArcLength(q);
  const std::size_t n = q.size();
  std::size_t bestI = 0;
  std::size_t bestJ = 0;
  double bestU = 0.0;
  double bestV = 0.0;
  // A crossing that closes less than 30 % of the stroke is a hook or a knot, not the loop.
  const std::size_t minSpan = std::max<std::size_t>(2, (3 * n) / 10);
  for (std::size_t i = 0; i + minSpan + 1 < n; ++i) {
    // Only pairs spanning more than the best so far: the outermost crossing wins.
    for (std::size_t j = n - 2; j >= i + minSpan && (!loop.crosses || j - i > bestJ - bestI); --j) {
      if (const auto u = crossing(q[i], q[i + 1], q[j], q[j + 1])) {
        bestI = i;
        bestJ = j;
        bestU = *u;
        bestV = crossing(q[j], q[j + 1], q[i], q[i + 1]).value_or(0.0);
        loop.crosses = true;
        break;
      }
    }
  }
  double loopLength = 0.0;
  if (loop.crosses) {
    const Vec2 x = q[bestI] + bestU * (q[bestI + 1] - q[bestI]);
    loop.polygon.push_back(x);
    for (std::size_t k = bestI + 1; k <= bestJ; ++k) {
      loop.polygon.push_back(q[k]);
    }
    for (std::size_t k = 0; k < loop.polygon.size(); ++k) {
      loopLength += (loop.polygon[(k + 1) % loop.polygon.size()] - loop.polygon[k]).norm();
    }
  } else {
    loop.polygon = q;
    loopLength = qs.back();
  }
  const double diameter = std::max(loopLength / std::numbers::pi, 1e-9);
  loop.gapRatio = loop.crosses ? 0.0 : (q.back() - q.front()).norm() / diameter;
  if (loop.crosses) {
    // The tails: before the crossing and after it (a lasso's are a short overshoot).
    const double tailIn = qs[bestI] + bestU * (qs[bestI + 1] - qs[bestI]);
    const double tailOut = qs.back() - (qs[bestJ] + bestV * (qs[bestJ + 1] - qs[bestJ]));
    loop.tailRatio = std::max(0.0, tailIn + tailOut) / diameter;
  }
  const double hullArea = std::abs(signedArea(convexHull(loop.polygon)));
  loop.solidity = hullArea > 1e-9 ? std::abs(signedArea(loop.polygon)) / hullArea : 0.0;
  return loop;
}

// Indices (into q) of the cusps: runs of points where the direction of the k samples before
// point i - gap and that of the k samples after point i + gap differ by at least minAngle, and
// those of the k samples right before and after point i by at least minSharpAngle; one cusp per
// run, at its sharpest point. The gap steps over a reversal that sparse samples (a mouse at
// 60 Hz) cut off with a chord, so that the directions are those of the swings on either side;
// the second test keeps smooth bends (a small loop) out, which turn little next to any point.
std::vector<std::size_t> findCusps(const std::vector<Vec2>& q, std::size_t k, std::size_t gap,
                                   double minAngle, double minSharpAngle) {
  std::vector<std::size_t> cusps;
  const std::size_t reach = k + gap;
  if (q.size() < 2 * reach + 1) {
    return cusps;
  }
  const auto turn = [](const Vec2& in, const Vec2& out) {
    return (in.norm() > 1e-9 && out.norm() > 1e-9) ? std::abs(signedAngle(in, out)) : 0.0;
  };
  double runBest = -1.0;
  std::size_t runAt = 0;
  for (std::size_t i = reach; i + reach < q.size(); ++i) {
    const double angle = turn(q[i - gap] - q[i - reach], q[i + reach] - q[i + gap]);
    const double sharp = turn(q[i] - q[i - k], q[i + k] - q[i]);
    if (angle >= minAngle && sharp >= minSharpAngle) {
      if (angle > runBest) {
        runBest = angle;
        runAt = i;
      }
    } else if (runBest >= 0.0) {
      cusps.push_back(runAt);
      runBest = -1.0;
    }
  }
  if (runBest >= 0.0) {
    cusps.push_back(runAt);
  }
  return cusps;
}

Gesture none(std::string reason, const StrokeFeatures& f) {
  Gesture g;
  g.reason = std::move(reason);
  g.features = f;
  return g;
}

std::string describe(const StrokeFeatures& f) {
  return "extent " + num(f.extent) + " px, path " + num(f.pathLength) + " px, " +
         num(f.durationMs, 0) + " ms, turning " + num(f.turningDeg, 0) + " deg, " +
         std::to_string(f.cusps) + " cusps, straightness " + num(f.straightness, 2);
}

}  // namespace

std::string_view gestureKindName(GestureKind kind) {
  for (const NamedKind& k : kKindNames) {
    if (k.kind == kind) {
      return k.name;
    }
  }
  return "none";
}

std::optional<GestureKind> gestureKindFromName(std::string_view name) {
  for (const NamedKind& k : kKindNames) {
    if (k.name == name) {
      return k.kind;
    }
  }
  return std::nullopt;
}

Gesture recognizeGesture(const document::Stroke& stroke, const GestureContext& context,
                         const GestureOptions& o) {
  StrokeFeatures f;
  if (stroke.points.empty()) {
    return none("empty stroke", f);
  }
  // Samples with times made non-decreasing.
  std::vector<Vec2> raw;
  std::vector<double> sampleTimes;
  raw.reserve(stroke.points.size());
  sampleTimes.reserve(stroke.points.size());
  for (const document::StrokePoint& p : stroke.points) {
    if (!allFinite(p.position) || !std::isfinite(p.timeMs)) {
      return none("a sample has a non-finite coordinate or time (Stroke::validate rejects it)", f);
    }
    raw.push_back(p.position);
    sampleTimes.push_back(sampleTimes.empty() ? p.timeMs : std::max(p.timeMs, sampleTimes.back()));
  }
  const double scale = context.viewportSize.minCoeff() > 0.0 && allFinite(context.viewportSize)
                           ? std::clamp(context.viewportSize.minCoeff() / 1000.0, 0.25, 4.0)
                           : 1.0;
  const auto px = [scale](double referencePixels) { return referencePixels * scale; };

  Vec2 lo = raw.front();
  Vec2 hi = raw.front();
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : raw) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    mean += p;
  }
  mean /= static_cast<double>(raw.size());
  f.extent = (hi - lo).norm();
  f.durationMs = sampleTimes.back() - sampleTimes.front();

  // The geometry uses the samples thinned to a minimum spacing, so that the tremor of a pen
  // moving slowly (at the ends of a deliberate stroke) or resting adds neither length nor
  // turning; `progress` is the thinned arc length reached at each sample.
  const double minSpacing = std::clamp(0.02 * f.extent, px(1.5), px(4.0));
  std::vector<Vec2> pts{raw.front()};
  std::vector<double> progress{0.0};
  double arcSoFar = 0.0;
  for (std::size_t i = 1; i < raw.size(); ++i) {
    const double step = (raw[i] - pts.back()).norm();
    if (step >= minSpacing) {
      arcSoFar += step;
      pts.push_back(raw[i]);
    }
    progress.push_back(arcSoFar);
  }
  if (pts.size() > 1 && raw.back() != pts.back()) {
    // The last sample closes the stroke: it replaces the last kept point.
    arcSoFar +=
        (raw.back() - pts[pts.size() - 2]).norm() - (pts.back() - pts[pts.size() - 2]).norm();
    pts.back() = raw.back();
    progress.back() = arcSoFar;
  } else if (pts.size() == 1 && raw.back() != pts.back()) {
    arcSoFar += (raw.back() - pts.back()).norm();
    pts.push_back(raw.back());
    progress.back() = arcSoFar;
  }
  const std::vector<double> s = geometry::cumulativeArcLength(pts);
  f.samples = static_cast<int>(pts.size());
  f.pathLength = s.back();
  const double chord = (raw.back() - raw.front()).norm();
  f.straightness = f.pathLength > 0.0 ? chord / f.pathLength : 1.0;

  // 1. Tap: barely moves, short.
  if (f.extent <= px(o.tapMaxExtent)) {
    if (f.durationMs <= o.tapMaxDurationMs) {
      Gesture g;
      g.kind = GestureKind::Tap;
      g.data = TapData{mean};
      g.features = f;
      g.reason = "tap: extent " + num(f.extent) + " px <= " + num(px(o.tapMaxExtent)) + ", " +
                 num(f.durationMs, 0) + " ms <= " + num(o.tapMaxDurationMs, 0);
      return g;
    }
    return none("none: a press-and-hold (extent " + num(f.extent) + " px, " + num(f.durationMs, 0) +
                    " ms > " + num(o.tapMaxDurationMs, 0) + " ms)",
                f);
  }
  if (pts.size() < 2 || f.pathLength < px(o.minGestureLength)) {
    return none("none: too short to be a gesture (" + describe(f) + ")", f);
  }

  // Resampled, smoothed polyline: turning and cusps.
  const double spacing = std::max(f.pathLength / 96.0, minSpacing);
  const std::vector<Vec2> q = resample(pts, s, spacing);
  const std::vector<double> qs = geometry::cumulativeArcLength(q);
  // Turning leaves out the ends, where the pen lands and lifts with short hooks that can turn
  // by anything up to 180 degrees.
  const double endTrim = std::min(std::max(0.04 * f.pathLength, px(3.0)), 0.15 * f.pathLength);
  double turning = 0.0;
  double absTurning = 0.0;
  for (std::size_t i = 1; i + 1 < q.size(); ++i) {
    if (qs[i] < endTrim || qs[i] > qs.back() - endTrim) {
      continue;
    }
    const double d = signedAngle(q[i] - q[i - 1], q[i + 1] - q[i]);
    turning += d;
    absTurning += std::abs(d);
  }
  f.turningDeg = turning * kDegPerRad;
  const double qSpacing = f.pathLength / static_cast<double>(q.size() - 1);
  const auto window = static_cast<std::size_t>(
      std::max(1.0, std::round(o.cuspWindowFraction * f.extent / std::max(qSpacing, 1e-9))));
  const std::vector<std::size_t> cuspAt = findCusps(
      q, window, static_cast<std::size_t>(o.cuspGapFraction * static_cast<double>(window)),
      o.cuspMinAngleDeg / kDegPerRad, o.cuspMinSharpDeg / kDegPerRad);
  f.cusps = static_cast<int>(cuspAt.size());

  // Speed at the end relative to the mean speed (flicks end in motion), over the last
  // flickEndWindow of the duration and at least the last interval. A last interval that moved,
  // but less than flickCutLastRatio x the one before it, is left out: the release cut that
  // frame short (at 60 Hz it is a fifth of a flick). One without motion (a rest) is kept.
  if (f.durationMs > 0.0 && f.pathLength > 0.0) {
    std::size_t end = sampleTimes.size() - 1;
    while (end > 0 && sampleTimes[end - 1] == sampleTimes[end]) {
      --end;
    }
    if (end >= 2) {
      std::size_t prev = end - 1;
      while (prev > 0 && sampleTimes[prev - 1] == sampleTimes[prev]) {
        --prev;
      }
      const double last = progress[end] - progress[prev];
      const double before = prev > 0 ? progress[prev] - progress[prev - 1] : 0.0;
      if (prev > 0 && last > 0.0 && last < o.flickCutLastRatio * before) {
        end = prev;
      }
    }
    const double endTime = sampleTimes[end];
    const double endWindow =
        std::max(o.flickEndWindow * f.durationMs, end > 0 ? endTime - sampleTimes[end - 1] : 0.0);
    const double tw = endTime - endWindow;
    double arcAt = 0.0;
    for (std::size_t i = 1; i <= end; ++i) {
      if (sampleTimes[i] >= tw) {
        const double dt = sampleTimes[i] - sampleTimes[i - 1];
        const double u = dt > 0.0 ? std::clamp((tw - sampleTimes[i - 1]) / dt, 0.0, 1.0) : 1.0;
        arcAt = progress[i - 1] + u * (progress[i] - progress[i - 1]);
        break;
      }
    }
    const double meanSpeed = progress.back() / f.durationMs;
    f.endSpeedRatio =
        endWindow > 0.0 ? std::max(0.0, progress[end] - arcAt) / endWindow / meanSpeed : 0.0;
  }

  // 2. Scratch-out: several sharp reversals in a compact region, much path for its extent.
  const double pathRatio = f.pathLength / std::max(f.extent, 1e-9);
  if (f.cusps >= o.scratchMinCusps && f.extent <= px(o.scratchMaxExtent) &&
      pathRatio >= o.scratchMinPathRatio) {
    ScratchOutData d;
    d.cusps = f.cusps;
    for (const std::size_t i : cuspAt) {
      d.cuspPoints.push_back(q[i]);
    }
    d.boundsMin = lo;
    d.boundsMax = hi;
    d.extent = f.extent;
    d.pathLength = f.pathLength;
    d.region = convexHull(pts);
    // Principal axis of the samples, oriented along the drawing, and the extent along it.
    double sxx = 0.0;
    double sxy = 0.0;
    double syy = 0.0;
    for (const Vec2& p : pts) {
      const Vec2 r = p - mean;
      sxx += r.x() * r.x();
      sxy += r.x() * r.y();
      syy += r.y() * r.y();
    }
    const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
    Vec2 axis(std::cos(angle), std::sin(angle));
    if (axis.dot(pts.back() - pts.front()) < 0.0) {
      axis = -axis;
    }
    double tMin = 0.0;
    double tMax = 0.0;
    for (const Vec2& p : pts) {
      tMin = std::min(tMin, (p - mean).dot(axis));
      tMax = std::max(tMax, (p - mean).dot(axis));
    }
    d.axisStart = mean + tMin * axis;
    d.axisEnd = mean + tMax * axis;
    Gesture g;
    g.kind = GestureKind::ScratchOut;
    g.data = std::move(d);
    g.features = f;
    g.reason = "scratch_out: " + std::to_string(f.cusps) +
               " cusps >= " + std::to_string(o.scratchMinCusps) + ", extent " + num(f.extent) +
               " px <= " + num(px(o.scratchMaxExtent)) + ", path/extent " + num(pathRatio, 2) +
               " >= " + num(o.scratchMinPathRatio, 2);
    return g;
  }

  // Straightness, on the smoothed polyline without the first and last 8 % of it (hooks).
  double deviation = 0.0;
  {
    const double qLength = qs.back();
    const double trim = 0.08 * qLength;
    const Vec2 a = geometry::pointAtArcLength(q, qs, trim);
    const Vec2 b = geometry::pointAtArcLength(q, qs, qLength - trim);
    const double inner = (b - a).norm();
    f.straightness = qLength > 0.0 ? inner / std::max(qLength - 2.0 * trim, 1e-9) : 1.0;
    if (inner > 1e-9) {
      const Vec2 dir = (b - a) / inner;
      for (std::size_t i = 0; i < q.size(); ++i) {
        if (qs[i] >= trim && qs[i] <= qLength - trim) {
          deviation = std::max(deviation, std::abs(cross(dir, q[i] - a)));
        }
      }
      deviation /= inner;
    }
  }

  // 3. Lasso and roll: turning about once in one direction, small.
  const double absT = std::abs(f.turningDeg);
  const bool lassoTurning = absT >= o.lassoMinTurningDeg && absT <= o.lassoMaxTurningDeg;
  const bool rollTurning = absT >= o.rollMinTurningDeg && absT <= o.rollMaxTurningDeg;
  if (f.straightness <= o.loopMaxStraightness &&
      ((lassoTurning && f.extent <= px(o.lassoMaxExtent)) ||
       (rollTurning && f.extent <= px(o.rollMaxExtent)))) {
    const Loop loop = findLoop(q);
    f.selfCrossing = loop.crosses;
    f.loopGapRatio = loop.gapRatio;
    f.loopTailRatio = loop.tailRatio;
    f.loopSolidity = loop.solidity;
    f.endGapRatio = (raw.back() - raw.front()).norm() / std::max(f.extent, 1e-9);
    const bool closed = loop.crosses ? (loop.tailRatio <= o.lassoMaxTailRatio ||
                                        f.endGapRatio <= o.lassoMaxEndGapRatio)
                                     : loop.gapRatio <= o.lassoMaxGapRatio;
    const std::string closure =
        loop.crosses ? "crosses itself, tails " + num(loop.tailRatio, 2) +
                           " x loop diameter, ends " + num(f.endGapRatio, 2) + " x extent apart"
                     : "end-to-start gap " + num(loop.gapRatio, 2) + " x loop diameter";
    if (lassoTurning && f.extent <= px(o.lassoMaxExtent) && closed &&
        loop.solidity >= o.lassoMinSolidity) {
      LassoData d;
      d.polygon = loop.polygon;
      d.centre = centroid(d.polygon);
      d.radius = meanDistance(d.polygon, d.centre);
      Gesture g;
      g.kind = GestureKind::Lasso;
      g.data = std::move(d);
      g.features = f;
      g.reason = "lasso: closed (" + closure + "), turning " + num(f.turningDeg, 0) +
                 " deg, extent " + num(f.extent) + " px <= " + num(px(o.lassoMaxExtent)) +
                 ", solidity " + num(loop.solidity, 2);
      return g;
    }
    if (rollTurning && f.extent <= px(o.rollMaxExtent) && !closed &&
        absTurning * kDegPerRad <= o.rollMaxAbsTurningRatio * absT) {
      RollData d;
      d.centre = centroid(loop.polygon);
      d.radius = meanDistance(loop.polygon, d.centre);
      d.turningDeg = f.turningDeg;
      Gesture g;
      g.kind = f.turningDeg > 0.0 ? GestureKind::RollClockwise : GestureKind::RollCounterClockwise;
      g.data = d;
      g.features = f;
      g.reason = std::string(f.turningDeg > 0.0 ? "roll_clockwise" : "roll_counter_clockwise") +
                 ": open curl (" + closure + "), turning " + num(f.turningDeg, 0) +
                 " deg, extent " + num(f.extent) + " px <= " + num(px(o.rollMaxExtent));
      return g;
    }
  }

  // 4. Span and flick: short and straight, only right after a lasso.
  const bool straight = f.straightness >= o.straightMinRatio && deviation <= o.straightMaxDeviation;
  if (straight && context.afterLasso) {
    const bool flickSpeed = f.durationMs > 0.0 && f.durationMs <= o.flickMaxDurationMs &&
                            f.endSpeedRatio >= o.flickMinEndSpeedRatio;
    if (flickSpeed && chord >= px(o.flickMinLength) && chord <= px(o.flickMaxLength)) {
      FlickData d;
      d.start = raw.front();
      d.direction = (raw.back() - raw.front()) / chord;
      d.length = chord;
      d.durationMs = f.durationMs;
      Gesture g;
      g.kind = GestureKind::Flick;
      g.data = d;
      g.features = f;
      g.reason = "flick: straight (" + num(f.straightness, 2) + "), " + num(chord) + " px in " +
                 num(f.durationMs, 0) + " ms, ends in motion (end speed " +
                 num(f.endSpeedRatio, 2) + " x mean >= " + num(o.flickMinEndSpeedRatio, 2) + ")";
      return g;
    }
    if (!flickSpeed && chord >= px(o.spanMinLength) && chord <= px(o.spanMaxLength)) {
      Gesture g;
      g.kind = GestureKind::Span;
      g.data = SpanData{raw.front(), raw.back()};
      g.features = f;
      g.reason = "span: straight (" + num(f.straightness, 2) + "), " + num(chord) + " px in " +
                 num(f.durationMs, 0) + " ms, comes to rest (end speed " + num(f.endSpeedRatio, 2) +
                 " x mean)";
      return g;
    }
  }
  return none(std::string("none: design stroke (") + describe(f) +
                  (straight && !context.afterLasso ? "; straight, but not after a lasso" : "") +
                  ")",
              f);
}

}  // namespace skein::tools::gestures
