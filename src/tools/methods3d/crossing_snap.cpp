#include "skein/tools/methods3d/crossing_snap.h"

#include "skein/geometry/bounding_box.h"
#include "skein/geometry/curve_end_pull.h"
#include "skein/geometry/surface_crossings.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/sketchbook/sketchbook.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

namespace skein::tools::methods3d {
namespace {

double sizeOf(const Polyline3& points) {
  geometry::BoundingBox box;
  for (const Vec3& p : points) {
    box.extend(p);
  }
  return box.empty() ? 0.0 : box.diagonal();
}

double lengthOf(const Polyline3& points) {
  double sum = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    sum += (points[i] - points[i - 1]).norm();
  }
  return sum;
}

// The document's curves on the current page that the surface may cross: their polylines and ids.
template <typename OnSurface>
void candidateCurves(const document::Document& doc, const document::Id* generator,
                     const OnSurface& onSurface, std::vector<Polyline3>& polylines,
                     std::vector<const document::Id*>& ids) {
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      if ((generator != nullptr && c.id == *generator) || c.points.size() < 2 ||
          !sketchbook::onCurrentPage(doc, c) || onSurface(c.points)) {
        continue;
      }
      polylines.push_back(c.points);
      ids.push_back(&c.id);
    }
  }
}

// Whether the curve stays within `tol` of the surface (`distanceTo`) from the crossing on its
// segment `i` at `point` over arc length `window` forwards or backwards (or to its end).
template <typename DistanceTo>
bool runsAlong(const Polyline3& poly, std::size_t i, const Vec3& point, double window, double tol,
               const DistanceTo& distanceTo) {
  const auto stays = [&](bool forward) {
    double arc = 0.0;
    Vec3 previous = point;
    for (std::size_t k = forward ? i + 1 : i; k < poly.size(); k = forward ? k + 1 : k - 1) {
      if (distanceTo(poly[k]) > tol) {
        return false;
      }
      arc += (poly[k] - previous).norm();
      previous = poly[k];
      if (arc >= window || (!forward && k == 0)) {
        break;
      }
    }
    return true;
  };
  return stays(true) || stays(false);
}

// The crossings with their curves' ids, leaving out those where the curve runs along the surface
// (SnapOptions::alongShare).
template <typename DistanceTo>
std::vector<SurfaceCrossing> named(const std::vector<geometry::CurveCrossing>& found,
                                   const std::vector<Polyline3>& polylines,
                                   const std::vector<const document::Id*>& ids,
                                   const DistanceTo& distanceTo, const SnapOptions& options) {
  std::vector<SurfaceCrossing> out;
  out.reserve(found.size());
  for (const geometry::CurveCrossing& c : found) {
    const Polyline3& poly = polylines[static_cast<std::size_t>(c.curve)];
    const double size = sizeOf(poly);
    if (runsAlong(poly, static_cast<std::size_t>(c.segment), c.point, options.alongShare * size,
                  options.onSurfaceShare * size, distanceTo)) {
      continue;
    }
    out.push_back({*ids[static_cast<std::size_t>(c.curve)], c.point});
  }
  return out;
}

// The distance from p to the extruded surface: across the direction, to the generator.
double distanceToExtrusion(const geometry::ExtrudedSurface& surface, const Vec3& p) {
  const Vec3& d = surface.direction;
  const auto flat = [&d](const Vec3& v) { return Vec3(v - d.dot(v) * d); };
  const Vec3 q = flat(p);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < surface.generator.size(); ++k) {
    const Vec3 a = flat(surface.generator[k]);
    const Vec3 ab = flat(surface.generator[k + 1]) - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (q - (a + t * ab)).norm());
  }
  return best;
}

std::string pointText(const Vec3& p) {
  std::array<char, 96> buf{};
  std::snprintf(buf.data(), buf.size(), "(%.6g, %.6g, %.6g)", p.x(), p.y(), p.z());
  return buf.data();
}

// The pixel of a world point in the camera, or nullopt behind a perspective eye.
std::optional<Vec2> pixelOf(const view::Camera& camera, const Vec3& p) {
  if (camera.projection == view::Projection::Perspective && !(camera.viewDepth(p) > 0.0)) {
    return std::nullopt;
  }
  return camera.project(p).head<2>();
}

// A crossing a curve end should snap to: its index, and how it was found.
struct SnapCandidate {
  std::size_t crossing = 0;
  double distancePx = 0.0;  // from the stroke end (or 0 for a kept snap)
};

// The curve end nearest the crossing's pixel, when within `limit` px: (end, distance).
std::optional<std::pair<geometry::CurveEnd, double>> endNear(const view::Camera& camera,
                                                             const Polyline3& points, const Vec2& q,
                                                             double limit) {
  std::optional<std::pair<geometry::CurveEnd, double>> best;
  for (const geometry::CurveEnd end : {geometry::CurveEnd::Start, geometry::CurveEnd::End}) {
    const Vec3& p = end == geometry::CurveEnd::Start ? points.front() : points.back();
    const std::optional<Vec2> px = pixelOf(camera, p);
    if (!px) {
      continue;
    }
    const double d = (*px - q).norm();
    if (d <= limit && (!best || d < best->second)) {
      best = {end, d};
    }
  }
  return best;
}

