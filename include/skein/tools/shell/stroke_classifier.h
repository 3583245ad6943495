#pragma once
// SecondSkin's classification of a 2D stroke over a base layer into curve types
// (secondskin.txt, Sec. 3.1 and Fig. 4), in this order:
//  1. shape matching against the scene's visible occluding contours and feature curves, projected
//     into the view → shell contour (matched);
//  2. on/off: a sample is on when its ray hits the base geometry. All off → shell contour
//     (unmatched); both ends off → shell projection / tangent plane; an end on → normal plane when
//     the stroke tangent at every on end aligns with the view-projected surface normal there,
//     else shell projection / tangent plane;
//  3. straightness: mean Menger curvature < ρ → tangent plane, else shell projection.
// Shape matching is tried on the whole stroke first (a match makes it one matched shell contour).
// Otherwise the stroke is cut at inflections and points of high curvature into parts that are
// classified on their own; adjacent parts of the same reading are joined again (the same type
// and match; shell projection next to tangent plane, the paper's interchangeable pair, decided
// by the straightness of their union; a normal plane part and an unmatched all-off part after
// it, the curve's continuation in the air), as are parts shorter than minPieceFraction; the
// union is classified again. Pieces that remain next to each other differ in type.

#include "skein/document/document.h"
#include "skein/geometry/bspline.h"
#include "skein/scene/ray_scene.h"
#include "skein/tools/shell/curve_type.h"
#include "skein/tools/shell/shell_scene.h"
#include "skein/types.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace skein::tools::shell {

// The classifier's thresholds; defaults are the paper's where it gives one. w = camera.width.
struct ClassifierOptions {
  double midpointFraction = 1.0 / 25;  // δmid = w/25 px: stroke / segment midpoint distance
  double averageFraction = 1.0 / 160;  // δavg = w/160 px: mean distance after alignment
  // ρ in 1/px: mean Menger curvature of the stroke in pixel coordinates, measured on the stroke
  // resampled every `curvatureSpacing` px (so that pen jitter does not count). 0.025 / px = a
  // mean radius of curvature of 40 px.
  double straightness = 0.025;
  double curvatureSpacing = 12.0;     // px between the samples the curvature is measured on
  double matchSamplesPerPixel = 0.5;  // S/2 equispaced samples, S = stroke arc length in px
  std::size_t minMatchSamples = 8;    // never fewer samples than this when matching
  std::size_t maxMatchSamples = 512;  // nor more
  // "A small tolerance for shape deviation with little or no global rotation": the alignment may
  // rotate the stroke by at most this many degrees and scale it by at most this factor either
  // way (else a stroke across a contour would match a tiny segment of it).
  double maxMatchRotationDegrees = 30.0;
  double maxMatchScale = 1.5;
  // Shape is not judged on strokes (pieces) shorter than this fraction of w (= δmid by default):
  // a short piece resembles any contour near it.
  double minMatchFraction = 1.0 / 25;
  // The same for a part of a stroke cut at inflections or corners (w/10 by default): the parts of
  // a wavy stroke are short arcs that resemble any nearby contour.
  double minPartMatchFraction = 1.0 / 10;
  // cos of the largest angle between the stroke tangent at an on end (pointing into the stroke)
  // and the view-projected outward surface normal there for "t ≈ n" (cos 25°).
  double normalAlignment = 0.906;
  // The projected normal must be at least this long (the sine of the angle between the normal
  // and the view ray); a normal pointing at the eye has no 2D direction to align with.
  double minProjectedNormal = 0.2;
  double tangentPixels = 12.0;  // px of arc length over which an end's tangent is measured
  // Cutting into parts: a point of high curvature turns by at least this many degrees within
  // `cornerWindow` px of arc length; an inflection separates arcs that each turn by at least
  // `inflectionDegrees`.
  double cornerDegrees = 70.0;
  double cornerWindow = 24.0;  // px
  double inflectionDegrees = 20.0;
  // Parts shorter than this fraction of the stroke's arc length join a neighbour.
  double minPieceFraction = 0.15;
};

// A contour or feature curve segment that a stroke (piece) traces.
struct ContourMatch {
  bool feature = false;    // true: ShellScene::features[index]; false: ShellScene::contours[index]
  std::size_t index = 0;   // which contour or feature curve
  document::Id featureId;  // the feature curve's id; "" for a contour
  // The 3D segment between the curve points nearest (in the view) the stroke's start and end
  // points, ordered from the start's to the end's; world space, at least two points.
  Polyline3 segment;
  double midpointDistance = 0.0;  // px between the stroke's and the segment's arc-length midpoints
  double meanDistance = 0.0;      // px: mean sample distance after the similarity alignment
};

// What the classifier saw at one input sample.
struct StrokeSample {
  bool on = false;                // the sample's ray hits the base geometry
  std::optional<scene::Hit> hit;  // the first hit (refined), when on
};

// A run of stroke samples of one type.
struct StrokePiece {
  std::size_t first = 0;  // inclusive range of input sample indices; consecutive pieces share
  std::size_t last = 0;   // their boundary sample (piece k's last == piece k+1's first)
  CurveType type = CurveType::ShellProjection;  // never PlanarFallback (that is inference's)
  std::optional<ContourMatch> match;            // set for a matched shell contour only
  bool startOn = false;                         // samples[first].on
  bool endOn = false;                           // samples[last].on
  double meanCurvature = 0.0;  // 1/px, the straightness measure of the piece (see options)
};

// The classification of one stroke: one sample per input sample, and pieces covering them all
// in order (at least one).
struct Classification {
  std::vector<StrokeSample> samples;
  std::vector<StrokePiece> pieces;
  // The sample indices where the stroke was cut at inflections and points of high curvature,
  // increasing, before parts of one reading were joined again (empty when the whole stroke
  // matched a contour). A closed stroke's loop is cut at these (shell_tool.h).
  std::vector<std::size_t> cuts;
};

// Classifies a stroke. `pixels`: the stroke samples in scene.camera's pixel frame (y down, as
// document::Stroke), at least two distinct points, all finite; scene.base non-null (it may be
// empty: then every sample is off). Throws InputError saying what was expected and found.
// Deterministic.
Classification classifyStroke(const geometry::Polyline2& pixels, const ShellScene& scene,
                              const ClassifierOptions& options = {});

}  // namespace skein::tools::shell
