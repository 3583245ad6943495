#pragma once
// SecondSkin's 3D inference of a classified stroke piece (secondskin.txt, Sec. 3.2) and the
// fitness test that replaces a poor result by the fittest planar curve (Sec. 3.3). Pure functions
// of the pixels, the type, the contour match, the shell scene and the end constraints.
//
// Terms (Fig. 5): R_i is the camera ray through pixel s_i; B_i its first hit on the base
// geometry (ShellScene::base: the layers up to the base layer); S_i the point of R_i closest to
// the base geometry, at distance d_i; I_i the nearest hit of R_i on any geometric layer (the base
// or ShellScene::above) and h_i its height above the base geometry (0 when I_i = B_i). Heights
// are distances to the base geometry (Embree closest point), in world units.

#include "skein/geometry/bspline.h"
#include "skein/scene/level_set_ray.h"
#include "skein/tools/shell/curve_type.h"
#include "skein/tools/shell/shell_scene.h"
#include "skein/tools/shell/stroke_classifier.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <optional>
#include <string>
#include <vector>

namespace skein::tools::shell {

// What is known about one end of a piece before inference (snapping to a curve end or edge, BFS
// anchors through the curve graph). A known point fixes the end in 3D (world); a known height
// (world units above the base layer, >= 0) fixes the shell height there. A point without a height
// has the height of its distance to the base layer.
struct EndConstraint {
  std::optional<Vec3> point;
  std::optional<double> height;
};

struct InferenceOptions {
  // Fitness (Sec. 3.3), on the view depths z_i of the curve's points, z_max their maximum:
  double depthVariation = 0.4;  // ν: unfit when max |z_{i+1} - z_i| / z_max > ν (not smooth)
  double depthRatio = 0.5;      // μ: unfit when z_min / z_max < μ (overly foreshortened)
  // Depth smoothing along the rays (Sec. 3.2, last paragraph): passes of neighbour averaging
  // z_i <- (z_{i-1} + 2 z_i + z_{i+1}) / 4 of the interior points' view depths.
  int depthSmoothingIterations = 2;
  // A matched contour segment's view depths are smoothed along its own rays first, with this
  // many passes of the same averaging over its points: a mesh's occluding contour follows mesh
  // edges and zigzags in depth across the silhouette's triangles (seen from the side, a wobble).
  int contourSmoothingIterations = 8;
  // Shell projection bridges (a run of samples whose rays miss the offset surface): with
  // `hermiteBridges`, the bridge's depths along its rays are the minimum-skew view plane's plus
  // a cubic Hermite correction, zero at both joins, whose slopes (ray depth per stroke arc-length
  // fraction) make the bridge leave and meet the projected part with that part's depth slope, so
  // the curve turns smoothly there instead of kinking; false: the plane alone (the paper's
  // bridge). The correction's end slopes are clamped to `bridgeSlopeLimit` times the plane
  // bridge's 3D length (per unit of the bridge's own parameter), which keeps its bulge within a
  // quarter of that (half the bridge's length at the default; 1 gives a quarter and turns twice
  // as sharply at the joins): a ray grazing the offset surface has a near-infinite depth slope,
  // which a bridge should follow some way, not dive after.
  bool hermiteBridges = true;
  double bridgeSlopeLimit = 2.0;
  // Offset-surface crossings (scene::levelCrossings on the exact distance), as fractions of the
  // base geometry's bounding-box diagonal: the |t| accuracy of a crossing, the smallest march
  // step (a crossing that grazes the offset surface by less is missed and bridged), the reach of
  // each closest-point query (the distance is clamped there), and the march chunk after whose
  // first entering crossing the march stops.
  double crossingTolerance = 1e-4;
  double crossingMinStep = 1e-3;
  double crossingReach = 0.1;
  double crossingChunk = 0.25;
  // The distance to the base geometry that offset-surface crossings march on; empty: the exact
  // distance (Embree closest point on ShellScene::base). A distance field of the base meshes
  // (scene::fieldDistance over the cache's fields) is several times faster, accurate to about a
  // voxel. It must be 1-Lipschitz and never exceed the true distance by more than that accuracy.
  scene::DistanceFunction offsetDistance;
  // Closest point S_i of a ray to the base layer: ray samples across the base's bounds, then a
  // golden-section search around the best (to crossingTolerance).
  int closestRaySamples = 64;
};

// A piece's 3D curve.
struct InferredCurve {
  Polyline3 points;  // world; one point per pixel sample, in the stroke's order
  CurveType type = CurveType::ShellProjection;  // the type inferred (PlanarFallback when replaced)
  double height = 0.0;          // the shell height it was inferred at (world units; the mean of
                                // `heights` for types without one: contours, normal plane)
  std::vector<double> heights;  // each point's distance to the base layer (world units)
  bool fellBack = false;        // replaced by the fittest planar curve (fitness or forcePlanar)
  std::string detail;           // how it was inferred, for the model and the status line
};

// The 3D curve of one classified piece. `pixels`: the piece's samples (pixel frame of
// scene.camera, >= 2 distinct finite points); `type`: the (possibly swapped or forced) type, not
// PlanarFallback; `match`: the contour match when the piece matched one (used by ShellContour
// only); `start`/`end`: what is known about the piece's ends; `forcePlanar` (the space modifier):
// the planar reading (least-foreshortened XYZ plane through one known end point, the
// minimum-skew view plane through two, else the fittest planar curve of the type's reading).
// The result is depth-smoothed and passed through isFit(); an unfit curve is replaced by
// fittestPlanarCurve(). Throws InputError on bad pixels, a PlanarFallback type, no base layer, a
// NormalPlane piece with neither end on the geometry, or non-finite constraints.
InferredCurve inferCurve(const geometry::Polyline2& pixels, CurveType type,
                         const std::optional<ContourMatch>& match, const ShellScene& scene,
                         const EndConstraint& start, const EndConstraint& end, bool forcePlanar,
                         const InferenceOptions& options = {});

// The fitness test (Sec. 3.3) on the view depths of curve.points in `camera`: false when the
// max adjacent depth change over the max depth exceeds ν or min depth over max depth is below μ,
// or when a point is not in front of the camera. Curves with fewer than 2 points are unfit.
bool isFit(const InferredCurve& curve, const view::Camera& camera,
           const InferenceOptions& options = {});

// The fittest planar reading of `pixels` (Sec. 3.3): candidates are the minimum-skew view plane
// through `first` and `last` (when given and apart) and the three XYZ planes through each; a fit
// candidate beats an unfit one, then one through both ends, then the least foreshortened
// (largest z_min / z_max). Type PlanarFallback, fellBack true, heights from scene's base layer.
// Throws InputError when no candidate plane meets every pixel's ray in front of the camera.
InferredCurve fittestPlanarCurve(const geometry::Polyline2& pixels, const Vec3& first,
                                 const std::optional<Vec3>& last, const ShellScene& scene,
                                 const InferenceOptions& options = {});

}  // namespace skein::tools::shell
