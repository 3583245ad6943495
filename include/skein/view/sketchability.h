#pragma once
// Sketchability (ILoveSketch, "Sketchability" and Appendix): how well a view shows the sketch
// surface a method projects strokes onto, in [0, 1]. Every method's surface is treated as a
// reference curve extruded along a direction; sketchability is the summed apparent area of the
// two faces of its bounding box that contain the extrusion direction, over the largest area those
// faces can show:
//   S = (dV |l . v| + dU |m . v|) / sqrt(dU^2 + dV^2)
// with dU, dV the box's extents across the extrusion along its unit face normals l, m, and v the
// unit view vector from the box centre a to the eye, (e - a) / |e - a| (for an orthographic
// camera, -forward). The extrusion length cancels out. See docs/methods3d.md for the two-curve
// methods' reference surface (the paper's Table 3 is not in our copy).

#include "skein/geometry/bspline.h"
#include "skein/geometry/plane.h"
#include "skein/geometry/principal_axis.h"
#include "skein/types.h"
#include "skein/view/camera.h"

namespace skein::view {

// The extruded bounding box the Appendix measures.
struct SketchabilityBox {
  Vec3 center = Vec3::Zero();  // the look-at point a, world space
  Vec3 uAxis = Vec3::UnitX();  // l: unit, across the extrusion
  Vec3 vAxis = Vec3::UnitY();  // m: unit, across the extrusion and orthogonal to l
  double uExtent = 0;          // dU, world units along l, >= 0
  double vExtent = 0;          // dV, world units along m, >= 0
};

// The Appendix ratio for a unit view vector, clamped to [0, 1]. Precondition: dU + dV > 0.
double sketchability(const SketchabilityBox& box, const Vec3& viewVector);

// The unit vector from lookAt towards the eye (perspective) or -forward() (orthographic).
// Throws InputError when the eye is at lookAt.
Vec3 viewVector(const Camera& camera, const Vec3& lookAt);

// The axis-aligned box of a curve extruded along a principal axis: l, m the other two axes in
// cyclic order (x: y, z; y: z, x; z: x, y). Throws InputError for an empty or non-finite curve or
// one with no extent across the axis.
SketchabilityBox axisAlignedBox(const Polyline3& curve, geometry::Axis extrusion);

// The box of a curve extruded along any direction: the curve's points projected onto the plane
// orthogonal to it, l and m their principal axes (largest spread first), extents their ranges.
// Throws InputError for an empty or non-finite curve, a zero direction, or a curve with no
// extent across the direction.
SketchabilityBox extrusionBox(const Polyline3& curve, const Vec3& direction);

// Orthographic plane: |n . v|, v from the plane's point (the selected point) to the eye.
double orthoPlaneSketchability(const Camera& camera, const geometry::Plane& plane);

// Orthographic extruded surface of curve along a principal axis (axis-aligned box).
double orthoExtrudeSketchability(const Camera& camera, const Polyline3& curve, geometry::Axis axis);

// Oblique extruded surface of curve along direction (extrusionBox).
double obliqueExtrudeSketchability(const Camera& camera, const Polyline3& curve,
                                   const Vec3& direction);

// The first stroke's surface as the two-curve methods see it: the stroke placed on the first
// camera's view plane through its target (curve C1), extruded along the line from the first eye
// to the centre of its bounding box in that plane (forward() for orthographic).
SketchabilityBox firstStrokeBox(const Camera& first, const geometry::Polyline2& firstStroke);

// Two-view epipolar: the first stroke's box (firstStrokeBox) seen from `current`.
double twoViewSketchability(const Camera& current, const Camera& first,
                            const geometry::Polyline2& firstStroke);

// Single-view symmetric epipolar: the mirror image about the plane of the first stroke's box
// (the surface of the mirrored view, Fig. 23c) seen from `current`; `first` is the camera the
// first stroke was drawn in (the current one while both strokes are drawn in one view).
double symmetricSketchability(const Camera& current, const Camera& first,
                              const geometry::Polyline2& firstStroke, const geometry::Plane& plane);

}  // namespace skein::view
