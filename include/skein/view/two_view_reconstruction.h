#pragma once
// Two-view epipolar sketching (ILoveSketch, Fig. 11): a curve drawn in one view, then the same
// curve drawn from another view, give the 3D curve where the two stroke surfaces (the rays
// through each stroke) meet. Also the guides the app shows while the second stroke is drawn.

#include "skein/geometry/bspline.h"
#include "skein/geometry/surface_crossings.h"
#include "skein/types.h"
#include "skein/view/camera.h"
#include "skein/view/epipolar_geometry.h"

#include <array>
#include <vector>

namespace skein::view {

// The reconstructed curve, one point per kept sample of the second stroke, in its order.
struct TwoViewCurve {
  Polyline3 curve;                // world space
  std::vector<int> sampleIndex;   // the second-stroke sample behind each point
  std::vector<SampleFate> fates;  // one per second-stroke sample
  ReconstructionStats stats;
};

// Reconstructs the curve drawn as firstStroke in camera `first` and secondStroke in camera
// `second` (each perspective or orthographic). For each second-stroke sample, the epipolar line
// of its ray in the first view meets the first stroke (the longest order-preserving chain of
// crossings, see docs/methods3d.md); the two rays are triangulated (midpoint of their closest
// points). Samples whose epipolar line misses the first stroke are dropped (Unmatched: the curve
// covers the strokes' common extent); ill-conditioned samples (a stroke within
// minTangentAngleDeg of its epipolar line, rays within minRayAngleDeg) and partners behind a
// camera are Interpolated from their neighbours along their ray, or Dropped at the end of a run
// (SampleFate). Every point images onto its second-stroke sample. Throws InputError naming the
// problem: invalid cameras, strokes with fewer than 2 finite samples, cameras with one centre of
// projection (the same eye, or two orthographic views along one direction: no baseline), or
// fewer than options.minReconstructed samples kept.
TwoViewCurve reconstructTwoView(const Camera& first, const geometry::Polyline2& firstStroke,
                                const Camera& second, const geometry::Polyline2& secondStroke,
                                const EpipolarOptions& options = {});

// The same from fitted strokes, each sampled at `samples` (>= 2) evenly spaced parameters.
TwoViewCurve reconstructTwoView(const Camera& first, const geometry::BSpline2& firstStroke,
                                const Camera& second, const geometry::BSpline2& secondStroke,
                                const EpipolarOptions& options = {}, int samples = 200);

// The epipolar lines of the first stroke's first and last samples as seen in the second camera
// (the images of their rays), for the app to draw. Throws InputError for invalid cameras, a
// stroke with no finite samples, or a ray that images to a point (it passes through the second
// eye).
std::array<ImageLine, 2> epipolarGuideLines(const Camera& first,
                                            const geometry::Polyline2& firstStroke,
                                            const Camera& second);

// Where the existing curves cross the stroke surface of `stroke` drawn in `camera` (the points
// whose images lie on the stroke, in front of the camera): each curve is projected, its segments
// crossed with the stroke's, and the crossing placed on the 3D segment (perspective-correct).
// Curve segments with an end behind the eye plane are skipped. Throws InputError for an invalid
// camera or a stroke with fewer than 2 finite samples.
std::vector<geometry::CurveCrossing> strokeSurfaceCrossings(const Camera& camera,
                                                            const geometry::Polyline2& stroke,
                                                            const std::vector<Polyline3>& curves);

}  // namespace skein::view
