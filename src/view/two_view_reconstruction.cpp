#include "skein/view/two_view_reconstruction.h"

#include "epipolar_matching.h"
#include "skein/error.h"
#include "skein/geometry/ray_triangulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skein::view {
namespace {

// The homogeneous epipole in `image`: the image of `other`'s centre of projection.
Vec3 epipole(const Camera& image, const Camera& other) {
  const Mat34 p = pixelProjection(image);
  const Vec4 c = cameraCentre(other);
  const Vec3 e = p * c;
  if (!(e.norm() > 1e-9 * p.norm() * c.norm())) {
    throw InputError(
        "two-view sketching: the two views share their centre of projection (the same eye, or "
        "orthographic views along one direction), so there is no baseline; expected the second "
        "stroke drawn after a view change");
  }
  return e;
}

}  // namespace

TwoViewCurve reconstructTwoView(const Camera& first, const geometry::Polyline2& firstStroke,
                                const Camera& second, const geometry::Polyline2& secondStroke,
                                const EpipolarOptions& options) {
  first.validate();
  second.validate();
  (void)detail::arcStroke(firstStroke, "two-view sketching: first stroke");
  (void)detail::arcStroke(secondStroke, "two-view sketching: second stroke");
  const Vec3 epipoleInSecond = epipole(second, first);

  const geometry::Polyline2 firstSmooth =
      detail::smoothStroke(firstStroke, options.strokeSmoothingPx);
  const geometry::Polyline2 secondSmooth =
      detail::smoothStroke(secondStroke, options.strokeSmoothingPx);
  const detail::ArcStroke a = detail::arcStroke(firstSmooth, "smoothed first stroke");
  const detail::ArcStroke b = detail::arcStroke(secondSmooth, "smoothed second stroke");

  const Mat34 pa = pixelProjection(first);
  const std::size_t n = secondStroke.size();
  std::vector<geometry::Ray> rays(n);
  std::vector<Vec3> lines(n, Vec3::Zero());
  std::vector<bool> hasLine(n, false);
  for (std::size_t j = 0; j < n; ++j) {
    rays[j] = second.rayThroughPixel(secondSmooth[j]);
    const Vec3& o = rays[j].origin;
    const Vec3& d = rays[j].direction;
    if (const auto line =
            lineThrough(pa * Vec4(o.x(), o.y(), o.z(), 1.0), pa * Vec4(d.x(), d.y(), d.z(), 0.0))) {
      lines[j] = line->coefficients();
      hasLine[j] = true;
    }
  }
  const std::vector<detail::LineMatch> matches =
      detail::matchLines(lines, a, options.tangentWindowPx);

  std::vector<detail::DepthCandidate> candidates(n);
  for (std::size_t j = 0; j < n; ++j) {
    detail::DepthCandidate& c = candidates[j];
    c.inside = matches[j].inside;
    if (!hasLine[j] || !matches[j].found) {
      continue;
    }
    c.found = true;
    // The second stroke against its own epipolar line (through the first camera's epipole).
    double sinQuery = 0;
    if (const auto own =
            lineThrough(Vec3(secondSmooth[j].x(), secondSmooth[j].y(), 1.0), epipoleInSecond)) {
      sinQuery = std::abs(cross2(b.tangent(b.arc[j], options.tangentWindowPx), own->direction));
    }
    const geometry::Ray partner = first.rayThroughPixel(matches[j].pixel);
    detail::triangulate(rays[j], partner, std::min(sinQuery, matches[j].sinTarget), options, c);
  }
  std::vector<SampleFate> fates;
  std::vector<double> depth;
  detail::resolveDepths(candidates, b.arc, options.depthSmoothingPx, fates, depth);

  TwoViewCurve out;
  out.fates = fates;
  out.stats = detail::countFates(fates);
  for (std::size_t j = 0; j < n; ++j) {
    if (fates[j] != SampleFate::Matched && fates[j] != SampleFate::Interpolated) {
      continue;
    }
    out.curve.push_back(rays[j].at(depth[j]));
    out.sampleIndex.push_back(static_cast<int>(j));
  }
  const int required = std::max(2, options.minReconstructed);
  if (static_cast<int>(out.curve.size()) < required) {
    throw InputError(
        detail::tooFewMessage("two-view sketching", out.stats, static_cast<int>(n), required));
  }
  return out;
}

TwoViewCurve reconstructTwoView(const Camera& first, const geometry::BSpline2& firstStroke,
                                const Camera& second, const geometry::BSpline2& secondStroke,
                                const EpipolarOptions& options, int samples) {
  if (samples < 2) {
    throw InputError("two-view sketching: expected at least 2 samples per curve, found " +
                     std::to_string(samples));
  }
  firstStroke.validate();
  secondStroke.validate();
  return reconstructTwoView(first, firstStroke.sample(samples), second,
                            secondStroke.sample(samples), options);
}

std::array<ImageLine, 2> epipolarGuideLines(const Camera& first,
                                            const geometry::Polyline2& firstStroke,
                                            const Camera& second) {
  first.validate();
  second.validate();
  (void)detail::arcStroke(firstStroke, "epipolar lines: first stroke");
  return {imageOfLine(second, first.rayThroughPixel(firstStroke.front())),
          imageOfLine(second, first.rayThroughPixel(firstStroke.back()))};
}

std::vector<geometry::CurveCrossing> strokeSurfaceCrossings(const Camera& camera,
                                                            const geometry::Polyline2& stroke,
                                                            const std::vector<Polyline3>& curves) {
  camera.validate();
  (void)detail::arcStroke(stroke, "stroke surface: stroke");
  const bool perspective = camera.projection == Projection::Perspective;
  std::vector<geometry::CurveCrossing> out;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const Polyline3& poly = curves[c];
    std::vector<Vec3> projected;
    projected.reserve(poly.size());
    for (const Vec3& p : poly) {
      projected.push_back(camera.project(p));
    }
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
      const double z0 = projected[i].z();
      const double z1 = projected[i + 1].z();
      if (!(z0 > 0.0) || !(z1 > 0.0)) {
        continue;  // behind the eye plane: not on the stroke surface in front of the camera
      }
      const Vec2 p = projected[i].head<2>();
      const Vec2 pq = projected[i + 1].head<2>() - p;
      const bool lastSegment = i + 2 == poly.size();
      std::vector<double> hits;
      for (std::size_t k = 0; k + 1 < stroke.size(); ++k) {
        const Vec2 ab = stroke[k + 1] - stroke[k];
        const double det = cross2(pq, ab);
        if (std::abs(det) < 1e-14 * std::max(1.0, pq.norm() * ab.norm())) {
          continue;
        }
        const Vec2 pa = stroke[k] - p;
        const double s = cross2(pa, ab) / det;
        const double v = cross2(pa, pq) / det;
        if (s < 0.0 || s > 1.0 || (s == 1.0 && !lastSegment) || v < 0.0 || v > 1.0) {
          continue;
        }
        // The screen parameter s to the segment's own (perspective-correct).
        hits.push_back(perspective ? s * z0 / ((1.0 - s) * z1 + s * z0) : s);
      }
      std::sort(hits.begin(), hits.end());
      for (const double u : hits) {
        const Vec3 point = poly[i] + u * (poly[i + 1] - poly[i]);
        out.push_back({static_cast<int>(c), static_cast<int>(i), u, point});
      }
    }
  }
  return out;
}

}  // namespace skein::view
