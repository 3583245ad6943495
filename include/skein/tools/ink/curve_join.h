#pragma once
// How a new stroke meets the dry curves, seen in the pixels of the stroke's camera (ILoveSketch's
// pen-and-paper curves): an oversketch (Baudel) replaces the part of one curve drawn over, or
// extends it past an end; a repair stroke over the ends of two tangent curves joins them; a new
// curve that starts or ends tangentially at a curve's end connects to it automatically when it
// settles. Pure 2D decisions
// on plain data; the ink service turns them into edits (see ink_service.h, docs/ink.md).

#include "skein/types.h"

#include <optional>
#include <vector>

namespace skein::tools::ink {

// Pixels. The paper gives no numbers; these are sized against the 25 px of the refinement test.
struct JoinOptions {
  double nearDistance = 15.0;     // px: a stroke sample this close to a curve lies on it
  double runLength = 15.0;        // px: an end of the stroke lies along a curve when the stroke's
                                  // first (last) runLength px lie on it, moving along it (at least
                                  // half as far along the curve) ...
  double junctionAngle = 30.0;    // degrees: ... within this angle of its tangent
  double endSnap = 5.0;           // px: a stroke end this close (along the curve) to a curve end,
                                  // or arriving there, starts or ends at that end (no junction)
  double redrawCoverage = 0.9;    // a stroke past both ends of a curve redraws it when this share
                                  // of the curve lies on the stroke
  double connectDistance = 10.0;  // px: a new curve starting this close to a curve's end ...
  double connectAngle = 25.0;     // degrees: ... leaving along its end tangent within this angle
                                  // connects to it
  double probeSpacing = 2.0;      // px between the stroke samples compared with the curves
};

// A dry curve as the stroke's camera sees it: pixels of points of its spline, in order, with
// their spline parameters (increasing, at least 2).
struct SeenCurve {
  std::vector<Vec2> pixels;
  std::vector<double> parameters;
};

// A junction of the stroke with a curve: the curve's parameter there, and whether the curve runs
// the stroke's way there (false: it runs against the stroke).
struct JoinEnd {
  std::size_t curve = 0;  // index into the curves
  double parameter = 0.0;
  bool forward = true;
};

// What a stroke does to the curves it runs along. The stroke (reversed when `reverseStroke`, so
// that the target curve runs its way) replaces the target between the junctions: the head, the
// curve before the stroke's start, and the tail, the curve after its end; a missing end means
// the stroke starts (ends) the result, past the curve's end. A repair's head and tail are on two
// curves: the result replaces one and the other goes.
struct StrokeJoin {
  std::size_t target = 0;  // the curve the stroke runs along (the head's curve when both exist)
  std::optional<JoinEnd> head;
  std::optional<JoinEnd> tail;
  bool reverseStroke = false;
  bool repair = false;        // head and tail on two different curves
  double meanDistance = 0.0;  // px, over the stroke samples on the curves
};

// The oversketch or repair the stroke makes, or nullopt when it runs along no curve that way.
// `stroke` is the stroke's fitted curve in pixels (fewer than 2 distinct finite points: nullopt).
// A repair (both ends along two curves, running over the end of each) comes before a single
// curve's oversketch; among candidates the one closest on average wins, then the lowest index.
// Deterministic.
std::optional<StrokeJoin> findStrokeJoin(const std::vector<Vec2>& stroke,
                                         const std::vector<SeenCurve>& curves,
                                         const JoinOptions& options = {});

// An automatic connection: the curve a new stroke starts tangentially at an end of, the curve's
// parameter there, and which end (true: its end, so the stroke continues it; false: its start).
struct Connection {
  std::size_t curve = 0;
  double parameter = 0.0;
  bool atEnd = true;
};

// The connection of a new curve's first stroke (at least runLength px long), or nullopt.
std::optional<Connection> findConnection(const std::vector<Vec2>& stroke,
                                         const std::vector<SeenCurve>& curves,
                                         const JoinOptions& options = {});

// How a new curve (pixels, in its own direction) connects when it settles: it starts
// tangentially at an end of one curve (findConnection), ends tangentially at an end of one
// (findConnection of it reversed), or both. As a StrokeJoin of the curve: one end gives the target
// and its kept part (the target's direction kept: the curve reversed when it runs into the
// target's start or out of its end backwards); both, on two curves, a repair joining them (in
// the start curve's direction; the target is the head's curve, whichever way the new curve was
// drawn); both on one curve (a loop) only the start connects. Nullopt when
// neither end connects. Deterministic.
std::optional<StrokeJoin> findCurveConnection(const std::vector<Vec2>& curve,
                                              const std::vector<SeenCurve>& curves,
                                              const JoinOptions& options = {});

}  // namespace skein::tools::ink
