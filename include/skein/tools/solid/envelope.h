#pragma once
// Envelopment (SecondSkin section 4.1.1, Fig. 8, the armband): a loop with two non-adjacent
// shell contour curves wraps around the base geometry. Its back loop reflects the other curves
// about the average plane of the contours' four end points, puts each reflected point as far from
// the back-facing geometry as its front counterpart is from the front, and joins them to the
// contours' ends; the front and back Coons patches make one band around the geometry.

#include "skein/geometry/coons_patch.h"
#include "skein/geometry/plane.h"
#include "skein/tools/solid/swept_volume.h"
#include "skein/types.h"

#include <array>
#include <optional>
#include <vector>

namespace skein::tools::solid {

// The back of an enveloping loop: the reflection plane and the two back curves.
struct BackLoop {
  geometry::Plane plane;  // the least-squares plane of the contours' four end points
  Polyline3 backA;        // the reflection of front side 1, with front side 1's end points
  Polyline3 backB;        // the reflection of front side 3, with front side 3's end points
};

// The back loop of the front loop `front` = {contour, side A, contour, side B} (head to tail,
// world polylines of >= 2 points). With `closest` (closest points on the base geometry), every
// reflected point q of a front point p is moved to closest(q) + |p - closest(p)| along the
// direction from closest(q) to q (or the reflected direction from closest(p) to p when q is on
// the wrong side); without it the reflection stays. The displacement of the two end points
// back onto the front side's ends is spread linearly along the arc length. Throws InputError
// when a side has fewer than 2 points or the four end points are not finite.
BackLoop backLoop(const std::array<Polyline3, 4>& front, const std::optional<Footprint>& closest);

// The band of the front and back Coons patches, one structured grid: rows 0 .. r-1 the front
// patch of {contour, A, contour, B} (row 0 along the first contour), then the back patch's rows
// r-2 .. 0, so that the last row is the first again (a seam of duplicated vertices) and the
// triangles face one way all around. 2 r - 1 rows x c columns.
geometry::PatchMesh envelopeBand(const std::array<Polyline3, 4>& front, const BackLoop& back,
                                 const geometry::PatchResolution& resolution);

}  // namespace skein::tools::solid
