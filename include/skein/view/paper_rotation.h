#pragma once
// Automatic paper rotation (ILoveSketch, Fig. 8): the turn of the paper that makes a stroke
// comfortable to draw again, from the stroke's length, curvature and direction on screen.
//
// The paper's figure shows comfortable directions for three kinds of stroke (Fig. 8a, d, g) but
// gives no numbers; ours, for a right-handed designer, follow the arm's pivots: near-straight
// strokes are drawn from the shoulder along a shallow lower-left to upper-right axis; medium arcs
// pivot on the elbow, below and right of the pen, so they bulge up and to the left; small arcs
// pivot on the wrist and bulge upwards. A left-handed designer gets the mirror image.
#include "skein/types.h"

#include <string_view>
#include <vector>

namespace skein::view {

enum class StrokeShape { Line, MediumArc, SmallArc };

// "line", "medium_arc", "small_arc".
std::string_view strokeShapeName(StrokeShape shape);

struct ComfortOptions {
  double arcSagittaRatio = 0.08;     // sagitta / chord at or above which a stroke is an arc
  double smallArcChordPx = 220.0;    // arcs with a shorter chord (pixels) are small arcs
  double lineAxisDeg = 30.0;         // comfortable axis of near-straight strokes (ccw from +x)
  double mediumArcBulgeDeg = 135.0;  // comfortable bulge direction (chord to arc) of medium arcs
  double smallArcBulgeDeg = 90.0;    // ... of small arcs
  double minChordPx = 30.0;          // shorter strokes (dots, ticks): no rotation
  double minChordToLength = 0.35;    // chord / length below this (loops, circles): no rotation
  double minRotationDeg = 5.0;       // a smaller turn is not worth it: no rotation
  bool leftHanded = false;           // mirror the comfortable directions (x -> -x)
};

// What comfortableRotation() found.
struct PaperRotation {
  bool rotate = false;  // false: the stroke is comfortable already, or has no direction
  StrokeShape shape = StrokeShape::Line;
  double radians = 0.0;       // the turn of the paper, counter-clockwise as seen, in (-pi, pi]
  Vec2 pivotPx{0.0, 0.0};     // the turn's centre: the middle of the stroke's bounding box
  double lengthPx = 0.0;      // the stroke's arc length
  double chordPx = 0.0;       // the distance between its ends
  double sagittaRatio = 0.0;  // its largest signed distance from the chord / chord (curvature)
  double directionDeg = 0.0;  // a line's axis in [0, 180), or an arc's bulge direction,
                              // ccw from screen +x (y up)
};

// The turn of the paper that brings a stroke (pixels, y down, in drawing order) to the
// comfortable direction of its shape: a line's axis (either way along it, so at most 90 degrees)
// or an arc's bulge. Strokes with fewer than two distinct points, too short, or nearly closed
// give rotate = false.
PaperRotation comfortableRotation(const std::vector<Vec2>& strokePx,
                                  const ComfortOptions& options = {});

}  // namespace skein::view
