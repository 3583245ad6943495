#pragma once
// What a SecondSkin stroke is classified and inferred against (secondskin.txt, Sec. 3): the
// geometry of the layers from the bottom up to the base layer (scene meshes, sketched surfaces and
// volumes) as ray and closest-point queries, its occluding contours in the stroke's view, the
// curves sketched on those layers (the feature curves a stroke may trace), and ray queries on the
// visible layers above the base (for the heights h_i of Sec. 3.2).

#include "skein/document/document.h"
#include "skein/scene/distance_field.h"
#include "skein/scene/ray_scene.h"
#include "skein/tools/tool_context.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <string>
#include <vector>

namespace skein::tools::shell {

// A curve of the base layer or a layer below it, which a stroke may trace (shape matching).
struct FeatureCurve {
  document::Id id;
  Polyline3 points;     // world space, as in the document
  double height = 0.0;  // world units above the base geometry (curve data "shell.height" when
                        // present, else the mean distance of its points to `ShellScene::base`)
  bool closed = false;  // the curve is a loop (document::Curve::closed)
};

// Everything a stroke is classified and inferred against. Plain data; `base` is borrowed.
struct ShellScene {
  view::Camera camera;  // the stroke's camera (its pixel frame is the stroke's)
  // Ray / closest-point queries on the layers up to the base layer (scene meshes and sketched
  // surfaces and volumes; cache.layerScene). Never null in a scene made by shellScene(); a test
  // may point it at any RayScene, which must outlive the ShellScene.
  const scene::RayScene* base = nullptr;
  // Ray queries on the visible layers above the base layer (cache.aboveScene: meshes, sketched
  // surfaces and volumes), the "higher geometric layers" of Sec. 3.2 whose nearest hits I_i give
  // the heights h_i. Borrowed like `base`; null or empty: there are none.
  const scene::RayScene* above = nullptr;
  // Occluding contours of those layers' meshes, sketched surfaces and sketched volumes in
  // `camera` (cache.occludingContours), cut into
  // the runs that the eye sees (contour points not hidden by `base`); world space.
  std::vector<Polyline3> contours;
  // The curves on the layers up to the base layer, in layer and curve order.
  std::vector<FeatureCurve> features;
  // The distance fields (cache.distanceField, borrowed like `base`) of the scene meshes on the
  // layers up to the base layer; empty when those layers hold sketched surfaces or volumes
  // (which have no field) or no meshes, and in a scene a test builds by hand. inferCurve marches
  // offset surfaces on them (exact beyond their bands) when they are given.
  std::vector<const scene::DistanceField*> baseFields;
};

// The scene for a stroke drawn in context.camera against `baseLayer` and the layers below it
// (throws InputError when there is no such layer). Uses context.cache for the ray scene and the
// contours (the visible contour runs are cached per camera, too); the scene's `base` reference is
// valid until the next edit or camera event, like the cache's values.
ShellScene shellScene(const ToolContext& context, const std::string& baseLayer);

// The visible runs of `contours` seen by `camera`: a contour point is visible when the first
// hit of `base` along the ray from the eye to it is no nearer than the point less `tolerance`
// world units (0 = 1e-3 of base's bounding-box diagonal). Runs of fewer than two points go. A
// closed contour (first point repeated at the end) seen whole stays closed; one hidden in places
// but seen across its seam gives one run through the seam.
std::vector<Polyline3> visibleContourRuns(const std::vector<Polyline3>& contours,
                                          const view::Camera& camera, const scene::RayScene& base,
                                          double tolerance = 0.0);

}  // namespace skein::tools::shell
