#include "tools/gestures/gesture_corpus.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

namespace skein::tools::gestures::corpus {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRad = kPi / 180.0;
const Vec2 kViewport(1600.0, 1000.0);

// SplitMix64: a tiny generator whose output is fixed by the standard integer arithmetic alone
// (std:: distributions differ between standard libraries).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double logUniform(double a, double b) { return a * std::exp(std::log(b / a) * uniform()); }
  int integer(int a, int b) {
    return a + static_cast<int>(next() % static_cast<std::uint64_t>(b - a + 1));
  }
  bool chance(double p) { return uniform() < p; }
  double gaussian() {
    const double u = std::max(uniform(), 1e-300);
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * kPi * uniform());
  }

 private:
  std::uint64_t state_;
};

std::uint64_t seedOf(const std::string& label, int base, int variation, std::uint64_t salt) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the label
  for (const char c : label) {
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  h ^= salt * 0x9E3779B97F4A7C15ull;  // salt 0: the committed corpus
  return h ^ (static_cast<std::uint64_t>(base) << 32) ^
         (static_cast<std::uint64_t>(variation) << 8);
}

// How the pen moves along a piece: the fraction of the piece's length reached at time fraction
// tau. MinJerk is the bell-shaped speed of a deliberate movement (slow at both ends); a flick
// uses it truncated at `cut` (the pen lifts while still moving fast).
struct Profile {
  double cut = 1.0;
  double at(double tau) const {
    const auto mj = [](double x) { return x * x * x * (10.0 - 15.0 * x + 6.0 * x * x); };
    return mj(tau * cut) / mj(cut);
  }
};

// A piece of a stroke: a dense polyline drawn in `durationMs` with one speed profile.
struct Piece {
  std::vector<Vec2> points;
  double durationMs = 0.0;
  Profile profile;
};

std::vector<double> arcs(const std::vector<Vec2>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) {
    s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  }
  return s;
}

Vec2 pointAtArc(const std::vector<Vec2>& p, const std::vector<double>& s, double target) {
  if (p.size() == 1 || target <= 0.0) {
    return p.front();
  }
  const auto it = std::lower_bound(s.begin(), s.end(), target);
  if (it == s.end()) {
    return p.back();
  }
  const std::size_t j = static_cast<std::size_t>(it - s.begin());
  if (j == 0) {
    return p.front();
  }
  const double seg = s[j] - s[j - 1];
  const double u = seg > 0.0 ? (target - s[j - 1]) / seg : 0.0;
  return p[j - 1] + u * (p[j] - p[j - 1]);
}

// A path from a curvature profile: heading 0 at the origin, kappa(s) for s in [0, length].
std::vector<Vec2> integrate(const std::function<double(double)>& kappa, double length,
                            double step = 0.5) {
  std::vector<Vec2> pts{Vec2::Zero()};
  double heading = 0.0;
  const int n = std::max(2, static_cast<int>(std::ceil(length / step)));
  const double ds = length / n;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) * ds;
    heading += kappa(s) * ds;
    pts.push_back(pts.back() + ds * Vec2(std::cos(heading), std::sin(heading)));
  }
  return pts;
}

// A polyline resampled at `step` and smoothed by a moving average over +-radius of arc: corners
// become rounded with about that radius.
std::vector<Vec2> dense(const std::vector<Vec2>& vertices, double step, double radius) {
  const std::vector<double> s = arcs(vertices);
  const int n = std::max(2, static_cast<int>(std::ceil(s.back() / step)));
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    pts.push_back(pointAtArc(vertices, s, s.back() * i / n));
  }
  const int h = static_cast<int>(std::round(radius / step));
  if (h < 1) {
    return pts;
  }
  std::vector<Vec2> out(pts.size());
  for (int i = 0; i <= n; ++i) {
    const int w = std::min({h, i, n - i});
    Vec2 sum = Vec2::Zero();
    for (int k = -w; k <= w; ++k) {
      sum += pts[static_cast<std::size_t>(i + k)];
    }
    out[static_cast<std::size_t>(i)] = sum / (2.0 * w + 1.0);
  }
  return out;
}

