#include "skein/geometry/curve_fit.h"

#include "bspline_basis.h"

#include "skein/error.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace skein::geometry {

namespace {

constexpr int kDegree = 3;
// Averages of pure noise stay below this many standard errors (about the 99.9 % quantile of the
// norm of a 2D or 3D Gaussian vector).
constexpr double kNoiseBound = 4.0;
// The fairness weight of a span falls no lower than this factor of `smoothing`.
constexpr double kMinFairness = 1e-8;
// The noise is estimated from at least this many dense sample triples (else taken as 0).
constexpr std::size_t kMinNoiseSamples = 8;
// The weight of the faint bending energy int |C''(u)|^2 du (u the normalised length).
constexpr double kBending = 1e-11;
// At most this many rounds (each one or two solves).
constexpr int kMaxSolves = 16;
// The energy's weight in the probe solve that measures how much the fairness moves the curve.
constexpr double kBiasProbe = 1e-4;
// The fairness is lowered in a span when it moves the curve there by more than this share of the
// span's worst averaged error, and by a factor of at least kMinStep a round.
constexpr double kBiasShare = 0.5;
constexpr double kMinStep = 1e-3;
// A span whose fairness is already this low gets a knot instead.
constexpr double kSplitBelow = 1e-3;
// Under noise the fairness of a span stays at least kNoiseFairness * (noise / tolerance)^2 *
// (errorWindow / length)^6 / smoothing: in absolute terms (length^6 * factor * smoothing) a
// weight that grows with the noise variance, as a smoothing spline's best weight does, and does
// not depend on the stroke's length.
constexpr double kNoiseFairness = 1e-3;

void checkOptions(const CurveFitOptions& o) {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InputError(std::string("curve fit: expected ") + name + " > 0 and finite, found " +
                       std::to_string(v));
    }
  };
  positive(o.tolerance, "tolerance");
  positive(o.errorWindow, "errorWindow");
  positive(o.cornerWindow, "cornerWindow");
  if (!(o.smoothing >= 0.0) || !std::isfinite(o.smoothing)) {
    throw InputError("curve fit: expected smoothing >= 0, found " + std::to_string(o.smoothing));
  }
  if (o.maxControlPoints < 4) {
    throw InputError("curve fit: expected maxControlPoints >= 4, found " +
                     std::to_string(o.maxControlPoints));
  }
  if (!(o.duplicateDistance >= 0.0) || o.parameterPasses < 0) {
    throw InputError("curve fit: expected duplicateDistance >= 0 and parameterPasses >= 0");
  }
}

// [1 2 1] / 4 smoothing of the interior samples whose two neighbours are within `reach` of each
// other (dense samples, where it averages pen noise; sparse ones are the shape itself); the ends
// are kept.
template <int Dim>
PolylineN<Dim> smoothed(const PolylineN<Dim>& s, double reach) {
  PolylineN<Dim> q = s;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    if ((s[i + 1] - s[i - 1]).norm() <= reach) {
      q[i] = 0.25 * (s[i - 1] + 2.0 * s[i] + s[i + 1]);
    }
  }
  return q;
}

// Chord length along q, measured between anchor samples at least `step` apart (and
// interpolated by index between them), so that noise on densely spaced samples does not inflate
// it; the last sample is always an anchor.
template <int Dim>
std::vector<double> cumulativeLength(const PolylineN<Dim>& q, double step) {
  const std::size_t n = q.size();
  std::vector<double> t(n, 0.0);
  std::size_t anchor = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double d = (q[i] - q[anchor]).norm();
    if (d >= step || i + 1 == n) {
      const double t0 = t[anchor];
      for (std::size_t j = anchor + 1; j <= i; ++j) {
        t[j] = t0 + d * static_cast<double>(j - anchor) / static_cast<double>(i - anchor);
      }
      anchor = i;
    }
  }
  return t;
}

// The anchor spacing of cumulativeLength for these options.
double anchorStep(const CurveFitOptions& o) {
  return 0.25 * std::min(o.cornerWindow, o.errorWindow);
}

// How far apart the neighbours of a sample that is smoothed may be.
double smoothingReach(const CurveFitOptions& o) {
  return 2.0 * std::min(o.cornerWindow, o.errorWindow);
}

