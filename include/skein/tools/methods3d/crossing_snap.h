#pragma once
// Curve networks on sketch surfaces (ILoveSketch, "3D curve sketching"): where the existing 3D
// curves cross the active sketch surface (a plane or an extruded surface), for the app to mark,
// and the snap of a stroke's curve to them: a stroke that ends near a crossing's image makes its
// curve end exactly at the crossing, so the new curve and the crossed one meet in 3D.

#include "skein/geometry/extruded_surface.h"
#include "skein/geometry/plane.h"
#include "skein/tools/methods3d/surface_preview.h"
#include "skein/tools/tool.h"

#include <vector>

namespace skein::tools::methods3d {

// The paper shows the crossings ("Display of {sketch surface ∩ 3D curves}") but gives no snap
// numbers; these are ours.
struct SnapOptions {
  // px: a stroke end this close to a crossing's image snaps to it: between the ink's
  // connectDistance (10 px) and nearDistance (15 px) (ink::JoinOptions), about the marker's size.
  double radiusPx = 12.0;
  // px: the curve follows its pulled end over this much of its arc (as the ink's C1 splices fade
  // in over 40 px, InkOptions::splice), at most half the curve; in world units by the curve's
  // world length per pixel in the stroke's camera.
  double falloffPx = 40.0;
  // A curve whose every point lies this close to the surface (a share of the curve's size) is
  // on it (drawn on it, to the ink's fitting tolerances): it has no crossings with it.
  double onSurfaceShare = 0.005;
  // A crossing where the curve stays that close to the surface for this share of its size on
  // either side runs along the surface (a curve drawn partly on it, whose polyline and the
  // surface's cross back and forth by rounding): no crossing. True crossings at less than about
  // 3 degrees (asin(0.005 / 0.1)) are left out with them; they are ill-conditioned anyway.
  double alongShare = 0.1;
};

// Where a curve of the document crosses the active sketch surface.
struct SurfaceCrossing {
  document::Id curve;
  Vec3 point = Vec3::Zero();  // world space, on the curve and on the surface

  bool operator==(const SurfaceCrossing&) const = default;
};

// The crossings of `plane` with the document's curves on the current sketchbook page, in layer
// and curve order, leaving out curves that lie on the plane (SnapOptions::onSurfaceShare) and
// crossings of curves that run along it there (alongShare).
std::vector<SurfaceCrossing> surfaceCrossings(const document::Document& doc,
                                              const geometry::Plane& plane,
                                              const SnapOptions& options = {});

// The same for an extruded surface, leaving out its generator curve too. Precondition: the
// surface is valid.
std::vector<SurfaceCrossing> surfaceCrossings(const document::Document& doc,
                                              const geometry::ExtrudedSurface& surface,
                                              const document::Id& generator,
                                              const SnapOptions& options = {});

// The crossings' points, in order (the markers the app draws).
Polyline3 crossingPoints(const std::vector<SurfaceCrossing>& crossings);

// Snaps the curves this stroke made in `edit` and in request.outcome's follow-ups (added or
// replaced curves whose last stroke is this one: new, refined, oversketched or connected). A
// stroke end whose pixel is within radiusPx of a crossing's image (the nearest wins) snaps the
// curve's end nearest that image (when that end is within 2 radiusPx of it; otherwise the stroke
// end is not the curve's end); a refined or redrawn curve whose old end lay on a crossing keeps
// it the same way. The end moves exactly onto the crossing (geometry::pullPolylineEnd,
// pullSplineEnd for its world spline), the rest follows over falloffPx; pulled points are put
// back on the surface through their pixels by `reproject` (may be empty: on a plane they stay on
// it). Appends "snapped <start|end> of <curve> to the crossing of <curve> at (x, y, z)" to the
// outcome's detail. Leaves everything else bit for bit as it was. Deterministic.
void snapToCrossings(const ToolContext& context, const ToolRequest& request, document::Edit& edit,
                     const std::vector<SurfaceCrossing>& crossings, const PixelProjector& reproject,
                     const SnapOptions& options = {});

}  // namespace skein::tools::methods3d