// Smooth blend from 0 to 1 over [a, b].
double ramp(double s, double a, double b) {
  const double x = std::clamp((s - a) / (b - a), 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// A stroke in the making: pieces plus how it is sampled.
struct Draft {
  std::vector<Piece> pieces;
  bool mouse = false;    // integer pixels, 8 ms samples, pressure 1
  int dwellSamples = 0;  // samples resting at the end before the pen lifts
  bool jitter = true;    // per-sample tremor
  double wobble = 0.01;  // low-frequency drift, as a fraction of the size
};

// Joins pieces so each starts where the previous one ended.
void append(Draft& d, std::vector<Vec2> pts, double durationMs, Profile profile = {}) {
  if (!d.pieces.empty()) {
    const Vec2 shift = d.pieces.back().points.back() - pts.front();
    for (Vec2& p : pts) {
      p += shift;
    }
  }
  d.pieces.push_back(Piece{std::move(pts), durationMs, profile});
}

// The variation applied to a base stroke.
struct Variation {
  double scale = 1.0;
  double speed = 1.0;
  double rotationDeg = 0.0;
  double noise = 1.0;
  Vec2 centre = Vec2(800.0, 500.0);
};

double roundTo(double v, double unit) {
  return std::round(v / unit) * unit;
}

// Samples the draft in time with the variation applied: human-like tremor, drift, sampling
// jitter and (for a mouse) integer pixels.
document::Stroke render(const Draft& d, const Variation& v, Rng& rng) {
  // Geometry: all pieces, centred, rotated and scaled; then the drift field.
  Vec2 lo = Vec2::Constant(1e300);
  Vec2 hi = Vec2::Constant(-1e300);
  for (const Piece& p : d.pieces) {
    for (const Vec2& x : p.points) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  const Vec2 mid = 0.5 * (lo + hi);
  const double size = std::max((hi - lo).norm() * v.scale, 1.0);
  const double c = std::cos(v.rotationDeg * kRad);
  const double sn = std::sin(v.rotationDeg * kRad);
  Vec2 centre = v.centre;
  const double half = 0.5 * size;
  centre.x() = std::clamp(centre.x(), std::min(half + 10.0, 800.0),
                          std::max(kViewport.x() - half - 10.0, 800.0));
  centre.y() = std::clamp(centre.y(), std::min(half + 10.0, 500.0),
                          std::max(kViewport.y() - half - 10.0, 500.0));
  const double lambda = size * rng.uniform(0.4, 0.9);
  const double phase1 = rng.uniform(0.0, 2.0 * kPi);
  const double phase2 = rng.uniform(0.0, 2.0 * kPi);
  const double drift = d.wobble * v.noise * size;
  const auto place = [&](const Vec2& x) {
    const Vec2 r = v.scale * (x - mid);
    const Vec2 p = centre + Vec2(c * r.x() - sn * r.y(), sn * r.x() + c * r.y());
    return Vec2(p.x() + drift * std::sin(p.y() / lambda + phase1),
                p.y() + drift * std::sin(p.x() / lambda + phase2));
  };
  std::vector<Piece> pieces = d.pieces;
  for (Piece& p : pieces) {
    for (Vec2& x : p.points) {
      x = place(x);
    }
    p.durationMs /= v.speed;
  }

  document::Stroke out;
  const double dtMean = d.mouse ? 8.0 : 5.0;
  const double tremor = d.jitter ? 0.3 * v.noise : 0.0;
  const double pressurePeak = rng.uniform(0.45, 0.95);
  double total = 0.0;
  for (const Piece& p : pieces) {
    total += p.durationMs;
  }
  double t = 0.0;
  std::size_t pi = 0;
  double pieceStart = 0.0;
  std::vector<double> s = arcs(pieces[0].points);
  const auto emit = [&](const Vec2& x, double time) {
    Vec2 p = x + tremor * Vec2(rng.gaussian(), rng.gaussian());
    p = d.mouse ? Vec2(std::round(p.x()), std::round(p.y()))
                : Vec2(roundTo(p.x(), 0.1), roundTo(p.y(), 0.1));
    const double tau = total > 0.0 ? std::clamp(time / total, 0.0, 1.0) : 0.0;
    const double pressure =
        d.mouse ? 1.0
                : roundTo(pressurePeak * (0.55 + 0.45 * std::sin(kPi * std::min(1.0, 0.15 + tau))),
                          0.01);
    out.points.push_back({p, roundTo(time, 0.1), std::clamp(pressure, 0.0, 1.0)});
  };
  while (true) {
    while (pi + 1 < pieces.size() && t > pieceStart + pieces[pi].durationMs) {
      pieceStart += pieces[pi].durationMs;
      ++pi;
      s = arcs(pieces[pi].points);
    }
    const Piece& p = pieces[pi];
    const double tau =
        p.durationMs > 0.0 ? std::clamp((t - pieceStart) / p.durationMs, 0.0, 1.0) : 1.0;
    emit(pointAtArc(p.points, s, p.profile.at(tau) * s.back()), t);
    if (t >= total) {
      break;
    }
    t = std::min(total, t + dtMean * rng.uniform(0.75, 1.25));
  }
  const Vec2 last = pieces.back().points.back();
  for (int k = 0; k < d.dwellSamples; ++k) {
    t += dtMean * rng.uniform(0.75, 1.25);
    emit(last, t);
  }
  // A stroke has at least 2 distinct positions (Stroke::validate).
  if (out.points.size() < 2 || out.points.back().position == out.points.front().position) {
    document::StrokePoint extra = out.points.back();
    extra.position += Vec2(1.0, 0.0);
    extra.timeMs += dtMean;
    out.points.push_back(extra);
  }
  return out;
}

// A short landing hook (the pen touching down while already moving), sometimes.
void maybeHook(Draft& d, Rng& rng, double probability) {
  if (rng.chance(probability)) {
    const double a = rng.uniform(0.0, 2.0 * kPi);
    const double len = rng.uniform(1.5, 4.0);
    append(d, {Vec2::Zero(), len * Vec2(std::cos(a), std::sin(a))}, rng.uniform(8.0, 20.0));
  }
}

// ---- base strokes, one per family; sizes are pixels of a 1600x1000 viewport ----

Draft tapDraft(Rng& rng) {
  Draft d;
  d.mouse = rng.chance(0.5);
  d.wobble = 0.0;
  const int n = rng.integer(1, 6);
  std::vector<Vec2> walk{Vec2::Zero()};
  for (int i = 0; i < n; ++i) {
    walk.push_back(walk.back() + 0.5 * Vec2(rng.gaussian(), rng.gaussian()));
  }
  append(d, walk, rng.uniform(25.0, 110.0));
  return d;
}

Draft scratchDraft(Rng& rng) {
  Draft d;
  d.mouse = rng.chance(0.4);
  const double a = rng.uniform(25.0, 70.0);
  const int swings = rng.integer(4, 9);
  const double advance = rng.uniform(0.2, 1.2) * a / swings;
  const double tilt = rng.uniform(-20.0, 20.0) * kRad;
  const Vec2 across(std::sin(tilt), std::cos(tilt));
  std::vector<Vec2> vertices;
  for (int k = 0; k <= swings; ++k) {
    const double amp = 0.5 * a * rng.uniform(0.85, 1.15);
    vertices.push_back(Vec2(k * advance, 0.0) + (k % 2 == 0 ? -amp : amp) * across);
  }
  const double rounding = rng.uniform(1.0, 6.0);  // radius of the turn at each reversal
  const double swingMs = rng.uniform(55.0, 130.0);
  maybeHook(d, rng, 0.3);
  // Each swing is its own movement: the pen slows down at every reversal.
  for (int k = 0; k < swings; ++k) {
    std::vector<Vec2> seg =
        dense({vertices[static_cast<std::size_t>(k)], vertices[static_cast<std::size_t>(k + 1)]},
              0.5, 0.0);
    // Round the reversal at the start of the swing with a short arc-like blend.
    if (k > 0) {
      const Vec2 prevDir =
          (vertices[static_cast<std::size_t>(k)] - vertices[static_cast<std::size_t>(k - 1)])
              .normalized();
      for (std::size_t i = 0; i < seg.size(); ++i) {
        const double dist = (seg[i] - seg.front()).norm();
        const double w = std::max(0.0, 1.0 - dist / (2.0 * rounding));
        seg[i] += w * w * rounding * prevDir;
      }
    }
    append(d, seg, swingMs * rng.uniform(0.85, 1.15));
  }
  d.dwellSamples = rng.integer(0, 2);
  return d;
}

Draft rollDraft(Rng& rng, bool clockwise) {
  Draft d;
  d.mouse = rng.chance(0.4);
  const double sign = clockwise ? 1.0 : -1.0;  // positive curvature turns clockwise on screen
  const double r = rng.uniform(10.0, 22.0);
  std::vector<Vec2> pts;
  if (rng.chance(0.65)) {
    // Pigtail: a tail in, one loop that crosses itself, a tail out.
    const double tailIn = rng.uniform(0.7, 2.0) * r;
    const double tailOut = rng.uniform(0.7, 2.0) * r;
    const double turn = (360.0 + rng.uniform(-40.0, 40.0)) * kRad;
    const double loopLen = turn * r;
    const double grow = rng.uniform(-0.15, 0.15);
    const double blend = 0.3 * r;
    const auto kappa = [&](double s) {
      const double in = ramp(s, tailIn - blend, tailIn + blend);
      const double out = 1.0 - ramp(s, tailIn + loopLen - blend, tailIn + loopLen + blend);
      const double u = std::clamp((s - tailIn) / loopLen, 0.0, 1.0);
      return sign * in * out / (r * (1.0 + grow * u));
    };
    pts = integrate(kappa, tailIn + loopLen + tailOut);
  } else {
    // Open curl: a coil whose radius grows, so it never closes on itself.
    const double tailIn = rng.uniform(0.0, 0.6) * r;
    const double growth = rng.uniform(2.2, 3.0);
    const double turn = rng.uniform(330.0, 400.0) * kRad;
    // Radius grows linearly with turning: arc length = integral of r(phi) dphi.
    const double curlLen = turn * r * (1.0 + growth) / 2.0;
    const auto kappa = [&](double s) {
      const double in = ramp(s, tailIn - 0.2 * r, tailIn + 0.2 * r);
      const double u = std::clamp((s - tailIn) / curlLen, 0.0, 1.0);
      const double radius = r * std::sqrt(1.0 + ((growth * growth) - 1.0) * u);
      return sign * in / radius;
    };
    pts = integrate(kappa, tailIn + curlLen);
  }
  maybeHook(d, rng, 0.2);
  const double speed = rng.uniform(0.25, 0.6);  // px/ms
  append(d, pts, arcs(pts).back() / speed);
  d.dwellSamples = rng.integer(0, 2);
  return d;
}

std::vector<Vec2> ellipseArc(double a, double b, double startDeg, double turnDeg, double wobble,
                             Rng& rng) {
  std::vector<Vec2> pts;
  const int n = std::max(16, static_cast<int>(std::abs(turnDeg) * std::max(a, b) * kRad / 0.5));
  const double w1 = rng.uniform(0.0, 2.0 * kPi);
  const double w2 = rng.uniform(0.0, 2.0 * kPi);
  for (int i = 0; i <= n; ++i) {
    const double phi = (startDeg + turnDeg * i / n) * kRad;
    const double k =
        1.0 + wobble * (0.6 * std::sin(2.0 * phi + w1) + 0.4 * std::sin(3.0 * phi + w2));
    pts.push_back(k * Vec2(a * std::cos(phi), b * std::sin(phi)));
  }
  return pts;
}

Draft lassoDraft(Rng& rng) {
  Draft d;
  d.mouse = rng.chance(0.4);
  const double r = rng.uniform(15.0, 40.0);
  const double b = r * rng.uniform(0.7, 1.0);
  const double closure = rng.chance(0.5) ? -rng.uniform(0.0, 20.0) : rng.uniform(0.0, 40.0);
  const double turn = (rng.chance(0.5) ? 1.0 : -1.0) * (360.0 + closure);
  maybeHook(d, rng, 0.3);
  // Up to 12 % radius wobble: some lassos are bean-shaped rather than round.
  const std::vector<Vec2> pts =
      ellipseArc(r, b, rng.uniform(0.0, 360.0), turn, rng.uniform(0.03, 0.12), rng);
  const double speed = rng.uniform(0.3, 0.8);
  append(d, pts, arcs(pts).back() / speed);
  d.dwellSamples = rng.integer(0, 2);
  return d;
}

std::vector<Vec2> bowedLine(double length, double bow) {
  std::vector<Vec2> pts;
  const int n = std::max(8, static_cast<int>(length / 0.5));
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    pts.push_back(Vec2(u * length, bow * length * 4.0 * u * (1.0 - u)));
  }
  return pts;
}

Draft spanDraft(Rng& rng) {
  Draft d;
  d.mouse = rng.chance(0.4);
  maybeHook(d, rng, 0.3);
  append(d, bowedLine(rng.uniform(50.0, 130.0), rng.uniform(-0.025, 0.025)),
         rng.uniform(300.0, 800.0));
  d.dwellSamples = rng.integer(0, 3);
  return d;
}

Draft flickDraft(Rng& rng) {
  Draft d;
  d.mouse = rng.chance(0.4);
  maybeHook(d, rng, 0.2);
  append(d, bowedLine(rng.uniform(45.0, 110.0), rng.uniform(-0.03, 0.03)), rng.uniform(40.0, 120.0),
         Profile{rng.uniform(0.55, 0.8)});
  return d;
}

// Design strokes: large and smooth. Families cycle with the base index.
Draft designDraft(Rng& rng, int family) {
  Draft d;
  d.mouse = rng.chance(0.3);
  d.wobble = 0.012;
  const double speed = rng.uniform(0.7, 2.0);  // px/ms: designers draw from the shoulder
  std::vector<std::vector<Vec2>> parts;        // drawn as one movement each
  switch (family % 9) {
    case 0: {  // arc
      const double turn = rng.uniform(40.0, 300.0);
      // Long when nearly straight; at least 110 px in radius when nearly closed (design
      // strokes are large: a small, nearly closed arc is a roll or a lasso).
      const double len = turn < 90.0 ? rng.uniform(450.0, 1400.0)
                                     : std::max(rng.uniform(350.0, 1400.0), 110.0 * turn * kRad);
      const double r = len / (turn * kRad);
      parts.push_back(integrate([r](double) { return 1.0 / r; }, len));
      break;
    }
    case 1: {  // S-curve
      const double t1 = rng.uniform(40.0, 150.0) * kRad;
      const double t2 = rng.uniform(40.0, 150.0) * kRad;
      const double len = rng.uniform(350.0, 1200.0);
      const double l1 = len * rng.uniform(0.35, 0.65);
      parts.push_back(integrate(
          [&](double s) {
            const double w = ramp(s, l1 - 0.1 * len, l1 + 0.1 * len);
            return (1.0 - w) * t1 / l1 - w * t2 / (len - l1);
          },
          len));
      break;
    }
    case 2:  // long line
      parts.push_back(bowedLine(rng.uniform(450.0, 1300.0), rng.uniform(-0.03, 0.03)));
      break;
    case 3: {  // big ellipse, imperfectly closed or overlapping
      const double a = rng.uniform(160.0, 450.0);
      const double b = std::max(110.0, a * rng.uniform(0.4, 1.0));
      const double turn = rng.uniform(330.0, 400.0) * (rng.chance(0.5) ? 1.0 : -1.0);
      parts.push_back(ellipseArc(a, b, rng.uniform(0.0, 360.0), turn, 0.03, rng));
      break;
    }
    case 4: {  // spiral, 1.5 to 3 turns, inner radius >= 0.3 x outer
      const double outer = rng.uniform(180.0, 450.0);
      const double inner = outer * rng.uniform(0.3, 0.5);
      const double turns = rng.uniform(1.5, 3.0);
      const double sign = rng.chance(0.5) ? 1.0 : -1.0;
      std::vector<Vec2> pts;
      const int n = static_cast<int>(turns * 2.0 * kPi * outer / 0.8);
      for (int i = 0; i <= n; ++i) {
        const double u = static_cast<double>(i) / n;
        const double phi = sign * u * turns * 2.0 * kPi;
        const double rr = inner + (outer - inner) * u;
        pts.push_back(rr * Vec2(std::cos(phi), std::sin(phi)));
      }
      parts.push_back(pts);
      break;
    }
    case 5: {  // a curve with one or two corners
      const int corners = rng.integer(1, 2);
      double heading = 0.0;
      Vec2 at = Vec2::Zero();
      for (int k = 0; k <= corners; ++k) {
        const double len = rng.uniform(150.0, 500.0);
        const double bend = rng.uniform(-40.0, 40.0) * kRad;
        std::vector<Vec2> seg = integrate([&](double) { return bend / len; }, len);
        for (Vec2& p : seg) {
          p = at + Vec2(std::cos(heading) * p.x() - std::sin(heading) * p.y(),
                        std::sin(heading) * p.x() + std::cos(heading) * p.y());
        }
        at = seg.back();
        heading += bend + (rng.chance(0.5) ? 1.0 : -1.0) * rng.uniform(30.0, 160.0) * kRad;
        parts.push_back(seg);
      }
      break;
    }
    case 6: {  // gentle wave
      const double len = rng.uniform(400.0, 1300.0);
      const double periods = rng.uniform(1.0, 3.0);
      const double amp = rng.uniform(20.0, 80.0);
      std::vector<Vec2> pts;
      const int n = static_cast<int>(len / 0.5);
      for (int i = 0; i <= n; ++i) {
        const double u = static_cast<double>(i) / n;
        pts.push_back(Vec2(u * len, amp * std::sin(2.0 * kPi * periods * u)));
      }
      parts.push_back(pts);
      break;
    }
    case 7: {  // hook: a line ending in an arc
      const double line = rng.uniform(300.0, 900.0);
      const double r = rng.uniform(40.0, 120.0);
      const double turn = rng.uniform(90.0, 200.0) * kRad;
      parts.push_back(integrate(
          [&](double s) { return ramp(s, line - 0.3 * r, line + 0.3 * r) / r; }, line + turn * r));
      break;
    }
    default: {  // short curved detail stroke: curved, not straight
      const double turn = rng.uniform(100.0, 220.0) * kRad;
      const double len = rng.uniform(120.0, 350.0);
      const double skew = rng.uniform(-0.5, 0.5);
      parts.push_back(integrate(
          [&](double s) { return turn / len * (1.0 + skew * (2.0 * s / len - 1.0)); }, len));
      break;
    }
  }
  maybeHook(d, rng, 0.3);
  for (std::vector<Vec2>& p : parts) {
    const double len = arcs(p).back();
    append(d, std::move(p), len / speed);
  }
  d.dwellSamples = rng.integer(0, 3);
  return d;
}

Draft draftFor(const std::string& label, int base, Rng& rng) {
  if (label == "tap") {
    return tapDraft(rng);
  }
  if (label == "scratch_out") {
    return scratchDraft(rng);
  }
  if (label == "roll_clockwise" || label == "roll_counter_clockwise") {
    return rollDraft(rng, label == "roll_clockwise");
  }
  if (label == "lasso") {
    return lassoDraft(rng);
  }
  if (label == "span") {
    return spanDraft(rng);
  }
  if (label == "flick") {
    return flickDraft(rng);
  }
  return designDraft(rng, base);
}

std::string fmt(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') {
      s.pop_back();
    }
    if (s.back() == '.') {
      s.pop_back();
    }
  }
  if (s == "-0") {
    s = "0";
  }
  return s;
}

}  // namespace

