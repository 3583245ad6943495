#include "skein/view/symmetric_reconstruction.h"

#include "epipolar_matching.h"
#include "skein/error.h"
#include "skein/geometry/ray_triangulation.h"

#include <cmath>
#include <numbers>

namespace skein::view {
namespace {

// The homogeneous vanishing point of the plane normal: the vertex of the receding lines.
Vec3 recedingVertex(const Camera& camera, const geometry::Plane& plane) {
  const Vec3& n = plane.normal;
  const Vec3 v = pixelProjection(camera) * Vec4(n.x(), n.y(), n.z(), 0.0);
  if (!(v.norm() > 1e-9 * pixelProjection(camera).norm())) {
    throw InputError(
        "symmetric sketching: the orthographic view looks along the plane normal, so the "
        "receding lines are points; expected a view at an angle to the normal");
  }
  return v;
}

}  // namespace

geometry::Plane defaultSymmetryPlane() {
  return geometry::Plane{Vec3::Zero(), Vec3::UnitX()};
}

Vec3 mirrorPoint(const geometry::Plane& plane, const Vec3& p) {
  return p - 2.0 * plane.signedDistance(p) * plane.normal;
}

Vec3 mirrorDirection(const geometry::Plane& plane, const Vec3& d) {
  return d - 2.0 * plane.normal.dot(d) * plane.normal;
}

SymmetricCurves reconstructSymmetric(const Camera& camera, const geometry::Polyline2& first,
                                     const geometry::Polyline2& second,
                                     const geometry::Plane& planeIn,
                                     const EpipolarOptions& options) {
  camera.validate();
  const geometry::Plane plane = geometry::Plane::fromPointNormal(planeIn.point, planeIn.normal);
  (void)detail::arcStroke(first, "symmetric sketching: first stroke");
  (void)detail::arcStroke(second, "symmetric sketching: second stroke");
  const Vec3 vertex = recedingVertex(camera, plane);
  if (camera.projection == Projection::Perspective) {
    const double scale = std::max(1.0, (camera.eye - camera.target).norm());
    if (std::abs(plane.signedDistance(camera.eye)) < 1e-9 * scale) {
      throw InputError(
          "symmetric sketching: the eye lies in the plane of symmetry, so a curve and its mirror "
          "give no depth; expected an eye off the plane");
    }
  } else if (std::abs(plane.normal.dot(camera.forward())) < 1e-9) {
    throw InputError(
        "symmetric sketching: the orthographic view runs parallel to the plane of symmetry, so "
        "a curve and its mirror give no depth; expected a view at an angle to the plane");
  }

  const std::size_t n = first.size();
  const geometry::Polyline2 firstSmooth = detail::smoothStroke(first, options.strokeSmoothingPx);
  const geometry::Polyline2 secondSmooth = detail::smoothStroke(second, options.strokeSmoothingPx);
  const detail::ArcStroke a = detail::arcStroke(firstSmooth, "smoothed first stroke");
  const detail::ArcStroke b = detail::arcStroke(secondSmooth, "smoothed second stroke");
  std::vector<Vec3> lines(n, Vec3::Zero());
  std::vector<bool> hasLine(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (const auto line = lineThrough(Vec3(firstSmooth[i].x(), firstSmooth[i].y(), 1.0), vertex)) {
      lines[i] = line->coefficients();
      hasLine[i] = true;
    }
  }
  const std::vector<detail::LineMatch> matches =
      detail::matchLines(lines, b, options.tangentWindowPx);

  std::vector<detail::DepthCandidate> candidates(n);
  std::vector<geometry::Ray> rays(n);
  for (std::size_t i = 0; i < n; ++i) {
    rays[i] = camera.rayThroughPixel(firstSmooth[i]);
    detail::DepthCandidate& c = candidates[i];
    c.inside = matches[i].inside;
    if (!hasLine[i] || !matches[i].found) {
      continue;
    }
    c.found = true;
    const Vec2 lineDir(lines[i].y(), -lines[i].x());
    const Vec2 tan = a.tangent(a.arc[i], options.tangentWindowPx);
    const double sinQuery = std::abs(tan.x() * lineDir.y() - tan.y() * lineDir.x());
    const geometry::Ray partner = camera.rayThroughPixel(matches[i].pixel);
    const geometry::Ray mirrored{mirrorPoint(plane, partner.origin),
                                 mirrorDirection(plane, partner.direction)};
    detail::triangulate(rays[i], mirrored, std::min(sinQuery, matches[i].sinTarget), options, c);
  }
  std::vector<SampleFate> fates;
  std::vector<double> depth;
  detail::resolveDepths(candidates, a.arc, options.depthSmoothingPx, fates, depth);

  SymmetricCurves out;
  out.fates = fates;
  out.stats = detail::countFates(fates);
  for (std::size_t i = 0; i < n; ++i) {
    if (fates[i] != SampleFate::Matched && fates[i] != SampleFate::Interpolated) {
      continue;
    }
    const Vec3 p = rays[i].at(depth[i]);
    out.curve.push_back(p);
    out.mirror.push_back(mirrorPoint(plane, p));
    out.sampleIndex.push_back(static_cast<int>(i));
  }
  if (static_cast<int>(out.curve.size()) < std::max(2, options.minReconstructed)) {
    throw InputError(detail::tooFewMessage("symmetric sketching", out.stats, static_cast<int>(n),
                                           std::max(2, options.minReconstructed)));
  }
  return out;
}

SymmetricCurves reconstructSymmetric(const Camera& camera, const geometry::BSpline2& first,
                                     const geometry::BSpline2& second, const geometry::Plane& plane,
                                     const EpipolarOptions& options, int samples) {
  if (samples < 2) {
    throw InputError("symmetric sketching: expected at least 2 samples per curve, found " +
                     std::to_string(samples));
  }
  first.validate();
  second.validate();
  return reconstructSymmetric(camera, first.sample(samples), second.sample(samples), plane,
                              options);
}

RecedingLines recedingLines(const Camera& camera, const geometry::Polyline2& first,
                            const geometry::Plane& planeIn) {
  camera.validate();
  const geometry::Plane plane = geometry::Plane::fromPointNormal(planeIn.point, planeIn.normal);
  (void)detail::arcStroke(first, "receding lines: first stroke");
  const Vec3 vertex = recedingVertex(camera, plane);
  RecedingLines out;
  out.vanishingPoint = vanishingPoint(camera, plane.normal);
  const std::array<Vec2, 2> ends{first.front(), first.back()};
  for (std::size_t k = 0; k < 2; ++k) {
    ImageLine& line = out.lines[k];
    line.point = ends[k];
    if (out.vanishingPoint) {
      const Vec2 towards = *out.vanishingPoint - ends[k];
      line.direction = towards.norm() > 1e-12 ? Vec2(towards.normalized())
                                              : Vec2(Vec2(vertex.x(), vertex.y()).normalized());
    } else {
      // At infinity the vertex (x, y, ~0) is the image direction of the normal.
      line.direction = Vec2(vertex.x(), vertex.y()).normalized();
    }
  }
  return out;
}

}  // namespace skein::view
