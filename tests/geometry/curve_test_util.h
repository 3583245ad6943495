#pragma once
// Ground truth for the curve tests, built without the code under test: analytic curves sampled
// densely, seeded Gaussian noise, and exact distances to polylines.

#include "skein/geometry/bspline.h"
#include "support/polyline_distance.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace skein::geometry::testing {

// n points of f at evenly spaced u in [u0, u1].
inline Polyline2 sampled(const std::function<Vec2(double)>& f, double u0, double u1, int n) {
  Polyline2 out;
  for (int i = 0; i < n; ++i) {
    out.push_back(f(u0 + (u1 - u0) * i / (n - 1)));
  }
  return out;
}

// The arc of radius r about c from angle a0 to a1 (radians).
inline std::function<Vec2(double)> arc(Vec2 c, double r, double a0, double a1) {
  return [=](double u) {
    const double a = a0 + (a1 - a0) * u;
    return Vec2(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  };
}

// A polyline through the given corners at evenly spaced samples along each leg, n samples a leg.
inline Polyline2 legs(const std::vector<Vec2>& corners, int n) {
  Polyline2 out;
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    for (int i = 0; i < n; ++i) {
      out.push_back(corners[k] + (corners[k + 1] - corners[k]) * i / n);
    }
  }
  out.push_back(corners.back());
  return out;
}

// p plus independent N(0, sigma^2) noise on each coordinate (seeded, so deterministic).
inline Polyline2 noisy(const Polyline2& p, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  Polyline2 out = p;
  for (Vec2& v : out) {
    v.x() += noise(rng);
    v.y() += noise(rng);
  }
  return out;
}

// The distance from p to the polyline.
template <int Dim>
double distanceTo(const VecN<Dim>& p, const PolylineN<Dim>& poly) {
  return skein::testing::distanceToPolyline(p, poly);
}

// RMS and max distance of the curve's points (n evenly spaced parameters) from the polyline.
struct Deviation {
  double rms = 0;
  double max = 0;
};
template <int Dim>
Deviation deviation(const BSpline<Dim>& curve, const PolylineN<Dim>& truth, int n = 800) {
  const skein::testing::PolylineDistance<Dim> toTruth(truth);
  Deviation d;
  double sum = 0;
  for (const VecN<Dim>& p : curve.sample(n)) {
    const double e = toTruth.to(p);
    sum += e * e;
    d.max = std::max(d.max, e);
  }
  d.rms = std::sqrt(sum / n);
  return d;
}

// The largest distance from a point of the polyline to the curve (dense samples): the curve
// covers all of the polyline when it is small.
template <int Dim>
double coverageGap(const BSpline<Dim>& curve, const PolylineN<Dim>& truth) {
  const skein::testing::PolylineDistance<Dim> toCurve(curve.sample(2000));
  double worst = 0;
  for (const VecN<Dim>& p : truth) {
    worst = std::max(worst, toCurve.to(p));
  }
  return worst;
}

// Signed curvature of a 2D curve at n evenly spaced parameters, from its derivatives.
inline std::vector<double> curvature(const BSpline2& c, int n) {
  std::vector<double> k;
  for (int i = 0; i < n; ++i) {
    const double t = c.startParameter() + (c.endParameter() - c.startParameter()) * (i + 0.5) / n;
    const auto d = c.derivatives(t, 2);
    k.push_back((d[1].x() * d[2].y() - d[1].y() * d[2].x()) / std::pow(d[1].norm(), 3));
  }
  return k;
}

// Signed curvature of a dense polyline at its interior vertices (turning angle / mean edge).
inline std::vector<double> curvature(const Polyline2& p) {
  std::vector<double> k;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec2 a = p[i] - p[i - 1];
    const Vec2 b = p[i + 1] - p[i];
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    k.push_back(turn / (0.5 * (a.norm() + b.norm())));
  }
  return k;
}

// Sum of |k[i+1] - k[i]|: the total variation of curvature.
inline double totalVariation(const std::vector<double>& k) {
  double tv = 0;
  for (std::size_t i = 1; i < k.size(); ++i) {
    tv += std::abs(k[i] - k[i - 1]);
  }
  return tv;
}

// The sign changes of k between lobes (runs of one sign) whose largest |k| reaches minPeak;
// weaker lobes are merged into their neighbours (a curvature wiggle that small is far below a
// pixel).
inline int lobeSignChanges(const std::vector<double>& k, double minPeak) {
  std::vector<int> signs;  // of the strong lobes, in order
  std::size_t i = 0;
  while (i < k.size()) {
    std::size_t j = i;
    double peak = 0;
    while (j < k.size() && (k[j] > 0) == (k[i] > 0)) {
      peak = std::max(peak, std::abs(k[j]));
      ++j;
    }
    if (peak >= minPeak && (signs.empty() || signs.back() != (k[i] > 0 ? 1 : -1))) {
      signs.push_back(k[i] > 0 ? 1 : -1);
    }
    i = j;
  }
  return signs.empty() ? 0 : static_cast<int>(signs.size()) - 1;
}

inline int signChanges(const std::vector<double>& k) {
  int changes = 0;
  for (std::size_t i = 1; i < k.size(); ++i) {
    changes += (k[i] > 0) != (k[i - 1] > 0) ? 1 : 0;
  }
  return changes;
}

}  // namespace skein::geometry::testing
