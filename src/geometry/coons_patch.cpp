#include "skein/geometry/coons_patch.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"

#include <algorithm>
#include <string>

namespace skein::geometry {
namespace {

// `count` samples of `side` at equal arc length, bent linearly along its arc length so that it
// starts at `start` and ends at `end`.
std::vector<Vec3> resampleSide(const Polyline3& side, const Vec3& start, const Vec3& end,
                               int count) {
  const std::vector<double> arc = cumulativeArcLength<3>(side);
  const double length = arc.back();
  const Vec3 startShift = start - side.front();
  const Vec3 endShift = end - side.back();
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(count - 1);
    if (k == 0) {
      out.push_back(start);
    } else if (k == count - 1) {
      out.push_back(end);
    } else {
      out.emplace_back(pointAtArcLength<3>(side, arc, t * length) + (1.0 - t) * startShift +
                       t * endShift);
    }
  }
  return out;
}

void checkSide(const Polyline3& side, std::size_t k) {
  const std::string name = "coons patch side " + std::to_string(k);
  if (side.size() < 2) {
    throw InputError(name + ": expected at least 2 points, found " + std::to_string(side.size()));
  }
  for (std::size_t i = 0; i < side.size(); ++i) {
    if (!allFinite(side[i])) {
      throw InputError(name + ": point " + std::to_string(i) + " is not finite");
    }
  }
  if (cumulativeArcLength<3>(side).back() <= 0.0) {
    throw InputError(name + ": expected a positive length, found 0");
  }
}

}  // namespace

std::vector<Vec3i> gridTriangles(const std::vector<Vec3>& vertices, int rows, int columns) {
  const auto index = [columns](int i, int j) { return i * columns + j; };
  const auto distinct = [&vertices](int a, int b, int c) {
    const Vec3& pa = vertices[static_cast<std::size_t>(a)];
    const Vec3& pb = vertices[static_cast<std::size_t>(b)];
    const Vec3& pc = vertices[static_cast<std::size_t>(c)];
    return pa != pb && pb != pc && pc != pa;
  };
  std::vector<Vec3i> out;
  for (int i = 0; i + 1 < rows; ++i) {
    for (int j = 0; j + 1 < columns; ++j) {
      const int a = index(i, j);
      const int b = index(i, j + 1);
      const int c = index(i + 1, j + 1);
      const int d = index(i + 1, j);
      if (distinct(a, b, c)) {
        out.emplace_back(a, b, c);
      }
      if (distinct(a, c, d)) {
        out.emplace_back(a, c, d);
      }
    }
  }
  return out;
}

PatchMesh coonsPatch(const std::vector<Polyline3>& sides, const PatchResolution& resolution) {
  const std::size_t n = sides.size();
  if (n != 3 && n != 4) {
    throw InputError("coons patch: expected 3 or 4 sides, found " + std::to_string(n));
  }
  if (resolution.rows < 2 || resolution.columns < 2) {
    throw InputError("coons patch resolution: expected at least 2 x 2, found " +
                     std::to_string(resolution.rows) + " x " + std::to_string(resolution.columns));
  }
  for (std::size_t k = 0; k < n; ++k) {
    checkSide(sides[k], k);
  }
  // Corner k is where side k starts: the mean of that start and the end of the side before it.
  std::vector<Vec3> corner(n);
  for (std::size_t k = 0; k < n; ++k) {
    corner[k] = 0.5 * (sides[k].front() + sides[(k + n - 1) % n].back());
  }
  const int rows = resolution.rows;
  const int cols = resolution.columns;
  // The four boundary functions: bottom B(u), top T(u) (both u = 0..1 left to right), left L(v)
  // and right R(v) (both v = 0..1 bottom to top).
  const std::vector<Vec3> bottom = resampleSide(sides[0], corner[0], corner[1], cols);
  const std::vector<Vec3> right = resampleSide(sides[1], corner[1], corner[2 % n], rows);
  std::vector<Vec3> top;
  std::vector<Vec3> left;
  if (n == 4) {
    top = resampleSide(sides[2], corner[2], corner[3], cols);
    std::reverse(top.begin(), top.end());
    left = resampleSide(sides[3], corner[3], corner[0], rows);
    std::reverse(left.begin(), left.end());
  } else {
    top = resampleSide(sides[2], corner[2], corner[0], cols);
    std::reverse(top.begin(), top.end());
    left.assign(static_cast<std::size_t>(rows), corner[0]);
  }
  const Vec3& p00 = bottom.front();
  const Vec3& p10 = bottom.back();
  const Vec3& p01 = top.front();
  const Vec3& p11 = top.back();

  PatchMesh out;
  out.rows = rows;
  out.columns = cols;
  out.vertices.reserve(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int i = 0; i < rows; ++i) {
    const double v = static_cast<double>(i) / static_cast<double>(rows - 1);
    const auto ui = static_cast<std::size_t>(i);
    for (int j = 0; j < cols; ++j) {
      const double u = static_cast<double>(j) / static_cast<double>(cols - 1);
      const auto uj = static_cast<std::size_t>(j);
      // The boundary samples themselves on the boundary, so the patch reproduces them exactly.
      if (i == 0) {
        out.vertices.push_back(bottom[uj]);
      } else if (i == rows - 1) {
        out.vertices.push_back(top[uj]);
      } else if (j == 0) {
        out.vertices.push_back(left[ui]);
      } else if (j == cols - 1) {
        out.vertices.push_back(right[ui]);
      } else {
        const Vec3 ruled =
            (1.0 - v) * bottom[uj] + v * top[uj] + (1.0 - u) * left[ui] + u * right[ui];
        const Vec3 bilinear =
            (1.0 - u) * (1.0 - v) * p00 + u * (1.0 - v) * p10 + (1.0 - u) * v * p01 + u * v * p11;
        out.vertices.emplace_back(ruled - bilinear);
      }
    }
  }
  out.triangles = gridTriangles(out.vertices, rows, cols);
  return out;
}

}  // namespace skein::geometry
