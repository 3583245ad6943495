#include "skein/view/sketchability.h"

#include "skein/error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace skein::view {
namespace {

void checkCurve(const Polyline3& curve, const char* what) {
  if (curve.empty()) {
    throw InputError(std::string(what) + ": expected a curve with points, found none");
  }
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (!allFinite(curve[i])) {
      throw InputError(std::string(what) + " point " + std::to_string(i) +
                       ": expected finite coordinates, found NaN or infinity");
    }
  }
}

void checkExtent(const SketchabilityBox& box, const char* what) {
  const double scale = std::max({1.0, box.center.norm()});
  if (!(box.uExtent + box.vExtent > 1e-12 * scale)) {
    throw InputError(std::string(what) +
                     ": the reference curve has no extent across the extrusion direction; "
                     "expected a curve that leaves the direction's line");
  }
}

}  // namespace

double sketchability(const SketchabilityBox& box, const Vec3& viewVector) {
  const double du = box.uExtent;
  const double dv = box.vExtent;
  const double maxArea = std::sqrt(du * du + dv * dv);
  const double s =
      (dv * std::abs(box.uAxis.dot(viewVector)) + du * std::abs(box.vAxis.dot(viewVector))) /
      maxArea;
  return std::clamp(s, 0.0, 1.0);
}

Vec3 viewVector(const Camera& camera, const Vec3& lookAt) {
  if (camera.projection == Projection::Orthographic) {
    return -camera.forward();
  }
  const Vec3 v = camera.eye - lookAt;
  const double n = v.norm();
  if (!(n > 1e-12 * std::max(1.0, camera.eye.norm()))) {
    throw InputError(
        "sketchability: the eye is at the sketch surface's centre; expected an eye away from it");
  }
  return v / n;
}

SketchabilityBox axisAlignedBox(const Polyline3& curve, geometry::Axis extrusion) {
  checkCurve(curve, "sketchability curve");
  Vec3 lo = curve.front();
  Vec3 hi = curve.front();
  for (const Vec3& p : curve) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const int k = static_cast<int>(extrusion);
  const int iu = (k + 1) % 3;
  const int iv = (k + 2) % 3;
  SketchabilityBox box;
  box.center = 0.5 * (lo + hi);
  box.uAxis = Vec3::Unit(iu);
  box.vAxis = Vec3::Unit(iv);
  box.uExtent = hi[iu] - lo[iu];
  box.vExtent = hi[iv] - lo[iv];
  checkExtent(box, "orthographic extruded surface sketchability");
  return box;
}

SketchabilityBox extrusionBox(const Polyline3& curve, const Vec3& direction) {
  checkCurve(curve, "sketchability curve");
  const double len = direction.norm();
  if (!std::isfinite(len) || len < 1e-12) {
    throw InputError("sketchability direction: expected a non-zero finite vector, found length " +
                     std::to_string(len));
  }
  const Vec3 d = direction / len;
  const Vec3 seed = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 b1 = d.cross(seed).normalized();
  const Vec3 b2 = d.cross(b1);
  Vec2 mean = Vec2::Zero();
  for (const Vec3& p : curve) {
    mean += Vec2(b1.dot(p), b2.dot(p));
  }
  mean /= static_cast<double>(curve.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Vec3& p : curve) {
    const Vec2 q = Vec2(b1.dot(p), b2.dot(p)) - mean;
    cov += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  // Eigenvalues ascending: the last column is the largest spread.
  const Vec2 major = eig.eigenvectors().col(1);
  const Vec3 u = (major.x() * b1 + major.y() * b2).normalized();
  const Vec3 v = d.cross(u);
  double uLo = std::numeric_limits<double>::infinity();
  double uHi = -uLo;
  double vLo = uLo;
  double vHi = -uLo;
  double dLo = uLo;
  double dHi = -uLo;
  for (const Vec3& p : curve) {
    uLo = std::min(uLo, u.dot(p));
    uHi = std::max(uHi, u.dot(p));
    vLo = std::min(vLo, v.dot(p));
    vHi = std::max(vHi, v.dot(p));
    dLo = std::min(dLo, d.dot(p));
    dHi = std::max(dHi, d.dot(p));
  }
  SketchabilityBox box;
  box.center = 0.5 * ((uLo + uHi) * u + (vLo + vHi) * v + (dLo + dHi) * d);
  box.uAxis = u;
  box.vAxis = v;
  box.uExtent = uHi - uLo;
  box.vExtent = vHi - vLo;
  checkExtent(box, "extruded surface sketchability");
  return box;
}

double orthoPlaneSketchability(const Camera& camera, const geometry::Plane& plane) {
  camera.validate();
  const geometry::Plane p = geometry::Plane::fromPointNormal(plane.point, plane.normal);
  return std::clamp(std::abs(p.normal.dot(viewVector(camera, p.point))), 0.0, 1.0);
}

double orthoExtrudeSketchability(const Camera& camera, const Polyline3& curve,
                                 geometry::Axis axis) {
  camera.validate();
  const SketchabilityBox box = axisAlignedBox(curve, axis);
  return sketchability(box, viewVector(camera, box.center));
}

double obliqueExtrudeSketchability(const Camera& camera, const Polyline3& curve,
                                   const Vec3& direction) {
  camera.validate();
  const SketchabilityBox box = extrusionBox(curve, direction);
  return sketchability(box, viewVector(camera, box.center));
}

SketchabilityBox firstStrokeBox(const Camera& first, const geometry::Polyline2& firstStroke) {
  first.validate();
  if (firstStroke.size() < 2) {
    throw InputError("sketchability: expected a first stroke of at least 2 samples, found " +
                     std::to_string(firstStroke.size()));
  }
  const double depth = first.viewDepth(first.target);
  Polyline3 placed;
  placed.reserve(firstStroke.size());
  for (std::size_t i = 0; i < firstStroke.size(); ++i) {
    if (!allFinite(firstStroke[i])) {
      throw InputError("sketchability: first stroke sample " + std::to_string(i) +
                       ": expected finite pixel coordinates, found NaN or infinity");
    }
    placed.push_back(first.unproject(firstStroke[i], depth));
  }
  // Curve C1 on the view plane; its box in that plane gives the centre the eye looks along.
  const Vec3 inPlaneCentre = extrusionBox(placed, first.forward()).center;
  const Vec3 along = first.projection == Projection::Perspective
                         ? Vec3((inPlaneCentre - first.eye).normalized())
                         : first.forward();
  return extrusionBox(placed, along);
}

double twoViewSketchability(const Camera& current, const Camera& first,
                            const geometry::Polyline2& firstStroke) {
  current.validate();
  const SketchabilityBox box = firstStrokeBox(first, firstStroke);
  return sketchability(box, viewVector(current, box.center));
}

double symmetricSketchability(const Camera& current, const Camera& first,
                              const geometry::Polyline2& firstStroke,
                              const geometry::Plane& planeIn) {
  current.validate();
  const geometry::Plane plane = geometry::Plane::fromPointNormal(planeIn.point, planeIn.normal);
  const SketchabilityBox box = firstStrokeBox(first, firstStroke);
  const auto mirrorDir = [&](const Vec3& d) {
    return Vec3(d - 2.0 * plane.normal.dot(d) * plane.normal);
  };
  SketchabilityBox mirrored = box;
  mirrored.center = box.center - 2.0 * plane.signedDistance(box.center) * plane.normal;
  mirrored.uAxis = mirrorDir(box.uAxis);
  mirrored.vAxis = mirrorDir(box.vAxis);
  return sketchability(mirrored, viewVector(current, mirrored.center));
}

}  // namespace skein::view