// Corner sample indices of the smoothed polyline q with cumulative lengths t, with their turning
// angles, in order.
template <int Dim>
std::vector<std::pair<int, double>> cornersOf(const PolylineN<Dim>& q, const std::vector<double>& t,
                                              const CurveFitOptions& o) {
  const std::size_t n = q.size();
  const double length = t.back();
  const double w = std::min(o.cornerWindow, 0.25 * length);
  std::vector<std::pair<int, double>> out;
  if (n < 5 || !(w > 0.0)) {
    return out;
  }
  const double threshold = o.cornerAngle * std::numbers::pi / 180.0;
  std::vector<double> angle(n, 0.0);
  std::size_t before = 0;
  std::size_t after = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (t[i] < w || t[i] > length - w) {
      continue;
    }
    while (before + 1 < i && t[before + 1] <= t[i] - w) {
      ++before;
    }
    after = std::max(after, i + 1);
    while (after + 1 < n && t[after] < t[i] + w) {
      ++after;
    }
    const VecN<Dim> u = q[i] - q[before];
    const VecN<Dim> v = q[after] - q[i];
    const double dot = u.dot(v);
    const double cross = std::sqrt(std::max(0.0, u.squaredNorm() * v.squaredNorm() - dot * dot));
    angle[i] = std::atan2(cross, dot);
  }
  std::size_t lo = 0;
  std::size_t hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(angle[i] > threshold)) {
      continue;
    }
    while (t[lo] < t[i] - w) {
      ++lo;
    }
    hi = std::max(hi, i);
    while (hi + 1 < n && t[hi + 1] <= t[i] + w) {
      ++hi;
    }
    bool isMax = true;
    for (std::size_t j = lo; j <= hi && isMax; ++j) {
      isMax = !(angle[j] > angle[i] || (angle[j] == angle[i] && j < i));
    }
    if (isMax) {
      out.emplace_back(static_cast<int>(i), angle[i]);
    }
  }
  return out;
}

std::vector<double> knotVector(const std::vector<double>& simple,
                               const std::vector<double>& corners, double length) {
  std::vector<double> knots(kDegree + 1, 0.0);
  std::vector<double> interior = simple;
  for (const double c : corners) {
    interior.insert(interior.end(), kDegree, c);
  }
  std::sort(interior.begin(), interior.end());
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), kDegree + 1, length);
  return knots;
}

// The fairness factors of the spans between consecutive values of `newBreaks` (sorted), each
// the factor of the span of `oldBreaks` holding its middle (1 where none does).
std::vector<double> inheritedFactors(const std::vector<double>& newBreaks,
                                     const std::vector<double>& oldBreaks,
                                     const std::vector<double>& oldFactors) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < newBreaks.size(); ++i) {
    const double mid = 0.5 * (newBreaks[i] + newBreaks[i + 1]);
    const auto it = std::upper_bound(oldBreaks.begin(), oldBreaks.end(), mid);
    const auto j = static_cast<std::size_t>(std::distance(oldBreaks.begin(), it));
    out.push_back(j >= 1 && j < oldBreaks.size() ? oldFactors[j - 1] : 1.0);
  }
  return out;
}

// The index of the span of `breaks` (distinct knot values) holding parameter `at`.
std::size_t spanOf(const std::vector<double>& breaks, double at) {
  const auto it = std::upper_bound(breaks.begin(), breaks.end(), at);
  const auto j = static_cast<std::size_t>(std::distance(breaks.begin(), it));
  return std::clamp<std::size_t>(j, 1, breaks.size() - 1) - 1;
}

// A span's worst averaged error above its threshold, the threshold there, and their ratio.
struct SpanMiss {
  double error = 0.0;
  double threshold = 0.0;
  double ratio = 0.0;
};

// The distinct knot values, in order.
std::vector<double> breakpoints(const std::vector<double>& knots) {
  std::vector<double> out;
  for (const double k : knots) {
    if (out.empty() || k > out.back()) {
      out.push_back(k);
    }
  }
  return out;
}

}  // namespace

template <int Dim>
std::vector<int> findCorners(const PolylineN<Dim>& samples, const CurveFitOptions& options) {
  checkOptions(options);
  const PolylineN<Dim> q = smoothed(samples, smoothingReach(options));
  std::vector<int> out;
  for (const auto& [index, angle] :
       cornersOf(q, cumulativeLength(q, anchorStep(options)), options)) {
    out.push_back(index);
  }
  return out;
}

