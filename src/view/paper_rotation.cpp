#include "skein/view/paper_rotation.h"

#include "skein/view/paper_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skein::view {
namespace {

constexpr double kDegreeInRadians = std::numbers::pi / 180.0;

}  // namespace

std::string_view strokeShapeName(StrokeShape shape) {
  switch (shape) {
    case StrokeShape::Line:
      return "line";
    case StrokeShape::MediumArc:
      return "medium_arc";
    case StrokeShape::SmallArc:
      return "small_arc";
  }
  return "line";
}

PaperRotation comfortableRotation(const std::vector<Vec2>& strokePx,
                                  const ComfortOptions& options) {
  PaperRotation out;
  if (strokePx.size() < 2) {
    return out;
  }
  Vec2 lo = strokePx.front();
  Vec2 hi = strokePx.front();
  for (std::size_t i = 0; i < strokePx.size(); ++i) {
    lo = lo.cwiseMin(strokePx[i]);
    hi = hi.cwiseMax(strokePx[i]);
    if (i > 0) {
      out.lengthPx += (strokePx[i] - strokePx[i - 1]).norm();
    }
  }
  out.pivotPx = 0.5 * (lo + hi);
  // Screen coordinates with y up, so that directions are counter-clockwise as seen.
  auto up = [](const Vec2& p) { return Vec2(p.x(), -p.y()); };
  const Vec2 a = up(strokePx.front());
  const Vec2 chord = up(strokePx.back()) - a;
  out.chordPx = chord.norm();
  if (out.chordPx < options.minChordPx || out.chordPx < options.minChordToLength * out.lengthPx) {
    return out;
  }
  const Vec2 along = chord / out.chordPx;
  const Vec2 normal(-along.y(), along.x());  // left of the chord
  double sagitta = 0.0;
  for (const Vec2& p : strokePx) {
    const double d = (up(p) - a).dot(normal);
    if (std::abs(d) > std::abs(sagitta)) {
      sagitta = d;
    }
  }
  out.sagittaRatio = std::abs(sagitta) / out.chordPx;
  const double mirror = options.leftHanded ? -1.0 : 1.0;
  auto mirrored = [mirror](double deg) { return mirror > 0 ? deg : 180.0 - deg; };
  double turn = 0.0;
  if (out.sagittaRatio < options.arcSagittaRatio) {
    out.shape = StrokeShape::Line;
    double axis = std::atan2(along.y(), along.x()) / kDegreeInRadians;
    axis = std::fmod(axis + 360.0, 180.0);
    out.directionDeg = axis;
    // Either way along the line will do: the smaller turn, within (-90, 90].
    turn = mirrored(options.lineAxisDeg) - axis;
    turn = std::fmod(std::fmod(turn, 180.0) + 270.0, 180.0) - 90.0;
  } else {
    out.shape =
        out.chordPx < options.smallArcChordPx ? StrokeShape::SmallArc : StrokeShape::MediumArc;
    const Vec2 bulge = sagitta > 0 ? normal : Vec2(-normal);
    out.directionDeg = std::atan2(bulge.y(), bulge.x()) / kDegreeInRadians;
    const double comfortable =
        out.shape == StrokeShape::SmallArc ? options.smallArcBulgeDeg : options.mediumArcBulgeDeg;
    turn =
        wrapAngle((mirrored(comfortable) - out.directionDeg) * kDegreeInRadians) / kDegreeInRadians;
  }
  out.radians = wrapAngle(turn * kDegreeInRadians);
  out.rotate = std::abs(turn) >= options.minRotationDeg;
  return out;
}

}  // namespace skein::view
