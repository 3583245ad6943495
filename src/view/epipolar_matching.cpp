#include "epipolar_matching.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"
#include "skein/geometry/ray_triangulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skein::view::detail {

Vec2 ArcStroke::at(double s) const {
  return geometry::pointAtArcLength(*points, arc, s);
}

Vec2 ArcStroke::tangent(double s, double window) const {
  const Vec2 chord = at(s + window) - at(s - window);
  const double n = chord.norm();
  return n > 1e-12 ? Vec2(chord / n) : Vec2(Vec2::Zero());
}

ArcStroke arcStroke(const geometry::Polyline2& stroke, const std::string& what) {
  if (stroke.size() < 2) {
    throw InputError(what + ": expected at least 2 samples, found " +
                     std::to_string(stroke.size()));
  }
  ArcStroke out;
  out.points = &stroke;
  out.arc.reserve(stroke.size());
  out.arc.push_back(0.0);
  for (std::size_t i = 0; i < stroke.size(); ++i) {
    if (!allFinite(stroke[i])) {
      throw InputError(what + " sample " + std::to_string(i) +
                       ": expected finite pixel coordinates, found NaN or infinity");
    }
    if (i > 0) {
      out.arc.push_back(out.arc.back() + (stroke[i] - stroke[i - 1]).norm());
    }
  }
  if (!(out.length() > 1e-9)) {
    throw InputError(what + ": expected a stroke with some length, found all samples at one pixel");
  }
  return out;
}

namespace {

struct Candidate {
  Vec2 pixel;
  double arc;
};

}  // namespace

std::vector<LineMatch> matchLines(const std::vector<Vec3>& lines, const ArcStroke& target,
                                  double tangentWindowPx) {
  const geometry::Polyline2& t = *target.points;
  const std::size_t n = t.size();
  std::vector<std::vector<Candidate>> candidates(lines.size());
  std::vector<double> sd(n);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const Vec3& l = lines[k];
    for (std::size_t i = 0; i < n; ++i) {
      sd[i] = l.x() * t[i].x() + l.y() * t[i].y() + l.z();
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      // Zero counts as positive: a line through a vertex crosses once.
      if ((sd[i] >= 0.0) == (sd[i + 1] >= 0.0)) {
        continue;
      }
      const double u = sd[i] / (sd[i] - sd[i + 1]);
      candidates[k].push_back(
          {t[i] + u * (t[i + 1] - t[i]), target.arc[i] + u * (target.arc[i + 1] - target.arc[i])});
    }
  }
  // The longest chain of (line, crossing) pairs whose target arc length strictly increases
  // (or decreases) with the line index: the two strokes trace one curve in order, so a fold of
  // one stroke across the epipolar lines matches the other's fold (they share epipolar planes).
  struct Node {
    std::size_t line;
    std::size_t candidate;
    double key;
  };
  const auto longestChain = [&](double sign) {
    std::vector<Node> nodes;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const std::size_t first = nodes.size();
      for (std::size_t j = 0; j < candidates[k].size(); ++j) {
        nodes.push_back({k, j, sign * candidates[k][j].arc});
      }
      // Within one line, decreasing keys: two crossings of one line never chain.
      std::sort(nodes.begin() + static_cast<std::ptrdiff_t>(first), nodes.end(),
                [](const Node& x, const Node& y) { return x.key > y.key; });
    }
    std::vector<std::size_t> tails;  // tails[len - 1]: node ending the best chain of length len
    std::vector<std::ptrdiff_t> previous(nodes.size(), -1);
    for (std::size_t q = 0; q < nodes.size(); ++q) {
      const auto it =
          std::lower_bound(tails.begin(), tails.end(), nodes[q].key,
                           [&](std::size_t tail, double key) { return nodes[tail].key < key; });
      const auto len = static_cast<std::size_t>(it - tails.begin());
      if (len > 0) {
        previous[q] = static_cast<std::ptrdiff_t>(tails[len - 1]);
      }
      if (it == tails.end()) {
        tails.push_back(q);
      } else {
        *it = q;
      }
    }
    std::vector<Node> chain;
    if (!tails.empty()) {
      for (auto q = static_cast<std::ptrdiff_t>(tails.back()); q >= 0;
           q = previous[static_cast<std::size_t>(q)]) {
        chain.push_back(nodes[static_cast<std::size_t>(q)]);
      }
    }
    std::reverse(chain.begin(), chain.end());
    return chain;
  };
  const std::vector<Node> forward = longestChain(1.0);
  const std::vector<Node> backward = longestChain(-1.0);
  // The strokes are taken as drawn the same way unless the backward chain is clearly longer:
  // without folds across the epipolar lines only one direction has a long chain; with folds and
  // different extents both may, and the drawing direction is the better guess.
  const bool useBackward =
      static_cast<double>(backward.size()) > 1.25 * static_cast<double>(forward.size());
  const std::vector<Node>& chain = useBackward ? backward : forward;

  std::vector<LineMatch> out(lines.size());
  for (const Node& node : chain) {
    LineMatch& m = out[node.line];
    const Candidate& c = candidates[node.line][node.candidate];
    m.found = true;
    m.pixel = c.pixel;
    m.arc = c.arc;
    const Vec2 lineDir(lines[node.line].y(), -lines[node.line].x());
    const Vec2 tan = target.tangent(m.arc, tangentWindowPx);
    m.sinTarget = std::abs(tan.x() * lineDir.y() - tan.y() * lineDir.x());
  }
  if (!chain.empty()) {
    for (std::size_t k = chain.front().line; k < chain.back().line; ++k) {
      out[k].inside = !out[k].found;
    }
  }
  return out;
}

