#pragma once
// Where existing 3D curves cross a sketch surface (a plane or an extruded surface): the points
// the app shows on the active sketch surface and snaps strokes to.

#include "skein/geometry/extruded_surface.h"
#include "skein/geometry/plane.h"
#include "skein/types.h"

#include <vector>

namespace skein::geometry {

// One point where curve `curve` crosses a surface.
struct CurveCrossing {
  int curve = 0;                // index into the curves given
  int segment = 0;              // the crossing lies on points (segment, segment + 1) of it
  double segmentParameter = 0;  // in [0, 1] along that segment
  Vec3 point = Vec3::Zero();    // world space, on the curve
};

// Every crossing of each polyline with the plane, in curve order then along each curve. A vertex
// exactly on the plane counts once when the curve passes through; a curve lying in the plane or
// touching it from the positive side reports its contact points. Curves with fewer than 2 points
// have none.
std::vector<CurveCrossing> crossings(const std::vector<Polyline3>& curves, const Plane& plane);

// Every crossing of each polyline with the extruded surface (where its projection along the
// extrusion direction meets the generator's), in curve order then along each curve; parts running
// inside the surface are skipped. Pass the curves without the generator itself. Precondition: the
// surface is valid.
std::vector<CurveCrossing> crossings(const std::vector<Polyline3>& curves,
                                     const ExtrudedSurface& surface);

// Whether every point of `curve` lies within `tolerance` (world units) of the plane, or of the
// extruded surface (the distance across the extrusion direction to the generator): a curve drawn
// on the surface, whose "crossings" would be rounding noise. False for an empty curve.
// Precondition: the surface is valid.
bool liesOn(const Polyline3& curve, const Plane& plane, double tolerance);
bool liesOn(const Polyline3& curve, const ExtrudedSurface& surface, double tolerance);

}  // namespace skein::geometry
