#include "skein/geometry/loop_corners.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

namespace skein::geometry {
namespace {

double triangleArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal) {
  // The area of the projection onto the plane: |n . ((b - a) x (c - a))| / 2.
  return 0.5 * std::abs(normal.dot((b - a).cross(c - a)));
}

// The pieces of `curve` between arc lengths s0 < s1, with the exact points at both ends.
Polyline3 piece(const Polyline3& curve, const std::vector<double>& arc, double s0, double s1) {
  Polyline3 out;
  out.push_back(pointAtArcLength<3>(curve, arc, s0));
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (arc[i] > s0 && arc[i] < s1) {
      out.push_back(curve[i]);
    }
  }
  out.push_back(pointAtArcLength<3>(curve, arc, s1));
  return out;
}

// `curve` cut into `count` pieces of equal arc length.
std::vector<Polyline3> split(const Polyline3& curve, int count) {
  const std::vector<double> arc = cumulativeArcLength<3>(curve);
  const double length = arc.back();
  std::vector<Polyline3> out;
  for (int k = 0; k < count; ++k) {
    out.push_back(piece(curve, arc, length * k / count, length * (k + 1) / count));
  }
  return out;
}

}  // namespace

double footprintArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                     const Vec3& normal) {
  const double first = triangleArea(a, b, c, normal) + triangleArea(a, c, d, normal);
  const double second = triangleArea(a, b, d, normal) + triangleArea(b, c, d, normal);
  return std::max(first, second);
}

Vec3 bestFitNormal(const std::vector<Vec3>& points) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) {
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  Mat3 covariance = Mat3::Zero();
  for (const Vec3& p : points) {
    covariance += (p - mean) * (p - mean).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance);
  Vec3 n = solver.eigenvectors().col(0).normalized();  // eigenvalues ascending
  if (!allFinite(n) || n.norm() < 0.5) {
    return Vec3::UnitZ();
  }
  constexpr double kEps = 1e-12;
  const double sign = std::abs(n.z()) > kEps ? n.z() : std::abs(n.y()) > kEps ? n.y() : n.x();
  return sign < 0.0 ? Vec3(-n) : n;
}

std::array<std::size_t, 4> largestFootprintCorners(const std::vector<Vec3>& junctions,
                                                   const Vec3& normal) {
  const std::size_t n = junctions.size();
  std::array<std::size_t, 4> best = {0, 1, 2, 3};
  double bestArea = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        for (std::size_t l = k + 1; l < n; ++l) {
          const double area =
              footprintArea(junctions[i], junctions[j], junctions[k], junctions[l], normal);
          if (area > bestArea) {
            bestArea = area;
            best = {i, j, k, l};
          }
        }
      }
    }
  }
  return best;
}

std::vector<Polyline3> loopSides(const std::vector<Polyline3>& curves,
                                 const std::optional<Vec3>& normal) {
  if (curves.empty()) {
    throw InputError("loop: expected at least 1 curve, found none");
  }
  for (std::size_t k = 0; k < curves.size(); ++k) {
    if (curves[k].size() < 2 || cumulativeArcLength<3>(curves[k]).back() <= 0.0) {
      throw InputError("loop curve " + std::to_string(k) +
                       ": expected at least 2 points and a positive length");
    }
  }
  const std::size_t n = curves.size();
  if (n == 1) {
    return split(curves[0], 4);
  }
  if (n == 2) {
    std::vector<Polyline3> out = split(curves[0], 2);
    for (Polyline3& p : split(curves[1], 2)) {
      out.push_back(std::move(p));
    }
    return out;
  }
  if (n <= 4) {
    return curves;
  }
  std::vector<Vec3> junctions;
  std::vector<Vec3> all;
  for (const Polyline3& c : curves) {
    junctions.push_back(c.front());
    all.insert(all.end(), c.begin(), c.end());
  }
  const Vec3 plane = normal ? normal->normalized() : bestFitNormal(all);
  const std::array<std::size_t, 4> corner = largestFootprintCorners(junctions, plane);
  std::vector<Polyline3> out;
  for (std::size_t s = 0; s < 4; ++s) {
    const std::size_t from = corner[s];
    const std::size_t to = s + 1 < 4 ? corner[s + 1] : corner[0] + n;
    Polyline3 side;
    for (std::size_t c = from; c < to; ++c) {
      const Polyline3& curve = curves[c % n];
      side.insert(side.end(), side.empty() ? curve.begin() : curve.begin() + 1, curve.end());
    }
    out.push_back(std::move(side));
  }
  return out;
}

}  // namespace skein::geometry
