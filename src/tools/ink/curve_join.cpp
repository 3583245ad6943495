#include "skein/tools/ink/curve_join.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace skein::tools::ink {
namespace {

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

double angleBetween(const Vec2& a, const Vec2& b) {
  const double n = a.norm() * b.norm();
  if (!(n > 0.0)) {
    return std::numbers::pi;
  }
  return std::acos(std::clamp(a.dot(b) / n, -1.0, 1.0));
}

// A pixel polyline with arc lengths, and optionally a parameter at each vertex.
struct ArcLine {
  std::vector<Vec2> points;
  std::vector<double> arc;
  std::vector<double> parameters;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = Vec2::Constant(-std::numeric_limits<double>::infinity());

  // Points with parameters `t` (none: all 0); a point that is not finite, or parameters that do not
  // match the points, leave the line empty.
  ArcLine(const std::vector<Vec2>& p, const std::vector<double>& t) {
    if ((!t.empty() && t.size() != p.size()) ||
        !std::ranges::all_of(p, [](const Vec2& q) { return q.allFinite(); })) {
      return;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!points.empty() && !((p[i] - points.back()).norm() > 0.0)) {
        continue;
      }
      arc.push_back(points.empty() ? 0.0 : arc.back() + (p[i] - points.back()).norm());
      points.push_back(p[i]);
      parameters.push_back(t.empty() ? 0.0 : t[i]);
      lo = lo.cwiseMin(p[i]);
      hi = hi.cwiseMax(p[i]);
    }
  }
  double length() const { return arc.empty() ? 0.0 : arc.back(); }

  Vec2 at(double s) const {
    if (!(s > 0.0)) {
      return points.front();
    }
    if (!(s < length())) {
      return points.back();
    }
    const auto i =
        static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
    const double f = (s - arc[i - 1]) / (arc[i] - arc[i - 1]);
    return (1.0 - f) * points[i - 1] + f * points[i];
  }

