#pragma once
// ILoveSketch's axis widget ("Axis widget", Figs. 15-16): three world axes drawn at a 3D point,
// and what a span or flick crossing it chooses. Pure functions on plain data (a camera, the
// widget's point, pixel positions); the auto tool stores the choice (auto.method).
//
// The widget's axes are the +x, +y and +z world directions from its origin, each as long in the
// world as `axisLengthPx` pixels at the origin's view depth (so they foreshorten like any 3D
// segment). Choices (docs/methods3d.md, "The axis widget"):
// - a span whose chord crosses the images of two axes: the orthographic plane containing them,
//   normal to the third axis, through the origin (when it crosses all three: the plane that
//   faces the view most, the highest orthoPlaneSketchability);
// - a flick whose direction is within flickAxisToleranceDeg of an axis' image direction (either
//   way) and whose chord passes within axisLengthPx of the origin: the orthographic extrusion
//   along that axis;
// - any other flick starting within originRadiusPx of the origin: the oblique extrusion along
//   the flick's direction lifted to the view plane through the origin.

#include "skein/geometry/principal_axis.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace skein::tools::gestures {

// Sizes and tolerances of the widget, in pixels of the viewport the camera has.
struct AxisWidgetOptions {
  double axisLengthPx = 80.0;    // world length of each axis: this many px at the origin's depth
  double originRadiusPx = 12.0;  // a flick starting this close to the origin starts "at" it
  double flickAxisToleranceDeg =
      15.0;                     // a flick this close to an axis' image direction is along it
  double minAxisImagePx = 8.0;  // an axis image shorter than this is seen end-on: no direction
};

// One axis as the camera sees it: the pixels of the origin and of its tip.
struct AxisImage {
  geometry::Axis axis = geometry::Axis::X;
  Vec2 start = Vec2::Zero();  // the origin, px
  Vec2 end = Vec2::Zero();    // origin + worldLength * axis, px
  bool visible = false;       // false when the tip is behind the eye
  double lengthPx() const { return (end - start).norm(); }
};

// The widget in one camera.
struct AxisWidgetImage {
  Vec3 origin = Vec3::Zero();     // world
  double worldLength = 0;         // world length of each axis
  bool visible = false;           // false when the origin is behind the eye
  Vec2 originPx = Vec2::Zero();   // px
  std::array<AxisImage, 3> axes;  // x, y, z
};

// The widget at `origin` seen by `camera`. Throws InputError for a non-finite origin or
// options whose lengths are not positive.
AxisWidgetImage axisWidgetImage(const view::Camera& camera, const Vec3& origin,
                                const AxisWidgetOptions& options = {});

// The world segments of the widget's axes (x, y, z), for drawing: origin to origin + L axis.
std::array<std::pair<Vec3, Vec3>, 3> axisWidgetSegments(const AxisWidgetImage& widget);

// What a gesture on the widget chose.
enum class WidgetChoiceKind { None, OrthoPlane, OrthoExtrude, ObliqueExtrude };

struct WidgetChoice {
  WidgetChoiceKind kind = WidgetChoiceKind::None;
  geometry::Axis axis = geometry::Axis::Z;  // the plane's normal, or the extrusion axis
  Vec3 direction = Vec3::UnitZ();           // ObliqueExtrude: unit world direction
  std::string reason;                       // what decided, with the measured values
};

// The span from `start` to `end` (px) on the widget: OrthoPlane or None (with the reason).
WidgetChoice classifySpan(const view::Camera& camera, const AxisWidgetImage& widget,
                          const Vec2& start, const Vec2& end,
                          const AxisWidgetOptions& options = {});

// The flick from `start` to `end` (px) on the widget: OrthoExtrude, ObliqueExtrude or None.
WidgetChoice classifyFlick(const view::Camera& camera, const AxisWidgetImage& widget,
                           const Vec2& start, const Vec2& end,
                           const AxisWidgetOptions& options = {});

// The world direction of the pixel motion start -> end on the view plane through `depthPoint`
// (unit). Throws InputError when start == end or depthPoint is behind the eye (perspective).
Vec3 liftedDirection(const view::Camera& camera, const Vec2& start, const Vec2& end,
                     const Vec3& depthPoint);

// Where segments a0-a1 and b0-b1 cross: the parameters (s on a, t on b, both in [0, 1]), or
// nullopt when they do not (parallel segments never cross).
std::optional<std::pair<double, double>> segmentCrossing(const Vec2& a0, const Vec2& a1,
                                                         const Vec2& b0, const Vec2& b1);

}  // namespace skein::tools::gestures
