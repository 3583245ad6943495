#pragma once
// Exact distances between points and polylines, for ground-truth checks in tests (built without
// the code under test): one point by brute force, many points through a grid of the polyline's
// segments (the same distances, found without trying every segment for every point).

#include "skein/geometry/bspline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace skein::testing {

// The distance from p to the segment ab.
template <int Dim>
double distanceToSegment(const geometry::VecN<Dim>& p, const geometry::VecN<Dim>& a,
                         const geometry::VecN<Dim>& b) {
  const geometry::VecN<Dim> ab = b - a;
  const double len2 = ab.squaredNorm();
  const double f = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + f * ab)).norm();
}

// The distance from p to the polyline (infinity when it has fewer than 2 points), trying every
// segment.
template <int Dim>
double distanceToPolyline(const geometry::VecN<Dim>& p, const geometry::PolylineN<Dim>& poly) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    best = std::min(best, distanceToSegment<Dim>(p, poly[i], poly[i + 1]));
  }
  return best;
}

// Distances from many points to one polyline, exactly those of distanceToPolyline: each segment
// is listed in every cell of a uniform grid that its bounding box overlaps (one overlapping more
// than kMaxCells is tried for every query instead), and a query visits
// the cells in rings of growing Chebyshev radius r around the cell nearest to it, stopping once
// the best distance found is at most r cell sizes (a segment not met yet has its nearest point
// in a cell of ring r + 1 or beyond, at least r cell sizes away along some axis).
template <int Dim>
class PolylineDistance {
 public:
  // Finite points; fewer than 2 give infinity for every query.
  explicit PolylineDistance(geometry::PolylineN<Dim> poly) : poly_(std::move(poly)) {
    if (poly_.size() < 2) {
      return;
    }
    lo_ = poly_[0];
    geometry::VecN<Dim> hi = poly_[0];
    double length = 0.0;
    for (std::size_t i = 0; i < poly_.size(); ++i) {
      lo_ = lo_.cwiseMin(poly_[i]);
      hi = hi.cwiseMax(poly_[i]);
      if (i > 0) {
        length += (poly_[i] - poly_[i - 1]).norm();
      }
    }
    const auto segments = static_cast<double>(poly_.size() - 1);
    // About as many cells as segments along the curve's length, never more than 4 a segment
    // over the bounding box.
    double volume = 1.0;
    for (int a = 0; a < Dim; ++a) {
      volume *= std::max(hi[a] - lo_[a], length / segments);
    }
    cell_ = std::max({length / segments, std::pow(volume / (4.0 * segments), 1.0 / Dim),
                      std::numeric_limits<double>::min()});
    std::size_t cells = 1;
    for (int a = 0; a < Dim; ++a) {
      size_[a] = static_cast<int>(std::floor((hi[a] - lo_[a]) / cell_)) + 1;
      cells *= static_cast<std::size_t>(size_[a]);
    }
    start_.assign(cells + 1, 0);
    // Two passes: count the segments of each cell, then list them.
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
      if (pass == 1) {
        segments_.resize(start_.back());
      }
      for (std::size_t i = 0; i + 1 < poly_.size(); ++i) {
        const Cell a = cellOf(poly_[i].cwiseMin(poly_[i + 1]));
        const Cell b = cellOf(poly_[i].cwiseMax(poly_[i + 1]));
        double covered = 1.0;
        for (int d = 0; d < Dim; ++d) {
          covered *= b[d] - a[d] + 1;
        }
        if (covered > kMaxCells) {
          if (pass == 0) {
            long_.push_back(i);
          }
          continue;
        }
        forEachCellIn(a, b, [&](const Cell& c) {
          const std::size_t k = indexOf(c);
          if (pass == 0) {
            ++start_[k + 1];
          } else {
            segments_[next[k]++] = i;
          }
        });
      }
      if (pass == 0) {
        for (std::size_t k = 0; k < cells; ++k) {
          start_[k + 1] += start_[k];
        }
      }
    }
  }

  // The distance from p (finite) to the polyline.
  double to(const geometry::VecN<Dim>& p) const {
    double best = std::numeric_limits<double>::infinity();
    if (poly_.size() < 2) {
      return best;
    }
    for (const std::size_t i : long_) {
      best = std::min(best, distanceToSegment<Dim>(p, poly_[i], poly_[i + 1]));
    }
    const Cell centre = cellOf(p);
    int reach = 0;  // the largest ring that holds a cell of the grid
    for (int a = 0; a < Dim; ++a) {
      reach = std::max({reach, centre[a], size_[a] - 1 - centre[a]});
    }
    for (int r = 0; r <= reach; ++r) {
      Cell lo;
      Cell hi;
      for (int a = 0; a < Dim; ++a) {
        lo[a] = std::max(centre[a] - r, 0);
        hi[a] = std::min(centre[a] + r, size_[a] - 1);
      }
      forEachCellIn(lo, hi, [&](const Cell& c) {
        int ring = 0;
        for (int a = 0; a < Dim; ++a) {
          ring = std::max(ring, std::abs(c[a] - centre[a]));
        }
        if (ring != r) {
          return;  // an inner ring's cell, visited already
        }
        const std::size_t k = indexOf(c);
        for (std::size_t s = start_[k]; s < start_[k + 1]; ++s) {
          const std::size_t i = segments_[s];
          best = std::min(best, distanceToSegment<Dim>(p, poly_[i], poly_[i + 1]));
        }
      });
      if (best <= r * cell_) {
        break;
      }
    }
    return best;
  }

 private:
  using Cell = std::array<int, Dim>;
  static constexpr double kMaxCells = 64;  // a segment over more cells than this is "long"

  // The grid cell of p, clamped into the grid.
  Cell cellOf(const geometry::VecN<Dim>& p) const {
    Cell c;
    for (int a = 0; a < Dim; ++a) {
      const double u = std::floor((p[a] - lo_[a]) / cell_);
      c[a] = static_cast<int>(std::clamp(u, 0.0, static_cast<double>(size_[a] - 1)));
    }
    return c;
  }
  std::size_t indexOf(const Cell& c) const {
    std::size_t k = 0;
    for (int a = Dim - 1; a >= 0; --a) {
      k = k * static_cast<std::size_t>(size_[a]) + static_cast<std::size_t>(c[a]);
    }
    return k;
  }
  // Calls f on every cell c with lo <= c <= hi (each axis).
  template <typename F>
  static void forEachCellIn(const Cell& lo, const Cell& hi, F&& f) {
    Cell c = lo;
    while (true) {
      f(c);
      int a = 0;
      while (a < Dim && c[a] == hi[a]) {
        c[a] = lo[a];
        ++a;
      }
      if (a == Dim) {
        return;
      }
      ++c[a];
    }
  }

  geometry::PolylineN<Dim> poly_;
  geometry::VecN<Dim> lo_ = geometry::VecN<Dim>::Zero();  // the grid's lowest corner
  double cell_ = 1.0;                                     // the cells' side
  Cell size_{};                                           // cells along each axis
  std::vector<std::size_t> start_;     // cell k's segments: segments_[start_[k] .. start_[k+1])
  std::vector<std::size_t> segments_;  // segment i joins poly_[i] and poly_[i + 1]
  std::vector<std::size_t> long_;      // segments tried for every query
};

// The largest distance from a point of `a` to the polyline `b`.
template <int Dim>
double farthestFrom(const geometry::PolylineN<Dim>& a, const geometry::PolylineN<Dim>& b) {
  const PolylineDistance<Dim> toB(b);
  double worst = 0.0;
  for (const geometry::VecN<Dim>& p : a) {
    worst = std::max(worst, toB.to(p));
  }
  return worst;
}

// The root mean square distance from the points of `a` (not empty) to the polyline `b`.
template <int Dim>
double rmsFrom(const geometry::PolylineN<Dim>& a, const geometry::PolylineN<Dim>& b) {
  const PolylineDistance<Dim> toB(b);
  double sum = 0.0;
  for (const geometry::VecN<Dim>& p : a) {
    const double d = toB.to(p);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace skein::testing