  // The closest point to p: distance, arc length and parameter there.
  struct Near {
    double distance = std::numeric_limits<double>::infinity();
    double arc = 0.0;
    double parameter = 0.0;
  };
  Near nearest(const Vec2& p) const {
    Near best;
    if (points.size() == 1) {
      return {(p - points[0]).norm(), 0.0, parameters[0]};
    }
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Vec2 ab = points[i + 1] - points[i];
      const double f = std::clamp((p - points[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double d = (p - points[i] - f * ab).norm();
      if (d < best.distance) {
        best = {d, arc[i] + f * (arc[i + 1] - arc[i]),
                parameters[i] + f * (parameters[i + 1] - parameters[i])};
      }
    }
    return best;
  }
};

// The stroke resampled every probeSpacing px, with the arc length of each probe.
struct Probes {
  std::vector<Vec2> points;
  std::vector<double> s;
  double length = 0.0;
};

Probes probesOf(const ArcLine& stroke, double spacing) {
  Probes p;
  p.length = stroke.length();
  const int n = std::max(2, static_cast<int>(std::ceil(p.length / spacing)) + 1);
  for (int k = 0; k < n; ++k) {
    const double s = p.length * k / (n - 1);
    p.points.push_back(stroke.at(s));
    p.s.push_back(s);
  }
  return p;
}

// The probes' closest points on one curve.
struct Seen {
  const ArcLine* curve = nullptr;
  std::vector<ArcLine::Near> near;
};

enum class EndKind { Invalid, Free, Attached };

// How one end of the stroke meets a curve: along it from a junction (Attached), from past one of
// its ends (Free), or not (Invalid). `inward` is +1 when moving from this end into the stroke
// moves the curve's way.
struct EndInfo {
  EndKind kind = EndKind::Invalid;
  double parameter = 0.0;
  double arc = 0.0;  // the curve's arc length at the first probe on it
  int inward = 0;
  int firstOn = 0;  // probes from this end before the first on the curve
  double distanceSum = 0.0;
  int distanceCount = 0;
};

EndInfo endInfo(const Probes& pr, const Seen& seen, bool fromEnd, const JoinOptions& o) {
  EndInfo e;
  const int n = static_cast<int>(pr.points.size());
  const auto at = [n, fromEnd](int i) { return static_cast<std::size_t>(fromEnd ? n - 1 - i : i); };
  const auto sAt = [&pr, &at, fromEnd](int i) {
    return fromEnd ? pr.length - pr.s[at(i)] : pr.s[at(i)];
  };
  const double length = seen.curve->length();
  const auto on = [&seen, &o, &at](int i) { return seen.near[at(i)].distance <= o.nearDistance; };
  // The first probe on the curve, and the first on it away from its ends (the probes in between
  // come over an end of the curve).
  int k1 = 0;
  while (k1 < n && !on(k1)) {
    ++k1;
  }
  int k2 = k1;
  while (k2 < n && on(k2)) {
    const double arc = seen.near[at(k2)].arc;
    if (arc > o.endSnap && arc < length - o.endSnap) {
      break;
    }
    ++k2;
  }
  if (k2 >= n || !on(k2)) {
    return e;
  }
  // The run along the curve from there.
  int kr = k2;
  while (kr + 1 < n && sAt(kr + 1) - sAt(k2) <= o.runLength) {
    ++kr;
    if (!on(kr)) {
      return e;  // leaves the curve within the run
    }
    e.distanceSum += seen.near[at(kr)].distance;
    ++e.distanceCount;
  }
  const double run = sAt(kr) - sAt(k2);
  const ArcLine::Near& first = seen.near[at(k2)];
  const double along = seen.near[at(kr)].arc - first.arc;
  if (run < 0.5 * o.runLength || std::abs(along) < 0.5 * run) {
    return e;  // too short, or across the curve rather than along it
  }
  const Vec2 strokeChord = pr.points[at(kr)] - pr.points[at(k2)];
  const Vec2 curveChord = seen.curve->at(seen.near[at(kr)].arc) - seen.curve->at(first.arc);
  if (angleBetween(strokeChord, curveChord) > radians(o.junctionAngle)) {
    return e;
  }
  e.inward = along > 0.0 ? 1 : -1;
  e.distanceSum += first.distance;
  ++e.distanceCount;
  if (k2 == 0) {
    e.kind = EndKind::Attached;  // the stroke's end is on the curve, away from its ends
    e.parameter = first.parameter;
    e.arc = first.arc;
    return e;
  }
  const ArcLine::Near& over = seen.near[at(k1)];
  const double behind = e.inward > 0 ? over.arc : length - over.arc;
  if (behind <= o.endSnap) {
    e.kind = EndKind::Free;  // from the curve's end or past it: the stroke starts the result
    e.parameter = over.parameter;
    e.arc = over.arc;
  }  // else it came onto the curve from the side: no junction
  return e;
}

// Whether the probes, from this end of the stroke, stay on the curve until they reach the curve's
// far end (moving `inward`).
bool runsToFarEnd(const Probes& pr, const Seen& seen, bool fromEnd, int inward,
                  const JoinOptions& o) {
  const int n = static_cast<int>(pr.points.size());
  for (int i = 0; i < n; ++i) {
    const ArcLine::Near& q = seen.near[static_cast<std::size_t>(fromEnd ? n - 1 - i : i)];
    if (q.distance > o.nearDistance) {
      return false;
    }
    const double ahead = inward > 0 ? seen.curve->length() - q.arc : q.arc;
    if (ahead <= o.endSnap) {
      return true;
    }
  }
  return false;
}

// The share of the curve's points that lie on the stroke.
double coverage(const ArcLine& curve, const ArcLine& stroke, const JoinOptions& o) {
  std::size_t on = 0;
  for (const Vec2& p : curve.points) {
    on += stroke.nearest(p).distance <= o.nearDistance ? 1 : 0;
  }
  return static_cast<double>(on) / static_cast<double>(curve.points.size());
}

bool boxesNear(const ArcLine& a, const ArcLine& b, double margin) {
  return (a.lo.array() <= b.hi.array() + margin).all() &&
         (b.lo.array() <= a.hi.array() + margin).all();
}

double mean(const EndInfo& a, const EndInfo& b) {
  return (a.distanceSum + b.distanceSum) / std::max(1, a.distanceCount + b.distanceCount);
}

}  // namespace

std::optional<StrokeJoin> findStrokeJoin(const std::vector<Vec2>& stroke,
                                         const std::vector<SeenCurve>& curves,
                                         const JoinOptions& options) {
  const ArcLine line(stroke, {});
  if (line.points.size() < 2) {
    return std::nullopt;
  }
  const Probes pr = probesOf(line, options.probeSpacing);
  std::vector<ArcLine> lines;
  lines.reserve(curves.size());
  std::vector<Seen> seen(curves.size());
  std::vector<EndInfo> starts(curves.size());
  std::vector<EndInfo> ends(curves.size());
  for (const SeenCurve& c : curves) {
    lines.emplace_back(c.pixels, c.parameters);
  }
  for (std::size_t c = 0; c < curves.size(); ++c) {
    if (lines[c].points.size() < 2 || !boxesNear(lines[c], line, options.nearDistance)) {
      continue;
    }
    seen[c].curve = &lines[c];
    for (const Vec2& p : pr.points) {
      seen[c].near.push_back(lines[c].nearest(p));
    }
    starts[c] = endInfo(pr, seen[c], false, options);
    ends[c] = endInfo(pr, seen[c], true, options);
  }
  std::optional<StrokeJoin> best;
  const auto consider = [&best](StrokeJoin j) {
    if (!best || j.meanDistance < best->meanDistance) {
      best = j;
    }
  };
  // Two curves (first: a stroke that repairs two curves also runs off the end of each): the stroke
  // starts along one and ends along another, running over the end of each.
  for (std::size_t a = 0; a < curves.size(); ++a) {
    const EndInfo& s = starts[a];
    if (s.kind != EndKind::Attached || !runsToFarEnd(pr, seen[a], false, s.inward, options)) {
      continue;
    }
    for (std::size_t b = 0; b < curves.size(); ++b) {
      const EndInfo& e = ends[b];
      if (b == a || e.kind != EndKind::Attached ||
          !runsToFarEnd(pr, seen[b], true, e.inward, options)) {
        continue;
      }
      StrokeJoin j;
      j.target = a;
      j.repair = true;
      // Along the stroke, the first curve runs the stroke's way when s.inward > 0, the second when
      // e.inward < 0. The result follows the first curve.
      j.reverseStroke = s.inward < 0;
      const bool secondForward = j.reverseStroke ? e.inward > 0 : e.inward < 0;
      if (j.reverseStroke) {
        j.head = JoinEnd{b, e.parameter, secondForward};
        j.tail = JoinEnd{a, s.parameter, true};
      } else {
        j.head = JoinEnd{a, s.parameter, true};
        j.tail = JoinEnd{b, e.parameter, secondForward};
      }
      j.meanDistance = mean(s, e);
      consider(j);
    }
  }
  if (best) {
    return best;
  }
  // One curve: both ends of the stroke meet it, moving the same way.
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const EndInfo& s = starts[c];
    const EndInfo& e = ends[c];
    if (s.kind == EndKind::Invalid || e.kind == EndKind::Invalid || s.inward != -e.inward) {
      continue;
    }
    StrokeJoin j;
    j.target = c;
    j.reverseStroke = s.inward < 0;
    const EndInfo& h = j.reverseStroke ? e : s;
    const EndInfo& t = j.reverseStroke ? s : e;
    if (h.kind == EndKind::Attached) {
      j.head = JoinEnd{c, h.parameter, true};
    }
    if (t.kind == EndKind::Attached) {
      j.tail = JoinEnd{c, t.parameter, true};
    }
    if (!(h.arc < t.arc)) {
      continue;  // the stroke's ends meet the curve the wrong way round
    }
    if (!j.head && !j.tail && coverage(lines[c], line, options) < options.redrawCoverage) {
      continue;  // past both ends, but not along the curve in between
    }
    j.meanDistance = mean(s, e);
    consider(j);
  }
  return best;
}

