#pragma once
// Which skip curve's on segment lies under a pixel (Skippy Fig. 11: a click on the curve, or on
// the geometry covering it, cycles that segment's depths with skip_depth).

#include "skein/document/document.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <optional>

namespace skein::tools::skip {

// An on segment of a skip curve found on the screen.
struct SegmentPick {
  document::Id curve;
  int segment = -1;         // the on segment (SkipCurveRecord's index)
  double distancePx = 0.0;  // from the pixel to the curve's drawn polyline
};

// The on segment with more than one depth whose part of a skip curve (of a visible layer) passes
// nearest to `pixel` (viewport pixels of `camera`) on the screen, within `radiusPx` (> 0), in
// front of the geometry or behind it (depth is not tested: the geometry covering a segment picks
// it). Ties go to the curve nearer the camera. Nullopt when no such segment is that close.
std::optional<SegmentPick> pickSegment(const document::Document& document,
                                       const view::Camera& camera, const Vec2& pixel,
                                       double radiusPx = 10.0);

}  // namespace skein::tools::skip