std::vector<std::string> corpusClasses() {
  return {"tap",   "scratch_out", "roll_clockwise", "roll_counter_clockwise",
          "lasso", "span",        "flick",          "design"};
}

std::vector<CorpusStroke> generateClass(const std::string& label, std::uint64_t salt) {
  const bool design = label == "design";
  const int bases = design ? 40 : 12;
  const int variations = design ? 12 : 10;
  const bool phrase = label == "span" || label == "flick";
  std::vector<CorpusStroke> out;
  for (int b = 0; b < bases; ++b) {
    Rng baseRng(seedOf(label, b, 0, salt));
    const Draft draft = draftFor(label, b, baseRng);
    for (int v = 0; v < variations; ++v) {
      Rng rng(seedOf(label, b, v + 1, salt));
      Variation var;
      var.centre = Vec2(rng.uniform(300.0, 1300.0), rng.uniform(200.0, 800.0));
      if (v > 0) {
        // Design strokes are large by nature: they vary less in scale.
        var.scale = design ? rng.logUniform(0.8, 1.25) : rng.logUniform(0.5, 2.0);
        var.speed = rng.logUniform(0.5, 2.0);
        var.rotationDeg = rng.uniform(0.0, 360.0);
        var.noise = rng.logUniform(0.5, 2.0);
      }
      CorpusStroke cs;
      char id[96];
      std::snprintf(id, sizeof id, "%s-%02d-%02d", label.c_str(), b, v);
      cs.id = id;
      cs.label = label;
      cs.afterLasso = phrase || v % 2 == 1;
      cs.variation = v == 0 ? "recorded"
                            : "scale " + fmt(var.scale, 2) + ", speed " + fmt(var.speed, 2) +
                                  ", rotation " + fmt(var.rotationDeg, 0) + " deg, noise " +
                                  fmt(var.noise, 2);
      cs.stroke = render(draft, var, rng);
      out.push_back(std::move(cs));
    }
  }
  return out;
}

