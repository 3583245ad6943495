#include "skein/io/svg_export.h"

#include "skein/error.h"
#include "skein/geometry/bspline.h"
#include "skein/io/atomic_file.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/sketchbook/sketchbook.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

namespace skein::io {
namespace {

using Bezier = std::array<Vec2, 4>;

// A number as written: enough digits to reproduce a double closely, no trailing noise.
std::string num(double v) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.12g", v == 0.0 ? 0.0 : v);
  return buffer.data();
}

Vec2 onPage(const Vec3& world) {
  return {world.x(), -world.y()};  // SVG's y points down
}

// The curve as cubic Béziers in SVG coordinates.
std::vector<Bezier> beziersOf(const document::Curve& c) {
  std::vector<Bezier> out;
  if (const auto* spline = c.data.get<tools::ink::WorldSpline>(tools::ink::kSplineKey)) {
    for (const geometry::CubicBezier<3>& b : geometry::toCubicBeziers(spline->spline)) {
      out.push_back(
          {onPage(b.points[0]), onPage(b.points[1]), onPage(b.points[2]), onPage(b.points[3])});
    }
    return out;
  }
  std::vector<Vec3> points = c.points;
  if (c.closed && points.size() > 2) {
    points.push_back(points.front());
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 a = onPage(points[i]);
    const Vec2 b = onPage(points[i + 1]);
    out.push_back({a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b});
  }
  return out;
}

// The drawn width in page units: nominal pixels x mean pressure x the pixel size of each stroke's
// camera at the curve, averaged over the strokes.
double widthOf(const document::Curve& c, const SvgOptions& options) {
  double sum = 0.0;
  int n = 0;
  for (const document::DrawnStroke& s : c.strokes) {
    if (s.stroke.points.empty()) {
      continue;
    }
    const double pressure = s.stroke.meanPressure();
    const double pixel = s.camera.pixelSizeAt(s.camera.viewDepth(c.points.front()));
    sum += options.nominalWidthPx * pressure * pixel;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

}  // namespace

std::string pageSvg(const document::Document& doc, int page, const SvgOptions& options) {
  const tools::sketchbook::Sketchbook book = tools::sketchbook::sketchbookOf(doc);
  if (book.position(page) < 0) {
    std::string pages;
    for (int p : book.pages) {
      pages += (pages.empty() ? "" : ", ") + std::to_string(p);
    }
    throw InputError("page " + std::to_string(page) +
                     ": no such page; the sketchbook's pages are " + pages);
  }
  const std::vector<const document::Curve*> curves = tools::sketchbook::pageCurves(doc, page);
  if (curves.empty()) {
    throw InputError("page " + std::to_string(page) + ": the page has no curves to export");
  }
  struct Path {
    const document::Curve* curve;
    std::vector<Bezier> beziers;
    double width;
  };
  std::vector<Path> paths;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  double widest = 0.0;
  for (const document::Curve* c : curves) {
    Path p{c, beziersOf(*c), widthOf(*c, options)};
    for (const Bezier& b : p.beziers) {
      for (const Vec2& v : b) {  // the hull holds the curve
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    }
    widest = std::max(widest, p.width);
    if (!p.beziers.empty()) {
      paths.push_back(std::move(p));
    }
  }
  const Vec2 size = hi - lo;
  const double margin = std::max(options.marginFraction * std::max(size.x(), size.y()), widest);
  const Vec2 origin = lo - Vec2::Constant(margin > 0.0 ? margin : 1.0);
  const Vec2 extent = size + Vec2::Constant(2.0 * (margin > 0.0 ? margin : 1.0));
  // Shown at the scale the first stroke was drawn at: one page unit = 1 / pixel size pixels.
  const document::Curve& first = *paths.front().curve;
  double pxPerUnit = 100.0;
  if (!first.strokes.empty()) {
    const view::Camera& cam = first.strokes.front().camera;
    pxPerUnit = 1.0 / cam.pixelSizeAt(cam.viewDepth(first.points.front()));
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << R"(<svg xmlns="http://www.w3.org/2000/svg" version="1.1" viewBox=")" << num(origin.x())
      << ' ' << num(origin.y()) << ' ' << num(extent.x()) << ' ' << num(extent.y()) << "\" width=\""
      << num(extent.x() * pxPerUnit) << "\" height=\"" << num(extent.y() * pxPerUnit) << "\">\n"
      << "  <!-- Skein sketchbook page " << page << ", " << paths.size()
      << " curves; page units, svg y = -page y -->\n"
      << "  <g fill=\"none\" stroke=\"#171f42\" stroke-linecap=\"round\" "
         "stroke-linejoin=\"round\">\n";
  for (const Path& p : paths) {
    out << "    <path id=\"" << p.curve->id << "\" stroke-width=\"" << num(p.width) << "\" d=\"M "
        << num(p.beziers.front()[0].x()) << ' ' << num(p.beziers.front()[0].y());
    for (const Bezier& b : p.beziers) {
      out << " C";
      for (std::size_t k = 1; k < 4; ++k) {
        out << ' ' << num(b[k].x()) << ' ' << num(b[k].y());
      }
    }
    out << (p.curve->closed ? " Z\"/>\n" : "\"/>\n");
  }
  out << "  </g>\n</svg>\n";
  return out.str();
}

void writePageSvgFile(const document::Document& doc, int page, const std::filesystem::path& path,
                      const SvgOptions& options) {
  writeFileAtomically(path, pageSvg(doc, page, options));
}

}  // namespace skein::io