// World length per pixel of the curve in the camera (1 when it has no pixel length).
double worldPerPixel(const view::Camera& camera, const Polyline3& points) {
  double px = 0.0;
  Vec2 previous = Vec2::Zero();
  bool hasPrevious = false;
  for (const Vec3& p : points) {
    const std::optional<Vec2> q = pixelOf(camera, p);
    if (q && hasPrevious) {
      px += (*q - previous).norm();
    }
    hasPrevious = q.has_value();
    previous = q.value_or(Vec2::Zero());
  }
  return px > 0.0 ? lengthOf(points) / px : 1.0;
}

// Pulls one end of the curve onto `target`: its polyline (pulled points put back on the surface
// through their pixels) and its world spline.
void pullEnd(const view::Camera& camera, document::Curve& c, geometry::CurveEnd end,
             const Vec3& target, double falloff, const PixelProjector& reproject) {
  const Polyline3 before = c.points;
  Polyline3 after = geometry::pullPolylineEnd<3>(before, end, target, falloff);
  const std::size_t pulled = end == geometry::CurveEnd::Start ? 0 : after.size() - 1;
  if (reproject) {
    for (std::size_t i = 0; i < after.size(); ++i) {
      if (i == pulled || after[i] == before[i]) {
        continue;
      }
      if (const std::optional<Vec2> px = pixelOf(camera, after[i])) {
        if (const std::optional<Vec3> on = reproject(*px)) {
          after[i] = *on;
        }
      }
    }
  }
  c.points = std::move(after);
  if (const auto* spline = c.data.get<ink::WorldSpline>(ink::kSplineKey)) {
    c.data.set(ink::kSplineKey,
               document::makeData(ink::kSplineKey, ink::WorldSpline{geometry::pullSplineEnd<3>(
                                                       spline->spline, end, target, falloff)}));
  }
}

// Snaps one curve of this stroke; returns the detail lines.
std::vector<std::string> snapCurve(const ToolContext& context, const document::Curve* old,
                                   const std::vector<Vec2>& strokeEnds,
                                   const std::vector<SurfaceCrossing>& crossings,
                                   const std::vector<std::optional<Vec2>>& crossingPx,
                                   const PixelProjector& reproject, const SnapOptions& options,
                                   document::Curve& c) {
  if (c.points.size() < 2) {
    return {};
  }
  std::vector<SnapCandidate> wanted;
  // Stroke ends near a crossing's image: the nearest crossing each.
  for (const Vec2& e : strokeEnds) {
    std::optional<SnapCandidate> best;
    for (std::size_t k = 0; k < crossings.size(); ++k) {
      if (!crossingPx[k]) {
        continue;
      }
      const double d = (*crossingPx[k] - e).norm();
      if (d <= options.radiusPx && (!best || d < best->distancePx)) {
        best = SnapCandidate{k, d};
      }
    }
    if (best) {
      wanted.push_back(*best);
    }
  }
  // Ends of the curve before this stroke that were snapped (lie on a crossing) stay snapped.
  if (old != nullptr && old->points.size() >= 2) {
    const double eps = 1e-9 * (1.0 + sizeOf(old->points));
    for (const Vec3& e : {old->points.front(), old->points.back()}) {
      for (std::size_t k = 0; k < crossings.size(); ++k) {
        if ((crossings[k].point - e).norm() <= eps && crossingPx[k]) {
          wanted.push_back({k, 0.0});
        }
      }
    }
  }
  // Each end takes the nearest wanted crossing.
  std::array<std::optional<std::pair<std::size_t, double>>, 2> chosen;  // start, end
  for (const SnapCandidate& w : wanted) {
    const auto near =
        endNear(context.camera, c.points, *crossingPx[w.crossing], 2.0 * options.radiusPx);
    if (!near) {
      continue;
    }
    auto& slot = chosen[near->first == geometry::CurveEnd::Start ? 0 : 1];
    if (!slot || near->second < slot->second) {
      slot = {w.crossing, near->second};
    }
  }
  if (chosen[0] && chosen[1] && chosen[0]->first == chosen[1]->first) {
    chosen[chosen[0]->second <= chosen[1]->second ? 1 : 0].reset();  // one end per crossing
  }
  std::vector<std::string> detail;
  const double length = lengthOf(c.points);
  const double falloff =
      std::min(options.falloffPx * worldPerPixel(context.camera, c.points), 0.5 * length);
  if (!(falloff > 0.0)) {
    return {};
  }
  for (int side = 0; side < 2; ++side) {
    if (!chosen[static_cast<std::size_t>(side)]) {
      continue;
    }
    const SurfaceCrossing& x = crossings[chosen[static_cast<std::size_t>(side)]->first];
    const geometry::CurveEnd end = side == 0 ? geometry::CurveEnd::Start : geometry::CurveEnd::End;
    if ((side == 0 ? c.points.front() : c.points.back()) == x.point) {
      continue;  // already there (a kept part of an oversketched curve)
    }
    pullEnd(context.camera, c, end, x.point, falloff, reproject);
    detail.push_back(std::string("snapped ") + (side == 0 ? "start" : "end") + " of the curve to " +
                     x.curve + "'s crossing at " + pointText(x.point));
  }
  return detail;
}