std::optional<Connection> findConnection(const std::vector<Vec2>& stroke,
                                         const std::vector<SeenCurve>& curves,
                                         const JoinOptions& options) {
  const ArcLine line(stroke, {});
  if (line.points.size() < 2 || line.length() < options.runLength) {
    return std::nullopt;  // too short to say which way it leaves
  }
  const Vec2 start = line.points.front();
  const Vec2 leaving = line.at(std::min(options.runLength, line.length() / 3.0)) - start;
  std::optional<Connection> best;
  double bestDistance = options.connectDistance;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const ArcLine curve(curves[c].pixels, curves[c].parameters);
    if (curve.points.size() < 2) {
      continue;
    }
    const double reach = std::min(options.runLength, curve.length() / 3.0);
    for (const bool atEnd : {true, false}) {
      const Vec2 end = atEnd ? curve.points.back() : curve.points.front();
      const Vec2 outward = end - curve.at(atEnd ? curve.length() - reach : reach);
      const double d = (start - end).norm();
      if (d <= bestDistance && angleBetween(leaving, outward) <= radians(options.connectAngle)) {
        bestDistance = d;
        best = Connection{c, atEnd ? curve.parameters.back() : curve.parameters.front(), atEnd};
      }
    }
  }
  return best;
}

std::optional<StrokeJoin> findCurveConnection(const std::vector<Vec2>& curve,
                                              const std::vector<SeenCurve>& curves,
                                              const JoinOptions& options) {
  const std::optional<Connection> start = findConnection(curve, curves, options);
  const std::vector<Vec2> backwards(curve.rbegin(), curve.rend());
  std::optional<Connection> end = findConnection(backwards, curves, options);
  if (start && end && end->curve == start->curve) {
    end.reset();  // a loop back onto the same curve: only the start connects
  }
  if (!start && !end) {
    return std::nullopt;
  }
  StrokeJoin j;
  const auto endOf = [](const Connection& c, bool forward) {
    return JoinEnd{c.curve, c.parameter, forward};
  };
  if (start && end) {
    // A repair of the two, run the start curve's way: out of its end along the curve, or, when
    // the curve leaves its start, along the curve reversed into it.
    j.repair = true;
    j.reverseStroke = !start->atEnd;
    if (start->atEnd) {
      j.head = endOf(*start, true);
      j.tail = endOf(*end, !end->atEnd);  // the curve enters the end curve's start: its way
    } else {
      j.head = endOf(*end, end->atEnd);  // reversed, the curve leaves the end curve's end
      j.tail = endOf(*start, true);
    }
    j.target = j.head->curve;  // the joined curve's first part keeps its id
    return j;
  }
  const Connection& c = start ? *start : *end;
  j.target = c.curve;
  // Out of the target's end (the curve's start there, or its end reversed) the target is the
  // head; into its start, the tail. The curve is reversed when its own direction runs against.
  if (c.atEnd) {
    j.head = endOf(c, true);
    j.reverseStroke = !start;
  } else {
    j.tail = endOf(c, true);
    j.reverseStroke = start.has_value();
  }
  return j;
}

}  // namespace skein::tools::ink
