#pragma once
// Single-view symmetric epipolar sketching (ILoveSketch, Fig. 10): two strokes drawn in one view,
// a curve and its mirror image about a plane, give the mirrored pair of 3D curves. Mirroring the
// second stroke's rays about the plane makes it a second view of the first curve, seen from the
// mirrored eye; its epipolar lines in the view are the receding lines, which meet at the
// vanishing point of the plane's normal.

#include "skein/geometry/bspline.h"
#include "skein/geometry/plane.h"
#include "skein/types.h"
#include "skein/view/camera.h"
#include "skein/view/epipolar_geometry.h"

#include <array>
#include <optional>
#include <vector>

namespace skein::view {

// The plane x = 0, the default plane of symmetry.
geometry::Plane defaultSymmetryPlane();

// The mirror image of a world point about the plane.
Vec3 mirrorPoint(const geometry::Plane& plane, const Vec3& p);

// The mirror image of a world direction about the plane.
Vec3 mirrorDirection(const geometry::Plane& plane, const Vec3& d);

// The mirrored pair of curves, one point per kept sample of the first stroke, in its order.
struct SymmetricCurves {
  Polyline3 curve;                // the curve drawn by the first stroke, world space
  Polyline3 mirror;               // its mirror image (drawn by the second stroke), point for point
  std::vector<int> sampleIndex;   // the first-stroke sample behind each point
  std::vector<SampleFate> fates;  // one per first-stroke sample
  ReconstructionStats stats;
};

// Reconstructs the pair from two pixel strokes in one camera (perspective or orthographic).
// For each first-stroke sample, its receding line (towards the vanishing point of the plane
// normal) meets the second stroke (the longest order-preserving chain of crossings, see
// docs/methods3d.md); the sample's ray and the mirrored ray of that partner are triangulated
// (least squares: midpoint of their closest points) and the point is mirrored. First-stroke
// samples whose receding line misses the second stroke are dropped (Unmatched: the pair covers
// the strokes' common extent); ill-conditioned samples (a stroke within minTangentAngleDeg of its
// receding line, rays within minRayAngleDeg) are Interpolated from their neighbours along their
// ray, or Dropped at the end of a run (SampleFate). Every point images onto its first-stroke
// sample. Throws InputError naming the problem: invalid camera or plane, strokes with fewer than
// 2 finite samples, the eye in the plane (perspective) or an orthographic view parallel to the
// plane or along its normal (no depth), or fewer than options.minReconstructed samples kept.
SymmetricCurves reconstructSymmetric(const Camera& camera, const geometry::Polyline2& first,
                                     const geometry::Polyline2& second,
                                     const geometry::Plane& plane = defaultSymmetryPlane(),
                                     const EpipolarOptions& options = {});

// The same from fitted strokes, each sampled at `samples` (>= 2) evenly spaced parameters.
SymmetricCurves reconstructSymmetric(const Camera& camera, const geometry::BSpline2& first,
                                     const geometry::BSpline2& second,
                                     const geometry::Plane& plane = defaultSymmetryPlane(),
                                     const EpipolarOptions& options = {}, int samples = 200);

// The guides the app draws while the second stroke is drawn.
struct RecedingLines {
  // Through the first stroke's first and last samples, direction towards the vanishing point
  // (when it is at infinity: the image direction of the plane normal).
  std::array<ImageLine, 2> lines;
  std::optional<Vec2> vanishingPoint;  // pixels; nullopt when at infinity (parallel lines)
};

// The receding lines of the first stroke. Throws InputError for an invalid camera or plane,
// a stroke with no finite samples, or an orthographic view along the plane normal.
RecedingLines recedingLines(const Camera& camera, const geometry::Polyline2& first,
                            const geometry::Plane& plane = defaultSymmetryPlane());

}  // namespace skein::view
