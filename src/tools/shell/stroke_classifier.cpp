#include "skein/tools/shell/stroke_classifier.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"
#include "skein/geometry/menger_curvature.h"
#include "skein/geometry/similarity_fit.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

namespace skein::tools::shell {
namespace {

using geometry::Polyline2;

constexpr double kDegree = std::numbers::pi / 180.0;

// A curve (contour run or feature curve) in the view: its in-front runs projected to pixels,
// with the world points they came from.
struct ViewCurve {
  bool feature = false;
  std::size_t index = 0;
  document::Id featureId;
  Polyline2 pixels;
  Polyline3 world;
  std::vector<double> arc;  // cumulative pixel arc length
  bool closed = false;
  Vec2 lo = Vec2::Zero();  // the pixels' bounding box: every point of the curve is inside
  Vec2 hi = Vec2::Zero();
};

// The pixel distance from p to the curve's bounding box (0 inside): no point of the curve is
// nearer.
double boxDistance(const ViewCurve& curve, const Vec2& p) {
  return (p - p.cwiseMax(curve.lo).cwiseMin(curve.hi)).norm();
}

// A point on a view curve: arc-length parameter and where it is (pixel and world).
struct CurvePoint {
  double s = 0.0;
  Vec2 pixel = Vec2::Zero();
};

// The view curves of the scene: every contour run and feature curve, cut where a point is not
// in front of the eye.
std::vector<ViewCurve> viewCurves(const ShellScene& scene) {
  std::vector<ViewCurve> out;
  const view::Camera& camera = scene.camera;
  const auto addCurve = [&out, &camera](Polyline3 points, bool feature, std::size_t index,
                                        const document::Id& id, bool loop) {
    if (loop && points.size() > 2 && points.front() != points.back()) {
      points.push_back(points.front());  // a closed document curve, closed as a polyline
    }
    const bool closed = points.size() > 3 && (points.front() - points.back()).norm() <= 1e-12;
    ViewCurve run{feature, index, id, {}, {}, {}, false};
    const auto flush = [&out, &run, closed](bool whole) {
      if (run.pixels.size() >= 2) {
        run.arc = geometry::cumulativeArcLength(run.pixels);
        run.closed = whole && closed;
        run.lo = run.hi = run.pixels.front();
        for (const Vec2& q : run.pixels) {
          run.lo = run.lo.cwiseMin(q);
          run.hi = run.hi.cwiseMax(q);
        }
        if (run.arc.back() > 0.0) {
          out.push_back(run);
        }
      }
      run.pixels.clear();
      run.world.clear();
    };
    bool whole = true;
    for (const Vec3& p : points) {
      if (!(camera.viewDepth(p) > 1e-9) || !p.allFinite()) {
        whole = false;
        flush(false);
        continue;
      }
      run.pixels.push_back(camera.project(p).head<2>());
      run.world.push_back(p);
    }
    flush(whole);
  };
  for (std::size_t i = 0; i < scene.contours.size(); ++i) {
    addCurve(scene.contours[i], false, i, document::Id{}, false);
  }
  for (std::size_t i = 0; i < scene.features.size(); ++i) {
    addCurve(scene.features[i].points, true, i, scene.features[i].id, scene.features[i].closed);
  }
  return out;
}

// The point of `curve` nearest p (pixels).
CurvePoint nearestOn(const ViewCurve& curve, const Vec2& p) {
  CurvePoint best;
  double bestD = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < curve.pixels.size(); ++i) {
    const Vec2 a = curve.pixels[i];
    const Vec2 d = curve.pixels[i + 1] - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + t * d;
    const double dist = (q - p).squaredNorm();
    if (dist < bestD) {
      bestD = dist;
      best.s = curve.arc[i] + t * (curve.arc[i + 1] - curve.arc[i]);
      best.pixel = q;
    }
  }
  return best;
}

// The world point at pixel arc length s of the curve (clamped), interpolated on its segment.
Vec3 worldAt(const ViewCurve& curve, double s) {
  const std::vector<double>& arc = curve.arc;
  if (!(s > arc.front())) {
    return curve.world.front();
  }
  if (!(s < arc.back())) {
    return curve.world.back();
  }
  const auto i =
      static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
  const double f = (s - arc[i - 1]) / (arc[i] - arc[i - 1]);
  return (1.0 - f) * curve.world[i - 1] + f * curve.world[i];
}

// The segment of the curve from arc length a to b, in that direction; with `wrap` (closed
// curves only) the other way round the loop, through the curve's first (= last) point. Pixel and
// world points.
std::pair<Polyline2, Polyline3> segmentOf(const ViewCurve& curve, double a, double b, bool wrap) {
  Polyline2 pixels;
  Polyline3 world;
  const auto pushVertex = [&](std::size_t i) {
    if (pixels.empty() || (pixels.back() - curve.pixels[i]).norm() > 1e-12) {
      pixels.push_back(curve.pixels[i]);
      world.push_back(curve.world[i]);
    }
  };
  const auto pushAt = [&](double s) {
    const Vec2 q = geometry::pointAtArcLength(curve.pixels, curve.arc, s);
    if (pixels.empty() || (pixels.back() - q).norm() > 1e-12) {
      pixels.push_back(q);
      world.push_back(worldAt(curve, s));
    }
  };
  const std::size_t n = curve.arc.size();
  pushAt(a);
  if (!wrap) {
    if (a <= b) {
      for (std::size_t i = 0; i < n; ++i) {
        if (curve.arc[i] > a && curve.arc[i] < b) {
          pushVertex(i);
        }
      }
    } else {
      for (std::size_t i = n; i-- > 0;) {
        if (curve.arc[i] < a && curve.arc[i] > b) {
          pushVertex(i);
        }
      }
    }
  } else if (a < b) {  // down to the start, then down from the end to b
    for (std::size_t i = n; i-- > 0;) {
      if (curve.arc[i] < a) {
        pushVertex(i);
      }
    }
    for (std::size_t i = n; i-- > 0;) {
      if (curve.arc[i] > b) {
        pushVertex(i);
      }
    }
  } else {  // up to the end, then up from the start to b
    for (std::size_t i = 0; i < n; ++i) {
      if (curve.arc[i] > a) {
        pushVertex(i);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (curve.arc[i] < b) {
        pushVertex(i);
      }
    }
  }
  pushAt(b);
  return {pixels, world};
}

// The classifier's state for one stroke.
class Classifier {
 public:
  Classifier(const Polyline2& pixels, const ShellScene& scene, const ClassifierOptions& options)
      : pixels_(pixels), scene_(scene), options_(options) {}

  Classification run();

 private:
  struct Part {
    std::size_t first = 0;
    std::size_t last = 0;
    CurveType type = CurveType::ShellProjection;
    std::optional<ContourMatch> match;
    double meanCurvature = 0.0;
  };

  Part classifyPart(std::size_t first, std::size_t last, bool whole) const;
  std::optional<ContourMatch> matchPart(const Polyline2& stroke, bool whole) const;
  std::optional<ContourMatch> matchCurve(const ViewCurve& curve, const Polyline2& stroke,
                                         const Polyline2& strokeSamples, double strokeLength,
                                         double delta) const;
  bool normalAligned(std::size_t end, const Polyline2& part, bool atStart) const;
  std::vector<std::size_t> cuts() const;
  double refineCorner(double s, double step) const;
  std::size_t indexAt(double s) const;

  const Polyline2& pixels_;
  const ShellScene& scene_;
  const ClassifierOptions& options_;
  std::vector<ViewCurve> curves_;
  std::vector<double> arc_;
  Classification out_;
};

std::size_t Classifier::indexAt(double s) const {
  const auto it = std::lower_bound(arc_.begin(), arc_.end(), s);
  if (it == arc_.end()) {
    return arc_.size() - 1;
  }
  const auto i = static_cast<std::size_t>(it - arc_.begin());
  if (i > 0 && s - arc_[i - 1] < arc_[i] - s) {
    return i - 1;
  }
  return i;
}

std::optional<ContourMatch> Classifier::matchCurve(const ViewCurve& curve, const Polyline2& stroke,
                                                   const Polyline2& strokeSamples,
                                                   double strokeLength, double delta) const {
  const CurvePoint a = nearestOn(curve, stroke.front());
  const CurvePoint b = nearestOn(curve, stroke.back());
  const double w = scene_.camera.width;
  const Vec2 strokeMid = strokeSamples[strokeSamples.size() / 2];
  std::optional<ContourMatch> best;
  for (const bool wrap : {false, true}) {
    if (wrap && !curve.closed) {
      continue;
    }
    auto [segPixels, segWorld] = segmentOf(curve, a.s, b.s, wrap);
    const std::vector<double> segArc = geometry::cumulativeArcLength(segPixels);
    if (!(segArc.back() > 1e-6 * strokeLength)) {
      continue;
    }
    const Polyline2 segSamples = geometry::equispacedSamples(segPixels, strokeSamples.size());
    const double mid = (segSamples[segSamples.size() / 2] - strokeMid).norm();
    if (!(mid < delta) || (best && mid >= best->midpointDistance)) {
      continue;
    }
    const geometry::SimilarityFit fit = geometry::fitSimilarity(strokeSamples, segSamples);
    const double rotation = std::abs(fit.transform.angle);
    const double scale = fit.transform.scale;
    if (rotation > options_.maxMatchRotationDegrees * kDegree || scale > options_.maxMatchScale ||
        scale * options_.maxMatchScale < 1.0) {
      continue;
    }
    if (fit.meanResidual > options_.averageFraction * w) {
      continue;
    }
    ContourMatch m;
    m.feature = curve.feature;
    m.index = curve.index;
    m.featureId = curve.featureId;
    m.segment = std::move(segWorld);
    m.midpointDistance = mid;
    m.meanDistance = fit.meanResidual;
    best = std::move(m);
  }
  return best;
}

std::optional<ContourMatch> Classifier::matchPart(const Polyline2& stroke, bool whole) const {
  const std::vector<double> arc = geometry::cumulativeArcLength(stroke);
  const double length = arc.back();
  const double minLength =
      (whole ? options_.minMatchFraction : options_.minPartMatchFraction) * scene_.camera.width;
  if (!(length > 0.0) || length < minLength) {
    return std::nullopt;
  }
  const auto wanted = static_cast<std::size_t>(std::lround(length * options_.matchSamplesPerPixel));
  const std::size_t count = std::clamp(wanted, std::max<std::size_t>(options_.minMatchSamples, 3),
                                       std::max<std::size_t>(options_.maxMatchSamples, 3));
  const Polyline2 samples = geometry::equispacedSamples(stroke, count);
  const double delta = options_.midpointFraction * scene_.camera.width;
  const Vec2 strokeMid = samples[samples.size() / 2];
  // The samples' RMS distance from their centroid. The fit's scale (|sum conj(p) q| / sum |p|^2,
  // centred) is at most rms(q) / rms(p) (Cauchy-Schwarz), and rms(q) is at most the diagonal of
  // the box holding every q: a curve whose box is that small gets a scale below 1 / maxMatchScale.
  Vec2 centroid = Vec2::Zero();
  for (const Vec2& q : samples) {
    centroid += q;
  }
  centroid /= static_cast<double>(samples.size());
  double spread = 0.0;
  for (const Vec2& q : samples) {
    spread += (q - centroid).squaredNorm();
  }
  const double strokeRms = std::sqrt(spread / static_cast<double>(samples.size()));
  std::optional<ContourMatch> best;
  for (const ViewCurve& curve : curves_) {
    // A match needs the middle of the curve's segment within delta of the stroke's middle
    // (matchCurve); the segment lies on the curve, inside its box. And it needs a scale of at
    // least 1 / maxMatchScale (with a margin for rounding).
    if (!(boxDistance(curve, strokeMid) < delta) ||
        (curve.hi - curve.lo).norm() * options_.maxMatchScale < strokeRms * (1.0 - 1e-9)) {
      continue;
    }
    auto m = matchCurve(curve, stroke, samples, length, delta);
    if (m && (!best || m->midpointDistance < best->midpointDistance)) {
      best = std::move(m);
    }
  }
  return best;
}

bool Classifier::normalAligned(std::size_t end, const Polyline2& part, bool atStart) const {
  const StrokeSample& sample = out_.samples[end];
  if (!sample.hit) {
    return false;
  }
  const scene::Hit& hit = *sample.hit;
  // The side of the surface the eye sees.
  const Vec3 normal = hit.frontFacing ? hit.normal : Vec3(-hit.normal);
  const view::Camera& camera = scene_.camera;
  const double depth = camera.viewDepth(hit.point);
  const double step = camera.pixelSizeAt(depth);  // one pixel, world units
  const Vec3 p0 = camera.project(hit.point);
  const Vec3 p1 = camera.project(hit.point + step * normal);
  const Vec2 n2 = (p1 - p0).head<2>();
  if (!(n2.norm() >= options_.minProjectedNormal)) {
    return false;
  }
  // The stroke tangent at this end, pointing into the stroke.
  const std::vector<double> arc = geometry::cumulativeArcLength(part);
  const double reach = std::min(options_.tangentPixels, 0.5 * arc.back());
  Vec2 t = Vec2::Zero();
  if (atStart) {
    t = geometry::pointAtArcLength(part, arc, reach) - part.front();
  } else {
    t = geometry::pointAtArcLength(part, arc, arc.back() - reach) - part.back();
  }
  if (!(t.norm() > 0.0)) {
    return false;
  }
  return t.normalized().dot(n2.normalized()) >= options_.normalAlignment;
}

Classifier::Part Classifier::classifyPart(std::size_t first, std::size_t last, bool whole) const {
  Part part;
  part.first = first;
  part.last = last;
  const Polyline2 stroke(pixels_.begin() + static_cast<std::ptrdiff_t>(first),
                         pixels_.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  const std::vector<double> arc = geometry::cumulativeArcLength(stroke);
  // Straightness, measured on the part resampled every curvatureSpacing px.
  const double spacing = std::max(options_.curvatureSpacing, 1e-6);
  const auto count = static_cast<std::size_t>(std::lround(arc.back() / spacing)) + 1;
  if (count >= 3) {
    part.meanCurvature = geometry::meanMengerCurvature(geometry::equispacedSamples(stroke, count));
  }
  const auto straightType = [&part, this] {
    return part.meanCurvature < options_.straightness ? CurveType::TangentPlane
                                                      : CurveType::ShellProjection;
  };
  // 1. Shape matching.
  if (auto m = matchPart(stroke, whole)) {
    part.type = CurveType::ShellContour;
    part.match = std::move(m);
    return part;
  }
  // 2. On / off.
  bool anyOn = false;
  for (std::size_t i = first; i <= last; ++i) {
    anyOn = anyOn || out_.samples[i].on;
  }
  if (!anyOn) {
    part.type = CurveType::ShellContour;
    return part;
  }
  const bool startOn = out_.samples[first].on;
  const bool endOn = out_.samples[last].on;
  if (startOn || endOn) {
    const bool aligned = (!startOn || normalAligned(first, stroke, true)) &&
                         (!endOn || normalAligned(last, stroke, false));
    if (aligned) {
      part.type = CurveType::NormalPlane;
      return part;
    }
  }
  // 3. Straightness.
  part.type = straightType();
  return part;
}

// The arc length, within `step` of s, of the input sample where the stroke turns most (the
// angle between the chords to the points `step` before and after it).
double Classifier::refineCorner(double s, double step) const {
  double best = s;
  double bestTurn = -1.0;
  for (std::size_t i = 0; i < pixels_.size(); ++i) {
    if (std::abs(arc_[i] - s) > step) {
      continue;
    }
    const Vec2 before = pixels_[i] - geometry::pointAtArcLength(pixels_, arc_, arc_[i] - step);
    const Vec2 after = geometry::pointAtArcLength(pixels_, arc_, arc_[i] + step) - pixels_[i];
    if (!(before.norm() > 0.0) || !(after.norm() > 0.0)) {
      continue;
    }
    const double turn =
        std::abs(std::atan2(before.x() * after.y() - before.y() * after.x(), before.dot(after)));
    if (turn > bestTurn) {
      bestTurn = turn;
      best = arc_[i];
    }
  }
  return best;
}

std::vector<std::size_t> Classifier::cuts() const {
  const double length = arc_.back();
  const double spacing = std::max(options_.curvatureSpacing, 1e-6);
  const auto count = static_cast<std::size_t>(std::lround(length / spacing)) + 1;
  if (count < 5) {
    return {};
  }
  const Polyline2 samples = geometry::equispacedSamples(pixels_, count);
  const double step = length / static_cast<double>(count - 1);
  // Signed turning angle at each resampled vertex (radians).
  std::vector<double> turn(count, 0.0);
  for (std::size_t k = 1; k + 1 < count; ++k) {
    const Vec2 u = samples[k] - samples[k - 1];
    const Vec2 v = samples[k + 1] - samples[k];
    turn[k] = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  }
  std::vector<double> cutArc;
  // Points of high curvature: local maxima of the turning within the window.
  const auto half = static_cast<std::size_t>(std::max(1.0, 0.5 * options_.cornerWindow / step));
  std::vector<double> windowed(count, 0.0);
  for (std::size_t k = 1; k + 1 < count; ++k) {
    const std::size_t lo = k > half ? k - half : 1;
    const std::size_t hi = std::min(count - 2, k + half);
    double sum = 0.0;
    for (std::size_t j = lo; j <= hi; ++j) {
      sum += turn[j];
    }
    windowed[k] = std::abs(sum);
  }
  for (std::size_t k = 1; k + 1 < count; ++k) {
    if (windowed[k] < options_.cornerDegrees * kDegree) {
      continue;
    }
    const std::size_t lo = k > half ? k - half : 1;
    const std::size_t hi = std::min(count - 2, k + half);
    bool isMax = true;
    for (std::size_t j = lo; j <= hi && isMax; ++j) {
      // Ties go to the first vertex of a plateau.
      isMax = windowed[j] < windowed[k] || (windowed[j] == windowed[k] && j >= k);
    }
    if (isMax) {
      cutArc.push_back(refineCorner(static_cast<double>(k) * step, step));
    }
  }
  // Inflections: between consecutive arcs of opposite turning that each turn by at least
  // inflectionDegrees (smaller arcs between them are noise).
  struct Arc {
    std::size_t first;
    std::size_t last;
    double total;
  };
  std::vector<Arc> arcs;
  for (std::size_t k = 1; k + 1 < count; ++k) {
    if (turn[k] == 0.0) {
      continue;
    }
    if (!arcs.empty() && (arcs.back().total > 0.0) == (turn[k] > 0.0)) {
      arcs.back().last = k;
      arcs.back().total += turn[k];
    } else {
      arcs.push_back(Arc{k, k, turn[k]});
    }
  }
  std::vector<Arc> significant;
  for (const Arc& a : arcs) {
    if (std::abs(a.total) >= options_.inflectionDegrees * kDegree) {
      if (!significant.empty() && (significant.back().total > 0.0) == (a.total > 0.0)) {
        significant.back().last = a.last;
        significant.back().total += a.total;
      } else {
        significant.push_back(a);
      }
    }
  }
  for (std::size_t i = 1; i < significant.size(); ++i) {
    const double s =
        0.5 * static_cast<double>(significant[i - 1].last + significant[i].first) * step;
    cutArc.push_back(s);
  }
  std::sort(cutArc.begin(), cutArc.end());
  std::vector<std::size_t> out;
  for (const double s : cutArc) {
    const std::size_t i = indexAt(s);
    if (i > 0 && i + 1 < pixels_.size() && (out.empty() || out.back() < i)) {
      out.push_back(i);
    }
  }
  return out;
}

Classification Classifier::run() {
  const view::Camera& camera = scene_.camera;
  out_.samples.resize(pixels_.size());
  for (std::size_t i = 0; i < pixels_.size(); ++i) {
    const geometry::Ray ray = camera.rayThroughPixel(pixels_[i]);
    if (auto hit = scene_.base->firstHit(ray)) {
      out_.samples[i].on = true;
      out_.samples[i].hit = scene_.base->refine(ray, *hit);
    }
  }
  arc_ = geometry::cumulativeArcLength(pixels_);
  curves_ = viewCurves(scene_);

  std::vector<Part> parts;
  const Part whole = classifyPart(0, pixels_.size() - 1, true);
  if (whole.match) {
    parts.push_back(whole);  // shape matching comes first, for the stroke as a whole
  } else {
    std::size_t start = 0;
    out_.cuts = cuts();
    for (const std::size_t cut : out_.cuts) {
      parts.push_back(classifyPart(start, cut, false));
      start = cut;
    }
    parts.push_back(classifyPart(start, pixels_.size() - 1, false));
  }
  // Join parts that are too short or of the same reading as a neighbour; every join
  // re-classifies the union, and the number of parts falls each time, so this ends.
  const double minLength = options_.minPieceFraction * arc_.back();
  const auto surfaceLike = [](CurveType t) {
    return t == CurveType::ShellProjection || t == CurveType::TangentPlane;
  };
  const auto allOff = [this](const Part& p) {
    for (std::size_t i = p.first; i <= p.last; ++i) {
      if (out_.samples[i].on) {
        return false;
      }
    }
    return true;
  };
  const auto sameReading = [&surfaceLike, &allOff](const Part& a, const Part& b) {
    if (surfaceLike(a.type) && surfaceLike(b.type)) {
      return true;
    }
    // A normal plane curve leaves the surface: its continuation in the air is part of it.
    const auto offTail = [&allOff](const Part& normal, const Part& other) {
      return normal.type == CurveType::NormalPlane && other.type == CurveType::ShellContour &&
             !other.match && allOff(other);
    };
    if (offTail(a, b) || offTail(b, a)) {
      return true;
    }
    if (a.type != b.type || a.match.has_value() != b.match.has_value()) {
      return false;
    }
    return !a.match || (a.match->feature == b.match->feature && a.match->index == b.match->index);
  };
  bool changed = true;
  while (changed && parts.size() > 1) {
    changed = false;
    std::size_t join = parts.size();  // join parts[join] and parts[join + 1]
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (sameReading(parts[i], parts[i + 1])) {
        join = i;
        break;
      }
    }
    if (join == parts.size()) {
      // The shortest part under the minimum joins its shorter neighbour.
      double shortest = minLength;
      for (std::size_t i = 0; i < parts.size(); ++i) {
        const double len = arc_[parts[i].last] - arc_[parts[i].first];
        if (len < shortest) {
          shortest = len;
          if (i == 0) {
            join = 0;
          } else if (i + 1 == parts.size()) {
            join = i - 1;
          } else {
            const double before = arc_[parts[i - 1].last] - arc_[parts[i - 1].first];
            const double after = arc_[parts[i + 1].last] - arc_[parts[i + 1].first];
            join = before <= after ? i - 1 : i;
          }
        }
      }
    }
    if (join < parts.size()) {
      const bool all = join == 0 && parts.size() == 2;
      const Part merged = classifyPart(parts[join].first, parts[join + 1].last, all);
      parts[join] = merged;
      parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(join) + 1);
      changed = true;
    }
  }
  for (Part& p : parts) {
    StrokePiece piece;
    piece.first = p.first;
    piece.last = p.last;
    piece.type = p.type;
    piece.match = std::move(p.match);
    piece.startOn = out_.samples[p.first].on;
    piece.endOn = out_.samples[p.last].on;
    piece.meanCurvature = p.meanCurvature;
    out_.pieces.push_back(std::move(piece));
  }
  return std::move(out_);
}

}  // namespace

