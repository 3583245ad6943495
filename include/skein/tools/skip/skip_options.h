#pragma once
// The options of Skippy's inference (skippy.txt, Sec. 4-7): sampling, on/off classification, the
// segment graph, the path's weights and the active-contour smoothing. Paper values are marked.

#include "skein/tools/tool_options.h"

#include <cstddef>

namespace skein::tools::skip {

struct SkipOptions : ToolOptions {
  // --- Vertex estimation (Sec. 4) ---
  double sampleSpacingPx = 10.0;  // pixels between resampled stroke points (paper: 5-15 px)
  // Consecutive on hits whose depth step (unit-cube workspace) is at least this many times their
  // screen step (unit-square screen) are checked for a depth discontinuity (paper: 3).
  double discontinuityRatio = 3.0;
  // The midpoint ray keeps such a pair together when its hit depth is within this fraction of the
  // pair's depth step from their average depth (paper: 40 % relative depth change).
  double midpointRelativeDepth = 0.4;
  // On sequences of at most this many rays are treated as off (tiny geometry ignored; the
  // paper's threshold, value not given; 0 = ignore nothing).
  std::size_t ignoredRays = 1;
  // Every ray counts as off: the stroke ignores geometry (the "no_intersect" modifier).
  bool noIntersect = false;
  // A stroke whose first and last resampled points are closer than this many sample spacings is
  // closed: its first and last segments are weighted as one (Sec. 6.1, "a small distance").
  double closeLoopSpacings = 1.5;

  // --- Segment graph (Sec. 5) ---
  // Candidate vertices of consecutive on rays connect when their depth step (unit cube) is at
  // most this many times their screen step (unit square): "similar distance from the camera".
  double connectDepthRatio = 3.0;
  // ... and their distance-field gradients make at most this angle, degrees ("similar gradient").
  double maxGradientAngleDeg = 60.0;
  // A turn of the off part of the 2D stroke sharper than this (degrees, over +-2 samples) is a
  // corner; an off segment with exactly one corner uses the sigmoid of Eq. 1, else linear depth.
  double cornerAngleDeg = 45.0;
  std::size_t extrapolationVertices = 4;  // on vertices averaged for the end slope (paper: 4)
  std::size_t maxBridgeSkip = 1;          // on sequences a bridge edge may skip (Sec. 5.3)

  // --- Hard limits: dense scenes cannot blow up (extra items are dropped, counted in stats) ---
  std::size_t maxCandidatesPerRay = 16;       // candidate vertices kept per ray (nearest first)
  std::size_t maxAlternativesPerSegment = 8;  // on segments (nodes) per on sequence
  std::size_t maxNodes = 4096;                // nodes of the segment graph
  std::size_t maxEdges = 65536;               // edges of the segment graph

  // --- Curve smoothing (Sec. 6.2, Eq. 4-6; used by curve construction) ---
  double alpha = 0.0039;              // continuity weight (paper: 0.0039)
  double beta = 0.011;                // smoothness weight (paper: 0.011)
  double gamma = 0.982;               // projection-on-the-sketch weight (paper: 0.982)
  double delta = 0.0019;              // height weight (paper: 0.0019)
  std::size_t liveIterations = 32;    // smoothing iterations while drawing (paper: 32)
  std::size_t finalIterations = 512;  // at most, after the stroke (paper: up to 512)
  // Smoothing stops when no vertex moved more than this fraction of the workspace size in an
  // iteration (vertices settled).
  double settleTolerance = 1e-5;

  // Throws InputError naming the first option out of range (non-finite, spacing <= 0, ratios
  // <= 0, angles outside (0, 180), zero limits, weights < 0).
  void validate() const;
};

}  // namespace skein::tools::skip
