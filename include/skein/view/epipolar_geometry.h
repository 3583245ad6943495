#pragma once
// Epipolar geometry in pixels for the two-curve sketching methods: camera projection matrices,
// vanishing points, images of 3D lines, and the options and statistics shared by the symmetric
// and two-view reconstructions.

#include "skein/geometry/ray.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <array>
#include <optional>

namespace skein::view {

using Mat34 = Eigen::Matrix<double, 3, 4>;

// The homogeneous pixel projection of a camera: a world point X (w = 1) or direction (w = 0)
// maps to x = P (X, w), pixel (x0 / x2, x1 / x2); for an orthographic camera the last row is
// (0, 0, 0, 1). Precondition: a valid camera.
Mat34 pixelProjection(const Camera& camera);

// The homogeneous centre of projection: (eye, 1) for perspective, (forward, 0), the point at
// infinity behind the view direction, for orthographic.
Vec4 cameraCentre(const Camera& camera);

// An infinite line in pixel space.
struct ImageLine {
  Vec2 point = Vec2::Zero();       // a pixel on the line
  Vec2 direction = Vec2::UnitX();  // unit direction along it

  // (a, b, c) with a x + b y + c = 0 on the line, (a, b) unit.
  Vec3 coefficients() const;
};

// The line through two homogeneous pixel points; nullopt when they coincide (or both are at
// infinity).
std::optional<ImageLine> lineThrough(const Vec3& p, const Vec3& q);

// The pixel where the images of world lines along direction converge; nullopt when it is at
// infinity (orthographic cameras, or a direction parallel to the image plane): the images are
// then parallel. Precondition: a valid camera, non-zero direction.
std::optional<Vec2> vanishingPoint(const Camera& camera, const Vec3& direction);

// The image of the whole world line carrying ray, seen by camera. Throws InputError when it is
// a single point (the line passes through the eye, or runs along an orthographic view).
ImageLine imageOfLine(const Camera& camera, const geometry::Ray& ray);

// The part of line inside the viewport [0, width] x [0, height], end points ordered along
// line.direction; nullopt when the line misses the viewport.
std::optional<std::array<Vec2, 2>> clipToViewport(const ImageLine& line, int width, int height);

// How the two-curve reconstructions match the second stroke to the first along epipolar lines.
struct EpipolarOptions {
  // A sample whose stroke runs within this angle of its epipolar line (in either image) is
  // ill-conditioned: its partner slides along the line with the pen's noise. Its depth weighs
  // (sin angle / sin this)^2 in the smoothing below, nothing under a fifth of this angle.
  double minTangentAngleDeg = 5.0;
  // Likewise for the angle at which the two rays meet (no depth when they are parallel).
  double minRayAngleDeg = 1.0;
  // Stroke tangents are chords over +-this arc length, pixels.
  double tangentWindowPx = 6.0;
  // Both strokes are smoothed by a Gaussian of this sigma (arc length, pixels) before matching;
  // 0: none (pass fitted strokes: raw pen noise is better removed by geometry::fitCurve).
  double strokeSmoothingPx = 0.0;
  // Depths along the rays are fitted by a local linear regression with a Gaussian of this sigma
  // (query arc length, pixels), weighted by conditioning; 0: each sample's own depth.
  double depthSmoothingPx = 0.0;
  // At least this many samples must be reconstructed, else InputError.
  int minReconstructed = 2;
};

// What happened to each sample of the stroke the reconstruction follows.
enum class SampleFate {
  Matched,       // triangulated from its own partner
  Interpolated,  // ill-conditioned: its depth mostly or wholly from its neighbours
  Unmatched,     // its epipolar line misses the other stroke (different extents): dropped
  Dropped,       // unusable and without neighbours with a depth on both sides: dropped
};

// How many samples met each fate.
struct ReconstructionStats {
  int matched = 0;
  int interpolated = 0;
  int unmatched = 0;
  int dropped = 0;
};

}  // namespace skein::view
