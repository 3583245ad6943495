#pragma once
// Ground truth for the 3D curve method tests, built without the code under test: analytic 3D
// curves sampled densely, their projections by view::Camera::project, seeded pixel noise, and
// brute-force distances to the true curve.

#include "skein/geometry/bspline.h"
#include "skein/types.h"
#include "skein/view/camera.h"
#include "support/polyline_distance.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace skein::view::testing {

using Curve3 = std::function<Vec3(double)>;  // u in [0, 1]

// Three quarters of a turn of helix beside the x = 0 plane, about 1 unit across.
inline Curve3 helixPiece() {
  return [](double u) {
    const double t = 1.5 * std::numbers::pi * u;
    return Vec3(0.8 + 0.4 * std::cos(t), -0.5 + 0.8 * u, 0.4 * std::sin(t));
  };
}

// A circular arc (150 degrees, radius 0.6) in a tilted plane, at x > 0.
inline Curve3 tiltedArc() {
  return [](double u) {
    const double a = (-75.0 + 150.0 * u) * std::numbers::pi / 180.0;
    const Vec3 c(1.2, 0.1, -0.1);
    const Vec3 e1 = Vec3(0.3, 0.8, 0.5).normalized();
    const Vec3 e2 = e1.cross(Vec3(0.6, -0.2, 0.7)).normalized();
    return Vec3(c + 0.6 * (std::cos(a) * e1 + std::sin(a) * e2));
  };
}

// An S-curve (one inflection) rising in y and swinging in z, at x > 0.
inline Curve3 sCurve() {
  return [](double u) {
    return Vec3(0.7 + 0.25 * u, -0.6 + 1.2 * u, 0.35 * std::sin(2.0 * std::numbers::pi * u));
  };
}

// n points of f at evenly spaced u in [u0, u1].
inline Polyline3 sample3(const Curve3& f, int n, double u0 = 0.0, double u1 = 1.0) {
  Polyline3 out;
  for (int i = 0; i < n; ++i) {
    out.push_back(f(u0 + (u1 - u0) * i / (n - 1)));
  }
  return out;
}

// The curve mirrored about the plane x = 0.
inline Curve3 mirroredX(const Curve3& f) {
  return [f](double u) {
    const Vec3 p = f(u);
    return Vec3(-p.x(), p.y(), p.z());
  };
}

// The pixel stroke of the curve over [u0, u1], n samples, as camera.project sees it.
inline geometry::Polyline2 strokeOf(const Camera& camera, const Curve3& f, int n, double u0 = 0.0,
                                    double u1 = 1.0) {
  geometry::Polyline2 out;
  for (const Vec3& p : sample3(f, n, u0, u1)) {
    out.push_back(camera.project(p).head<2>());
  }
  return out;
}

// p plus independent N(0, sigma^2) pixel noise on each coordinate (seeded).
inline geometry::Polyline2 noisy(const geometry::Polyline2& p, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  geometry::Polyline2 out = p;
  for (Vec2& v : out) {
    v.x() += noise(rng);
    v.y() += noise(rng);
  }
  return out;
}

// Distance from p to the polyline.
inline double distanceTo(const Vec3& p, const Polyline3& poly) {
  return skein::testing::distanceToPolyline<3>(p, poly);
}

// The largest and RMS distance of points from the true curve (sampled at 4000 points).
struct Error3 {
  double max = 0;
  double rms = 0;
};
inline Error3 errorTo(const Polyline3& points, const Curve3& truth) {
  const skein::testing::PolylineDistance<3> toTruth(sample3(truth, 4000));
  Error3 e;
  double sum = 0;
  for (const Vec3& p : points) {
    const double d = toTruth.to(p);
    e.max = std::max(e.max, d);
    sum += d * d;
  }
  e.rms = points.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(points.size()));
  return e;
}

// The curve's size: the diagonal of its bounding box.
inline double sizeOf(const Curve3& f) {
  const Polyline3 dense = sample3(f, 2000);
  Vec3 lo = dense.front();
  Vec3 hi = dense.front();
  for (const Vec3& p : dense) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

// A 1280 x 800 camera looking at the origin from `eye` (perspective, 40 degrees).
inline Camera perspectiveFrom(const Vec3& eye) {
  return Camera::lookAt(eye, Vec3::Zero(), Vec3::UnitY(), 40.0, 1280, 800);
}

// The same view direction, orthographic, 3 units high.
inline Camera orthographicFrom(const Vec3& eye) {
  Camera c = perspectiveFrom(eye);
  c.projection = Projection::Orthographic;
  c.orthoHeight = 3.0;
  c.validate();
  return c;
}

}  // namespace skein::view::testing
