#pragma once
// Sketch-surface methods (ILoveSketch, Figs. 12-14): a pixel stroke projected onto a sketch
// surface, an orthographic plane or an (orthographic or oblique) extruded surface, point by
// point along the camera's rays.

#include "skein/geometry/bspline.h"
#include "skein/geometry/extruded_surface.h"
#include "skein/geometry/plane.h"
#include "skein/geometry/principal_axis.h"
#include "skein/types.h"
#include "skein/view/camera.h"

namespace skein::view {

// The plane through point orthogonal to a principal axis (the orthographic plane method).
geometry::Plane orthographicPlane(const Vec3& point, geometry::Axis normal);

// The 3D curve of a stroke drawn on a plane: each sample's ray meets the plane. Throws
// InputError naming the first sample whose ray misses (parallel to the plane, or the plane
// behind the camera), an invalid camera or plane, or a stroke with fewer than 2 finite samples.
Polyline3 projectStroke(const Camera& camera, const geometry::Polyline2& stroke,
                        const geometry::Plane& plane);

// The 3D curve of a stroke drawn on an extruded surface: each sample's ray meets it at its hit
// nearest the eye. Throws InputError naming the first sample whose ray misses (parallel to the
// extrusion, beside the surface, or with the surface behind the camera), an invalid camera or
// surface, or a stroke with fewer than 2 finite samples.
Polyline3 projectStroke(const Camera& camera, const geometry::Polyline2& stroke,
                        const geometry::ExtrudedSurface& surface);

// The same for a fitted stroke sampled at `samples` (>= 2) evenly spaced parameters.
Polyline3 projectStroke(const Camera& camera, const geometry::BSpline2& stroke,
                        const geometry::Plane& plane, int samples = 200);
Polyline3 projectStroke(const Camera& camera, const geometry::BSpline2& stroke,
                        const geometry::ExtrudedSurface& surface, int samples = 200);

}  // namespace skein::view
