#pragma once
// Bilinearly blended Coons patches bounded by 3 or 4 polylines, tessellated on a structured grid
// (SecondSkin section 4.1.1 and 4.2: loop curves become 3- and 4-sided Coons patches).

#include "skein/types.h"

#include <cstddef>
#include <vector>

namespace skein::geometry {

// How finely a patch is tessellated: samples along v (rows) and along u (columns), each >= 2.
struct PatchResolution {
  int rows = 17;     // samples from side 0 towards the opposite side (v direction)
  int columns = 17;  // samples along side 0 (u direction)
};

// A tessellated patch: a row-major grid (vertex (i, j) = vertices[i * columns + j]) and its
// triangles, counter-clockwise about du x dv (u along columns, v along rows). Triangles with two
// coincident corners (the collapsed side of a 3-sided patch) are left out.
struct PatchMesh {
  std::vector<Vec3> vertices;
  std::vector<Vec3i> triangles;
  int rows = 0;
  int columns = 0;

  const Vec3& at(int i, int j) const {
    return vertices[static_cast<std::size_t>(i) * static_cast<std::size_t>(columns) +
                    static_cast<std::size_t>(j)];
  }
};

// The triangles of a row-major grid of rows x columns vertices, two per cell, counter-clockwise
// about du x dv (u along columns, v along rows); a triangle with two corners at the same position
// is left out.
std::vector<Vec3i> gridTriangles(const std::vector<Vec3>& vertices, int rows, int columns);

// The Coons patch of a closed loop of 3 or 4 sides, each a world polyline of >= 2 points, given
// head to tail (side k ends where side k+1 starts, the last where the first starts; ends further
// apart are met halfway: each side is bent linearly along its arc length onto the mean corner).
// Each side is resampled by arc length. 4 sides: row 0 is side 0 (u from 0 to 1), column
// `columns - 1` is side 1 (v from 0 to 1), row `rows - 1` is side 2 reversed, column 0 is side 3
// reversed. 3 sides: as 4 with side 3 collapsed to the corner where side 0 starts (column 0 is
// that point). Throws InputError for another number of sides, a side with fewer than 2 points, a
// non-finite point, a side of zero length, or a resolution below 2.
PatchMesh coonsPatch(const std::vector<Polyline3>& sides, const PatchResolution& resolution);

}  // namespace skein::geometry
