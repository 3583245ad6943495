#pragma once
// Skippy's curve construction (Krs et al. 2017, section 6): the points of the best path through
// the segment graph become a centripetal Catmull-Rom curve, which is resampled at equal 3D arc
// length and smoothed by an active contour (Kass et al. 1988) whose external energy keeps the
// curve's projection on the sketch and its distance from the geometry at the stroke's height.
// Pure functions on plain data: 3D points, the pixels they were sketched at, heights, a camera
// and a distance function.

#include "skein/scene/layered_distance.h"
#include "skein/scene/level_set_ray.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace skein::tools::skip {

// The distance function's value at a point and its unit gradient (away from the geometry; zero
// where undefined), from one query: the pair the height term needs at each vertex. The second
// argument is a likely upper bound of the distance (infinity when unknown) that an exact query
// may search within first (scene::layeredDistanceAndGradient's `reach`).
using GradientFunction = std::function<scene::DistanceAndGradient(const Vec3&, double)>;

// How the smoothing integrates the paper's gradient descent on its energy.
enum class SmoothingSolver {
  // Backward (implicit) Euler on the same gradient flow: one sparse solve (banded, or cyclic for
  // a loop; the height and continuity terms linearized) covers a frame's iterationsPerFrame
  // steps of size `step`. The same stopping rule, a few solves instead of hundreds of sweeps.
  ImplicitFlow,
  // The paper's explicit gradient descent (Sec. 6.2): iterationsPerFrame steps a frame.
  GradientDescent,
};

// The weights and iteration counts of the smoothing (the paper's values; they sum to 1).
struct SmoothingOptions {
  double alpha = 0.0039;        // continuity: |dv/ds|^2 (prefers equal spacing)
  double beta = 0.011;          // smoothness: |d2v/ds2|^2
  double gamma = 0.982;         // sketch: the vertex's distance from its sketch ray
  double delta = 0.0019;        // height: |d(v) - h|
  int drawingIterations = 32;   // iterations while the stroke is drawn
  int iterationsPerFrame = 32;  // after the stroke, iterations per round until settled
  int maxIterations = 512;      // after the stroke, at most this many iterations
  // Settled when no vertex moved more than this fraction of the 3D spacing in one round.
  double settleTolerance = 1e-3;
  double settleDistance = 0.0;  // world units; > 0 replaces settleTolerance x spacing
  // Gradient-descent step of the continuity, smoothness and height terms (stable below
  // 2 / (4 alpha + 16 beta + delta)); the stiff sketch term takes an implicit step of this size.
  double step = 8.0;
  int samplesPerSpan = 8;  // Catmull-Rom samples per span before the 3D resampling
  SmoothingSolver solver = SmoothingSolver::ImplicitFlow;  // same flow, far fewer sweeps
  // ImplicitFlow: descent iterations one backward-Euler frame covers (after the stroke, 512 are
  // 4 frames; the drawing's 32, one).
  int implicitFrameIterations = 128;
};

// What to build a curve from: one 3D point per resampled stroke sample (the best path), the
// pixel that sample was sketched at (the camera's viewport pixels) and the curve's height there
// (world distance from the geometry). All three have the same size, >= 2.
struct CurveConstructionInput {
  std::vector<Vec3> points;
  std::vector<Vec2> pixels;
  std::vector<double> heights;
  bool closed = false;    // the stroke closes on itself (the curve is a loop)
  bool pinFirst = false;  // keep the first vertex where it is (a redraw's fixed end)
  bool pinLast = false;   // keep the last vertex where it is
};

// A constructed curve: its vertices at equal 3D spacing, and for each the fractional index into
// the input samples it came from (its sketch ray and height interpolate those samples').
struct ConstructedCurve {
  Polyline3 points;
  std::vector<double> sampleParameter;  // in [0, n - 1] (n = input size); n for a loop's wrap
  double spacing = 0.0;                 // world distance between consecutive vertices
  // Gradient-descent iterations run (an implicit frame counts as iterationsPerFrame of them).
  int iterations = 0;
  bool settled = false;  // the last round moved no vertex beyond the tolerance
};

// The point at t in [0, 1] on the centripetal Catmull-Rom span from p1 to p2 (p0 and p3 are its
// neighbours); coincident points are allowed.
Vec3 catmullRomPoint(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double t);

// The centripetal Catmull-Rom curve through `points`, `samplesPerSpan` (>= 1) samples a span; it
// passes through every point (sample k * samplesPerSpan is points[k]). The end spans use a
// mirrored neighbour; a closed curve wraps (and ends where it began). Throws InputError for
// fewer than 2 points or samplesPerSpan < 1.
Polyline3 catmullRom(const Polyline3& points, int samplesPerSpan, bool closed = false);

// Builds the curve (Catmull-Rom, 3D resampling to the input's sample count, smoothing). `drawing`
// runs options.drawingIterations; otherwise rounds (frames) of iterationsPerFrame until settled
// or maxIterations, either solver. `distance` may be empty (no geometry: the height term is left
// out); `gradient`, when given, is distance's gradient (one query a vertex instead of three forward
// differences). Throws InputError for mismatched sizes, fewer than 2 points or non-finite values.
ConstructedCurve constructCurve(const CurveConstructionInput& input, const view::Camera& camera,
                                const scene::DistanceFunction& distance,
                                const SmoothingOptions& options, bool drawing,
                                const GradientFunction& gradient = {});

// Runs `iterations` smoothing iterations on `curve` in place (its sampleParameter gives each
// vertex's sketch ray and height from `input`); returns the largest vertex move of the last
// iteration, in world units. `gradient` as in constructCurve (may be empty). Large curves evaluate
// the distance in parallel (each vertex on its own: the same result on any thread count). Used by
// constructCurve; exposed for tests and incremental callers.
double smoothCurve(ConstructedCurve& curve, const CurveConstructionInput& input,
                   const view::Camera& camera, const scene::DistanceFunction& distance,
                   const SmoothingOptions& options, int iterations,
                   const GradientFunction& gradient = {});

// Integrates the smoothing's gradient flow on `curve` in place over the time of `iterations`
// descent steps of size options.step, by backward-Euler frames of
// options.implicitFrameIterations steps (the last shorter), the energy linearized at each
// frame's start; a frame that would raise the energy is retried over a shorter time. Stops
// early, settled, when a frame's largest vertex move over its iterations is at most `settle`
// (world units: the per-iteration move, as smoothCurve measures it); curve.iterations counts
// the steps covered. Returns that per-iteration move of the last frame. Pinned ends stay;
// `gradient` as in constructCurve. Deterministic on any thread count.
double solveCurve(ConstructedCurve& curve, const CurveConstructionInput& input,
                  const view::Camera& camera, const scene::DistanceFunction& distance,
                  const SmoothingOptions& options, int iterations, double settle,
                  const GradientFunction& gradient = {});

// The smoothing energy of `curve` (world units squared): alpha/2 sum (|edge| - mean edge)^2 +
// beta/2 sum |second difference|^2 + gamma/2 sum (distance from the sketch ray's line)^2 +
// delta/2 sum (d(v) - h)^2 (the last left out when `distance` is empty). Both solvers lower it.
double smoothingEnergy(const ConstructedCurve& curve, const CurveConstructionInput& input,
                       const view::Camera& camera, const scene::DistanceFunction& distance,
                       const SmoothingOptions& options);

}  // namespace skein::tools::skip
