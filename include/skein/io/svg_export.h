#pragma once
// SVG export of a sketchbook page: each curve of the page as one <path> of cubic Béziers ("M x y
// C x1 y1 x2 y2 x y ..."), from the curve's B-spline when it has one (ink.spline, exactly) or
// from its polyline (each segment a straight cubic). Coordinates are page units (world x, y; the
// page is the plane z = 0 seen from above), with SVG's y pointing down: svg (x, y) = page (x, -y).
// A path's stroke-width is the width its strokes were drawn with: nominalWidthPx x their mean pen
// pressure, in page units at the scale of the camera they were drawn in (see docs/formats.md).
#include "skein/document/document.h"

#include <filesystem>
#include <string>

namespace skein::io {

struct SvgOptions {
  double nominalWidthPx = 3.0;   // a full-pressure stroke's width on screen (the renderer's)
  double marginFraction = 0.05;  // margin around the curves, a fraction of the larger extent
};

// The SVG document of sketchbook page `page`. Throws InputError when the book has no such page
// (listing its pages) or the page has no curves.
std::string pageSvg(const document::Document& doc, int page, const SvgOptions& options = {});

// As above, to a file, atomically; throws Error naming it on failure.
void writePageSvgFile(const document::Document& doc, int page, const std::filesystem::path& path,
                      const SvgOptions& options = {});

}  // namespace skein::io