Classification classifyStroke(const Polyline2& pixels, const ShellScene& scene,
                              const ClassifierOptions& options) {
  if (scene.base == nullptr) {
    throw InputError(
        "classify stroke: expected a shell scene with base geometry (a ray scene), "
        "found none");
  }
  scene.camera.validate();
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    if (!pixels[i].allFinite()) {
      throw InputError("classify stroke: stroke point " + std::to_string(i) +
                       " is not finite (expected pixel coordinates)");
    }
  }
  bool distinct = false;
  for (std::size_t i = 1; i < pixels.size() && !distinct; ++i) {
    distinct = (pixels[i] - pixels[0]).norm() > 1e-9;
  }
  if (!distinct) {
    throw InputError("classify stroke: expected a stroke of at least two distinct points, found " +
                     std::to_string(pixels.size()) + " sample(s) at one position");
  }
  if (!(options.curvatureSpacing > 0.0) || !(options.maxMatchScale >= 1.0) ||
      !(options.midpointFraction > 0.0) || !(options.averageFraction > 0.0)) {
    throw InputError(
        "classify stroke: expected positive thresholds (curvatureSpacing, "
        "midpointFraction, averageFraction) and maxMatchScale >= 1");
  }
  Classifier classifier(pixels, scene, options);
  return classifier.run();
}

}  // namespace skein::tools::shell