std::string classToJsonText(const std::string& label, const std::vector<CorpusStroke>& strokes) {
  std::string s = "{\"skein_gesture_corpus\": 1, \"label\": \"" + label +
                  "\", \"viewport\": [1600, 1000],\n"
                  " \"generator\": \"tests/tools/gestures/gesture_corpus.cpp\",\n"
                  " \"strokes\": [\n";
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const CorpusStroke& c = strokes[i];
    s += "  {\"id\": \"" + c.id + "\", \"label\": \"" + c.label +
         "\", \"after_lasso\": " + (c.afterLasso ? "true" : "false") + ", \"variation\": \"" +
         c.variation + "\", \"points\": [";
    for (std::size_t k = 0; k < c.stroke.points.size(); ++k) {
      const document::StrokePoint& p = c.stroke.points[k];
      s += (k ? ",[" : "[") + fmt(p.position.x(), 1) + "," + fmt(p.position.y(), 1) + "," +
           fmt(p.timeMs, 1) + "," + fmt(p.pressure, 2) + "]";
    }
    s += i + 1 < strokes.size() ? "]},\n" : "]}\n";
  }
  s += " ]}\n";
  return s;
}

std::vector<CorpusStroke> classFromJson(const nlohmann::json& j) {
  std::vector<CorpusStroke> out;
  for (const nlohmann::json& e : j.at("strokes")) {
    CorpusStroke c;
    c.id = e.at("id").get<std::string>();
    c.label = e.at("label").get<std::string>();
    c.afterLasso = e.at("after_lasso").get<bool>();
    c.variation = e.at("variation").get<std::string>();
    for (const nlohmann::json& p : e.at("points")) {
      c.stroke.points.push_back({Vec2(p.at(0).get<double>(), p.at(1).get<double>()),
                                 p.at(2).get<double>(), p.at(3).get<double>()});
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace skein::tools::gestures::corpus