template <int Dim>
CurveFit<Dim> fitCurve(const PolylineN<Dim>& samples, const CurveFitOptions& options) {
  using Point = VecN<Dim>;
  checkOptions(options);

  // Kept samples: finite, and apart from the previous kept one.
  std::vector<int> keptIndex;
  PolylineN<Dim> s;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!samples[i].allFinite()) {
      throw InputError("curve fit: sample " + std::to_string(i) + " is not finite");
    }
    if (s.empty() || (samples[i] - s.back()).norm() > options.duplicateDistance) {
      s.push_back(samples[i]);
      keptIndex.push_back(static_cast<int>(i));
    }
  }
  if (s.size() < 2) {
    throw InputError("curve fit: expected at least 2 distinct samples, found " +
                     std::to_string(s.size()));
  }
  const std::size_t n = s.size();
  const double denseReach = smoothingReach(options);
  const PolylineN<Dim> q = smoothed(s, denseReach);
  const std::vector<double> t = cumulativeLength(q, anchorStep(options));
  const double length = t.back();
  if (!(length > 0.0)) {
    throw InputError("curve fit: the samples have no length");
  }

  // Corners, the strongest first when there is no room for all of them.
  std::vector<std::pair<int, double>> found = cornersOf(q, t, options);
  const auto maxCorners = static_cast<std::size_t>((options.maxControlPoints - 4) / 3);
  if (found.size() > maxCorners) {
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    found.resize(maxCorners);
    std::sort(found.begin(), found.end());
  }
  CurveFit<Dim> fit;
  std::vector<double> cornerT;
  std::vector<std::size_t> pieceStart = {0};
  for (const auto& [index, angle] : found) {
    cornerT.push_back(t[static_cast<std::size_t>(index)]);
    pieceStart.push_back(static_cast<std::size_t>(index));
    fit.corners.push_back({keptIndex[static_cast<std::size_t>(index)],
                           t[static_cast<std::size_t>(index)], s[static_cast<std::size_t>(index)]});
  }
  pieceStart.push_back(n - 1);
  // The piece of each sample (a corner sample ends its piece) and its parameter bounds.
  std::vector<std::size_t> piece(n, 0);
  for (std::size_t p = 0; p + 1 < pieceStart.size(); ++p) {
    for (std::size_t i = pieceStart[p]; i <= pieceStart[p + 1]; ++i) {
      piece[i] = p;
    }
  }
  // The end and corner samples keep their parameters (the ends, the corner knots), so that the
  // curve cannot run on past the samples; the others are corrected.
  const auto isFixed = [&](std::size_t i) {
    return i == 0 || i == n - 1 ||
           std::binary_search(pieceStart.begin() + 1, pieceStart.end() - 1, i);
  };

  std::vector<double> u = t;
  std::vector<double> simple;
  struct Solved {
    BSpline<Dim> curve;
    std::vector<Point> residual;
    double noise = 0.0;
    double maxAveragedError = 0.0;
    double excess = 0.0;
  } best;          // the last solve whose new knots helped
  int stalls = 0;  // solves since then
  std::vector<Point> residual(n);
  std::vector<Point> prefix(n + 1);
  std::vector<double> averaged(n);
  std::vector<std::size_t> windowCount(n);  // samples in each average
  // The fairness energy int |C'''(u)|^2 du with u = t / length: length^5 int |C'''(t)|^2 dt.
  constexpr int kEnergyOrder = 3;
  const double energyScale = options.smoothing * std::pow(length, 2 * kEnergyOrder - 1);
  const double bendingScale = kBending * std::pow(length, 3);
  const std::array<double, 2> gaussX = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  detail::BasisRows ders;
  BSpline<Dim>& curve = fit.curve;
  curve.degree = kDegree;
  // The fairness weight of each knot span, as a factor of `smoothing`: lowered where the averaged
  // error exceeds what the noise explains (a drawn wave, a tight bend), inherited by a split span.
  std::vector<double> breaks;
  std::vector<double> factor;
  std::vector<Point> tangent(n);  // the curve's derivative at each sample
  std::vector<Point> probe;       // control points of the nearly energy-free solve

  // The system is solved for control points relative to the samples' centroid, so that the
  // ridge below pulls poorly determined control points towards the samples (on a straight
  // stroke: onto its line), not towards the coordinate origin: the fit is translation
  // invariant.
  Point origin = Point::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    origin += s[i];
  }
  origin /= static_cast<double>(n);
  while (true) {
    curve.knots = knotVector(simple, cornerT, length);
    const int count = static_cast<int>(curve.knots.size()) - kDegree - 1;
    {
      std::vector<double> newBreaks = breakpoints(curve.knots);
      factor = inheritedFactors(newBreaks, breaks, factor);
      breaks = std::move(newBreaks);
    }
    // Normal equations: the data term, and the fairness energy of each span with its factor.
    Eigen::MatrixXd data = Eigen::MatrixXd::Zero(count, count);
    Eigen::MatrixXd energy = Eigen::MatrixXd::Zero(count, count);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, Dim);
    const double dataWeight = 1.0 / static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
      const int k = detail::findSpan(kDegree, curve.knots, count, u[i]);
      detail::basisDerivatives(k, u[i], kDegree, curve.knots, 0, ders);
      for (int a = 0; a <= kDegree; ++a) {
        const double na = dataWeight * ders[0][a];
        for (int b = 0; b <= kDegree; ++b) {
          data(k - kDegree + a, k - kDegree + b) += na * ders[0][b];
        }
        rhs.row(k - kDegree + a) += na * (s[i] - origin).transpose();
      }
    }
    // A faint bending energy int |C''(u)|^2 du decides what the data leave free (a piece between
    // corners with fewer samples than control points: the straightest curve through them, not
    // a wild one); far too faint to bend a curve the samples determine.
    for (int k = kDegree; k < count; ++k) {
      const double t0 = curve.knots[static_cast<std::size_t>(k)];
      const double h = curve.knots[static_cast<std::size_t>(k) + 1] - t0;
      if (!(h > 0.0)) {
        continue;
      }
      const double w = bendingScale * 0.5 * h;
      for (const double x : gaussX) {
        detail::basisDerivatives(k, t0 + x * h, kDegree, curve.knots, 2, ders);
        for (int a = 0; a <= kDegree; ++a) {
          for (int b = 0; b <= kDegree; ++b) {
            data(k - kDegree + a, k - kDegree + b) += w * ders[2][a] * ders[2][b];
          }
        }
      }
    }
    if (energyScale > 0.0) {
      std::size_t spanIndex = 0;
      for (int k = kDegree; k < count; ++k) {
        const double t0 = curve.knots[static_cast<std::size_t>(k)];
        const double h = curve.knots[static_cast<std::size_t>(k) + 1] - t0;
        if (!(h > 0.0)) {
          continue;
        }
        const double w = energyScale * 0.5 * h * factor[spanIndex++];
        for (const double x : gaussX) {
          detail::basisDerivatives(k, t0 + x * h, kDegree, curve.knots, kEnergyOrder, ders);
          for (int a = 0; a <= kDegree; ++a) {
            for (int b = 0; b <= kDegree; ++b) {
              energy(k - kDegree + a, k - kDegree + b) +=
                  w * ders[kEnergyOrder][a] * ders[kEnergyOrder][b];
            }
          }
        }
      }
    }
    const double ridge = 1e-12 * (data + energy).diagonal().maxCoeff();
    const auto solve = [&](double energyWeight, std::vector<Point>& out) {
      Eigen::MatrixXd m = data + energyWeight * energy;
      m.diagonal().array() += ridge;
      const Eigen::MatrixXd solution = m.llt().solve(rhs);
      out.resize(static_cast<std::size_t>(count));
      for (int j = 0; j < count; ++j) {
        out[static_cast<std::size_t>(j)] = solution.row(j).transpose() + origin;
      }
    };
    solve(1.0, curve.controlPoints);
    ++fit.iterations;

    // Parameter correction (Newton steps towards the closest curve point), then residuals.
    const auto pointAt = [&](double at, int order, std::array<Point, 2>& out) {
      const int k = detail::findSpan(kDegree, curve.knots, count, at);
      detail::basisDerivatives(k, at, kDegree, curve.knots, order, ders);
      for (int r = 0; r <= order; ++r) {
        out[r].setZero();
        for (int j = 0; j <= kDegree; ++j) {
          out[r] += ders[r][j] * curve.controlPoints[static_cast<std::size_t>(k - kDegree) +
                                                     static_cast<std::size_t>(j)];
        }
      }
    };
    std::array<Point, 2> d;
    for (std::size_t i = 0; i < n; ++i) {
      if (!isFixed(i)) {
        // A corner sample ends one piece and starts the next: stay between them.
        const std::size_t first = pieceStart[piece[i]];
        const std::size_t last = pieceStart[piece[i] + 1];
        const double lo = t[first];
        const double hi = t[last];
        // Gauss-Newton steps, each at most the distance to the neighbouring samples.
        const double reach = 0.5 * (t[std::min(i + 1, n - 1)] - t[i > 0 ? i - 1 : 0]) + 1e-12;
        for (int pass = 0; pass < options.parameterPasses; ++pass) {
          pointAt(u[i], 1, d);
          const double speed2 = d[1].squaredNorm();
          if (speed2 > 0.0) {
            const double step = std::clamp((s[i] - d[0]).dot(d[1]) / speed2, -reach, reach);
            u[i] = std::clamp(u[i] + step, lo, hi);
          }
        }
      }
      // The residual across the curve: the parameters' drift along it is not an error.
      pointAt(u[i], 1, d);
      residual[i] = s[i] - d[0];
      tangent[i] = d[1];
      const double speed2 = d[1].squaredNorm();
      if (speed2 > 0.0) {
        residual[i] -= (residual[i].dot(d[1]) / speed2) * d[1];
      }
    }

    // Residuals averaged over errorWindow within each piece, and the worst of each span.
    prefix[0].setZero();
    for (std::size_t i = 0; i < n; ++i) {
      prefix[i + 1] = prefix[i] + residual[i];
    }
    const double half = 0.5 * options.errorWindow;
    std::size_t lo = 0;
    std::size_t hi = 0;
    std::size_t currentPiece = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t first = pieceStart[piece[i]];
      const std::size_t last = pieceStart[piece[i] + 1];
      if (piece[i] != currentPiece || i == 0) {
        currentPiece = piece[i];
        lo = first;
        hi = i;
      }
      lo = std::max(lo, first);
      while (t[lo] < t[i] - half) {
        ++lo;
      }
      hi = std::max(hi, i);
      while (hi < last && t[hi + 1] <= t[i] + half) {
        ++hi;
      }
      windowCount[i] = hi + 1 - lo;
      averaged[i] = ((prefix[hi + 1] - prefix[lo]) / static_cast<double>(windowCount[i])).norm();
    }
    // The sample noise, from second differences of consecutive residuals (what the fit misses
    // so far, smooth, nearly cancels; white noise gives 6 sigma^2 a coordinate): an average of m
    // residuals of pure noise stays below kNoiseBound * noise / sqrt(m). Only dense samples
    // (three within the smoothing reach) tell noise from shape; with too few of them, the
    // samples are taken as exact.
    double squares = 0.0;
    std::size_t dense = 0;
    for (std::size_t i = 2; i < n; ++i) {
      if ((s[i] - s[i - 2]).norm() <= denseReach) {
        squares += (residual[i] - 2.0 * residual[i - 1] + residual[i - 2]).squaredNorm();
        ++dense;
      }
    }
    // The residuals are across the curve: Dim - 1 coordinates of noise.
    fit.noise = dense >= kMinNoiseSamples
                    ? std::sqrt(squares / (6.0 * (Dim - 1) * static_cast<double>(dense)))
                    : 0.0;
    // Each span's worst averaged error beyond its threshold.
    std::vector<SpanMiss> miss(factor.size());
    fit.maxAveragedError = 0.0;
    double excess = 0.0;  // the averaged error beyond the thresholds, summed over the samples
    for (std::size_t i = 0; i < n; ++i) {
      fit.maxAveragedError = std::max(fit.maxAveragedError, averaged[i]);
      const double allowance =
          kNoiseBound * fit.noise / std::sqrt(static_cast<double>(windowCount[i]));
      const double threshold = std::max(options.tolerance, allowance);
      excess += std::max(0.0, averaged[i] - threshold);
      SpanMiss& m = miss[spanOf(breaks, u[i])];
      if (averaged[i] > threshold && averaged[i] / threshold > m.ratio) {
        m = {averaged[i], threshold, averaged[i] / threshold};
      }
    }
    // Knots that did not lower the excess error within two rounds are taken back at the end.
    if (fit.iterations == 1 || excess < best.excess) {
      best = {curve, residual, fit.noise, fit.maxAveragedError, excess};
      stalls = 0;
    } else if (++stalls == 2) {
      break;
    }
    if (excess == 0.0 || fit.iterations >= kMaxSolves) {
      break;
    }
    // How much of each miss the fairness causes: the curve moves by `bias` (across itself)
    // when the energy is nearly taken away.
    std::vector<double> bias(factor.size(), 0.0);
    if (energyScale > 0.0) {
      solve(kBiasProbe, probe);
      for (std::size_t i = 0; i < n; ++i) {
        const int k = detail::findSpan(kDegree, curve.knots, count, u[i]);
        detail::basisDerivatives(k, u[i], kDegree, curve.knots, 0, ders);
        Point delta = Point::Zero();
        for (int j = 0; j <= kDegree; ++j) {
          const std::size_t c = static_cast<std::size_t>(k - kDegree) + static_cast<std::size_t>(j);
          delta += ders[0][j] * (probe[c] - curve.controlPoints[c]);
        }
        const double speed2 = tangent[i].squaredNorm();
        if (speed2 > 0.0) {
          delta -= (delta.dot(tangent[i]) / speed2) * tangent[i];
        }
        double& b = bias[spanOf(breaks, u[i])];
        b = std::max(b, delta.norm());
      }
    }
    // A span that misses by more than the noise explains needs freedom: where the fairness causes
    // most of the miss, a lower fairness weight there (the energy's pull falls about with its
    // weight, so by the share of the bias the threshold allows); elsewhere a knot in its middle.
    const int room = options.maxControlPoints - count;
    std::vector<std::pair<double, std::size_t>> toSplit;  // (ratio, span)
    bool lowered = false;
    std::vector<double> next = factor;
    // Noise keeps a floor under the fairness (fitting it would wiggle): the smoothing spline's
    // best weight grows with the noise variance.
    const double relativeNoise = fit.noise / options.tolerance;
    const double floor =
        options.smoothing > 0.0
            ? std::clamp(kNoiseFairness * relativeNoise * relativeNoise *
                             std::pow(options.errorWindow / length, 2 * kEnergyOrder) /
                             options.smoothing,
                         kMinFairness, 1.0)
            : 0.0;
    for (std::size_t j = 0; j < factor.size(); ++j) {
      if (!(miss[j].ratio > 1.0)) {
        continue;
      }
      if (bias[j] > kBiasShare * miss[j].error && factor[j] > std::max(kSplitBelow, floor)) {
        // The energy of the neighbouring spans pulls on this one through the curve's C2
        // continuity: they are lowered as far.
        const double step = std::clamp(0.5 * miss[j].threshold / bias[j], kMinStep, 0.5);
        const double f = std::max(floor, factor[j] * step);
        for (std::size_t r = j > 0 ? j - 1 : 0; r <= std::min(j + 1, factor.size() - 1); ++r) {
          next[r] = std::min(next[r], f);
        }
        lowered = true;
      } else if (breaks[j + 1] - breaks[j] > options.errorWindow) {
        // Halves shorter than half a window: no evidence.
        toSplit.emplace_back(miss[j].ratio, j);
      }
    }
    factor = next;
    std::stable_sort(toSplit.begin(), toSplit.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    int added = 0;
    for (const auto& [ratio, j] : toSplit) {
      if (added >= room) {
        break;
      }
      simple.push_back(0.5 * (breaks[j] + breaks[j + 1]));
      ++added;
    }
    if (added == 0 && !lowered) {
      break;
    }
  }

  if (stalls > 0) {
    curve = best.curve;
    residual = best.residual;
    fit.noise = best.noise;
    fit.maxAveragedError = best.maxAveragedError;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = residual[i].norm();
    fit.maxError = std::max(fit.maxError, e);
    sum += e * e;
  }
  fit.rmsError = std::sqrt(sum / static_cast<double>(n));
  fit.controlPointCount = static_cast<int>(curve.controlPoints.size());
  return fit;
}

template std::vector<int> findCorners(const PolylineN<2>&, const CurveFitOptions&);
template std::vector<int> findCorners(const PolylineN<3>&, const CurveFitOptions&);
template CurveFit<2> fitCurve(const PolylineN<2>&, const CurveFitOptions&);
template CurveFit<3> fitCurve(const PolylineN<3>&, const CurveFitOptions&);

}  // namespace skein::geometry
