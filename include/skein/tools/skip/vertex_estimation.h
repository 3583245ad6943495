#pragma once
// Skippy's first stage, vertex and height estimation (skippy.txt, Sec. 4): the stroke resampled
// to equidistant screen points, a ray per point, on/off sequences split at depth discontinuities,
// a height per point, and the candidate vertices of the on rays on the isosurface at that height.

#include "skein/geometry/ray.h"
#include "skein/tools/skip/skip_options.h"
#include "skein/tools/skip/skip_scene.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace skein::tools::skip {

// The stage name in the model's per-event stage times.
inline constexpr const char* kVertexEstimationStage = "vertex_estimation";

// One resampled stroke point and what its ray meets. Depends only on the point, the camera and
// the scene, so an incremental caller keeps the rays of the samples it has and casts new ones.
struct RaySample {
  Vec2 pixel = Vec2::Zero();    // viewport pixels
  geometry::Ray ray;            // camera.rayThroughPixel(pixel)
  std::vector<double> hitT;     // every surface hit along the ray (world units), ascending
  std::vector<bool> hitFront;   // per hit: the ray enters through the front face
  std::vector<Vec3> hitNormal;  // per hit: unit geometric normal
  // The distance of the ray from the scene geometry: min over t in [0, tFar] of the distance,
  // found by Lipschitz minimization (a step of d - best never skips a lower value); 0 when hit.
  double rayDistance = 0.0;
  double closestT = 0.0;  // where along the ray that minimum is (world units)
};

// A run of consecutive samples that are all on or all off.
struct Sequence {
  bool on = false;
  std::size_t begin = 0;  // first sample index
  std::size_t end = 0;    // one past the last sample index
  // An on sequence: it was split from its predecessor / successor at a depth discontinuity.
  bool discontinuityBefore = false;
  bool discontinuityAfter = false;
  double height = 0.0;  // an off sequence's height (the largest rayDistance of its rays)
};

// A candidate 3D position of an on sample: a crossing of its ray with {distance = height}.
struct CandidateVertex {
  Vec3 point = Vec3::Zero();
  double t = 0.0;                // along the sample's ray (world units)
  std::size_t order = 0;         // the paper's upper index j: 0 = nearest the camera
  bool entering = true;          // the ray enters the offset volume here (in front of an object)
  bool discarded = false;        // the in-between vertex near a back face: kept for editing only
  Vec3 gradient = Vec3::Zero();  // unit distance gradient at point (SkipScene::gradient)
};

// The stage's result.
struct VertexEstimate {
  std::vector<RaySample> samples;   // in stroke order
  std::vector<bool> on;             // per sample: its ray counts as on (after ignoredRays)
  std::vector<Sequence> sequences;  // cover the samples, in order
  std::vector<double> heights;      // per sample (world units)
  std::vector<std::vector<CandidateVertex>> candidates;  // per sample; empty for off samples
  bool closed = false;                // first and last points within closeLoopSpacings
  double unitScale = 1.0;             // SkipScene::unitScale() used
  double screenScale = 1.0;           // pixels per unit of the unit-square screen
  std::size_t droppedCandidates = 0;  // beyond maxCandidatesPerRay
};

// The polyline `pixels` resampled at equal arc-length steps of spacingPx from its first point,
// plus its last point when the remainder is longer than spacingPx / 2 (else the last sample moves
// onto the last point). A prefix of a stroke gives a prefix of the samples, except the last one.
// Throws InputError when pixels has fewer than 2 distinct finite points or spacingPx <= 0.
std::vector<Vec2> resampleStroke(const std::vector<Vec2>& pixels, double spacingPx);

// The ray of each pixel and what it meets (RaySample). noIntersect leaves every ray empty of hits.
std::vector<RaySample> castRays(const SkipScene& scene, const view::Camera& camera,
                                const std::vector<Vec2>& pixels, const SkipOptions& options);

// The min over t in [tMin, tMax] of distance(ray.at(t)) to within `tolerance` (world units), and
// its t. distance must be 1-Lipschitz.
std::pair<double, double> rayDistance(const geometry::Ray& ray, double tMin, double tMax,
                                      const std::function<double(const Vec3&)>& distance,
                                      double tolerance);

// The whole stage from cast rays: on/off (noIntersect: all off), the depth-discontinuity split
// (casting midpoint rays), heights, candidates. Throws InputError on fewer than 2 samples.
VertexEstimate estimateVertices(const SkipScene& scene, const view::Camera& camera,
                                std::vector<RaySample> samples, const SkipOptions& options);

// resampleStroke + castRays + estimateVertices.
VertexEstimate estimateVertices(const SkipScene& scene, const view::Camera& camera,
                                const std::vector<Vec2>& strokePixels, const SkipOptions& options);

}  // namespace skein::tools::skip