// The snapped curves of one edit: those whose last stroke is `drawn`.
void snapEdit(const ToolContext& context, const document::DrawnStroke& drawn,
              const std::vector<Vec2>& strokeEnds, const std::vector<SurfaceCrossing>& crossings,
              const std::vector<std::optional<Vec2>>& crossingPx, const PixelProjector& reproject,
              const SnapOptions& options, document::Edit& edit, std::vector<std::string>& detail) {
  const auto visit = [&](document::Item& item, bool replacement) {
    auto* c = std::get_if<document::Curve>(&item);
    if (c == nullptr || c->strokes.empty() || !(c->strokes.back() == drawn)) {
      return;
    }
    const document::Curve* old = replacement ? context.document.findCurve(c->id) : nullptr;
    for (std::string& line :
         snapCurve(context, old, strokeEnds, crossings, crossingPx, reproject, options, *c)) {
      if (std::find(detail.begin(), detail.end(), line) == detail.end()) {
        detail.push_back(std::move(line));
      }
    }
  };
  for (document::PlacedItem& placed : edit.additions) {
    visit(placed.item, false);
  }
  for (document::Item& item : edit.replacements) {
    visit(item, true);
  }
}

}  // namespace

std::vector<SurfaceCrossing> surfaceCrossings(const document::Document& doc,
                                              const geometry::Plane& plane,
                                              const SnapOptions& options) {
  std::vector<Polyline3> polylines;
  std::vector<const document::Id*> ids;
  candidateCurves(
      doc, nullptr,
      [&](const Polyline3& p) {
        return geometry::liesOn(p, plane, options.onSurfaceShare * sizeOf(p));
      },
      polylines, ids);
  return named(
      geometry::crossings(polylines, plane), polylines, ids,
      [&plane](const Vec3& p) { return std::abs(plane.signedDistance(p)); }, options);
}

std::vector<SurfaceCrossing> surfaceCrossings(const document::Document& doc,
                                              const geometry::ExtrudedSurface& surface,
                                              const document::Id& generator,
                                              const SnapOptions& options) {
  std::vector<Polyline3> polylines;
  std::vector<const document::Id*> ids;
  candidateCurves(
      doc, &generator,
      [&](const Polyline3& p) {
        return geometry::liesOn(p, surface, options.onSurfaceShare * sizeOf(p));
      },
      polylines, ids);
  return named(
      geometry::crossings(polylines, surface), polylines, ids,
      [&surface](const Vec3& p) { return distanceToExtrusion(surface, p); }, options);
}

Polyline3 crossingPoints(const std::vector<SurfaceCrossing>& crossings) {
  Polyline3 out;
  out.reserve(crossings.size());
  for (const SurfaceCrossing& c : crossings) {
    out.push_back(c.point);
  }
  return out;
}

void snapToCrossings(const ToolContext& context, const ToolRequest& request, document::Edit& edit,
                     const std::vector<SurfaceCrossing>& crossings, const PixelProjector& reproject,
                     const SnapOptions& options) {
  if (crossings.empty()) {
    return;
  }
  const std::vector<Vec2> pixels = request.stroke.distinctPositions();
  if (pixels.size() < 2) {
    return;
  }
  const std::vector<Vec2> strokeEnds = {pixels.front(), pixels.back()};
  std::vector<std::optional<Vec2>> crossingPx;
  crossingPx.reserve(crossings.size());
  for (const SurfaceCrossing& c : crossings) {
    crossingPx.push_back(pixelOf(context.camera, c.point));
  }
  const document::DrawnStroke drawn = drawnStroke(context, request);
  std::vector<std::string> detail;
  snapEdit(context, drawn, strokeEnds, crossings, crossingPx, reproject, options, edit, detail);
  if (request.outcome != nullptr) {
    for (document::Edit& followUp : request.outcome->followUps) {
      snapEdit(context, drawn, strokeEnds, crossings, crossingPx, reproject, options, followUp,
               detail);
    }
    for (const std::string& line : detail) {
      request.outcome->detail += (request.outcome->detail.empty() ? "" : "; ") + line;
    }
  }
}

}  // namespace skein::tools::methods3d