geometry::Polyline2 smoothStroke(const geometry::Polyline2& stroke, double sigmaPx) {
  if (!(sigmaPx > 0.0) || stroke.size() < 3) {
    return stroke;
  }
  const std::vector<double> arc = geometry::cumulativeArcLength(stroke);
  geometry::Polyline2 out(stroke.size());
  std::size_t lo = 0;
  for (std::size_t i = 0; i < stroke.size(); ++i) {
    const double radius = std::min({3.0 * sigmaPx, arc[i], arc.back() - arc[i]});
    while (arc[lo] < arc[i] - radius) {
      ++lo;
    }
    Vec2 sum = Vec2::Zero();
    double weights = 0;
    for (std::size_t j = lo; j < stroke.size() && arc[j] <= arc[i] + radius; ++j) {
      const double d = (arc[j] - arc[i]) / sigmaPx;
      const double w = std::exp(-0.5 * d * d);
      sum += w * stroke[j];
      weights += w;
    }
    out[i] = sum / weights;
  }
  return out;
}

double conditioningWeight(double sinTangent, double sinRays, const EpipolarOptions& options) {
  const auto ramp = [](double sine, double degrees) {
    const double full = std::sin(degrees * std::numbers::pi / 180.0);
    const double none = std::sin(0.2 * degrees * std::numbers::pi / 180.0);
    if (sine >= full) {
      return 1.0;
    }
    if (sine <= none) {
      return 0.0;
    }
    const double r = sine / full;
    return r * r;
  };
  return ramp(sinTangent, options.minTangentAngleDeg) * ramp(sinRays, options.minRayAngleDeg);
}

void triangulate(const geometry::Ray& query, const geometry::Ray& partner, double sinTangent,
                 const EpipolarOptions& options, DepthCandidate& c) {
  const auto closest = geometry::closestPoints(query, partner);
  if (!closest || !(closest->ta > 0.0) || !(closest->tb > 0.0)) {
    return;  // behind a camera: weight 0
  }
  c.depth = closest->ta;
  c.weight = conditioningWeight(sinTangent, closest->sinAngle, options);
}

void resolveDepths(const std::vector<DepthCandidate>& candidates,
                   const std::vector<double>& queryArc, double sigmaPx,
                   std::vector<SampleFate>& fates, std::vector<double>& depth) {
  const std::size_t n = candidates.size();
  fates.assign(n, SampleFate::Unmatched);
  depth.assign(n, 0.0);
  std::vector<bool> supported(n, false);
  std::size_t lo = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const DepthCandidate& c = candidates[i];
    if (!c.found && !c.inside) {
      continue;
    }
    fates[i] = SampleFate::Interpolated;
    if (!c.found || !(c.weight > 0.0)) {
      continue;
    }
    if (!(sigmaPx > 0.0)) {
      depth[i] = c.depth;
    } else {
      const double radius = 3.0 * sigmaPx;
      while (queryArc[lo] < queryArc[i] - radius) {
        ++lo;
      }
      // Local linear regression: no bias on a depth slope, at the ends or where weights vary.
      double s0 = 0;
      double s1 = 0;
      double s2 = 0;
      double t0 = 0;
      double t1 = 0;
      for (std::size_t j = lo; j < n && queryArc[j] <= queryArc[i] + radius; ++j) {
        const DepthCandidate& o = candidates[j];
        if (!o.found || !(o.weight > 0.0)) {
          continue;
        }
        const double x = queryArc[j] - queryArc[i];
        const double d = x / sigmaPx;
        const double w = o.weight * std::exp(-0.5 * d * d);
        s0 += w;
        s1 += w * x;
        s2 += w * x * x;
        t0 += w * o.depth;
        t1 += w * x * o.depth;
      }
      const double det = s0 * s2 - s1 * s1;
      // s0 > 0: sample i itself counts.
      depth[i] = det > 1e-9 * s0 * s2 ? (s2 * t0 - s1 * t1) / det : t0 / s0;
    }
    supported[i] = true;
    if (c.weight >= 1.0) {
      fates[i] = SampleFate::Matched;
    }
  }
  // Unsupported runs: linear between supported neighbours, dropped at the ends.
  std::size_t i = 0;
  while (i < n) {
    if (fates[i] != SampleFate::Interpolated || supported[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && fates[j] == SampleFate::Interpolated && !supported[j]) {
      ++j;
    }
    const bool before = i > 0 && supported[i - 1];
    const bool after = j < n && supported[j];
    for (std::size_t k = i; k < j; ++k) {
      if (before && after) {
        const double a0 = queryArc[i - 1];
        const double a1 = queryArc[j];
        const double u = a1 > a0 ? (queryArc[k] - a0) / (a1 - a0) : 0.5;
        depth[k] = depth[i - 1] + u * (depth[j] - depth[i - 1]);
      } else {
        fates[k] = SampleFate::Dropped;
      }
    }
    i = j;
  }
}

ReconstructionStats countFates(const std::vector<SampleFate>& fates) {
  ReconstructionStats s;
  for (const SampleFate f : fates) {
    switch (f) {
      case SampleFate::Matched:
        ++s.matched;
        break;
      case SampleFate::Interpolated:
        ++s.interpolated;
        break;
      case SampleFate::Unmatched:
        ++s.unmatched;
        break;
      case SampleFate::Dropped:
        ++s.dropped;
        break;
    }
  }
  return s;
}

std::string tooFewMessage(const std::string& method, const ReconstructionStats& stats, int samples,
                          int required) {
  return method + ": expected at least " + std::to_string(required) +
         " reconstructed samples, found " + std::to_string(stats.matched + stats.interpolated) +
         " of " + std::to_string(samples) + " (" + std::to_string(stats.unmatched) +
         " without a partner on their epipolar line, " + std::to_string(stats.dropped) +
         " ill-conditioned or behind the camera)";
}

}  // namespace skein::view::detail
