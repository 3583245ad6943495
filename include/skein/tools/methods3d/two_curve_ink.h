#pragma once
// Multi-stroke inking of the two 2D curves of a two-curve method (symmetric, epipolar; ILoveSketch
// "3D curve sketching" with its "multi-stroke 2D NURBS curve sketching"). Each curve is inked by
// the ink service (ink::inkStroke) on the view plane through its camera's target: while wet it is
// a document curve of type kTwoCurveInkType that more strokes refine, carrying its 2D curve as a
// FirstStroke (kTwoCurveInkKey). When the first curve dries (decided by at_ms at the next stroke,
// a tap or the tool's dry command; at once for a stroke without a time) it leaves the document
// and becomes the pending first curve (tool state `key`). The second curve builds the 3D curves
// at its first stroke, and each stroke refining it rebuilds them in place; when it dries it
// leaves the document and the state is cleared. Every stroke is one edit (one undo step).

#include "skein/document/edit.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/tool_context.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skein::tools::methods3d {

// The type of a 2D curve being inked by a two-curve method (on its camera's view plane).
inline constexpr const char* kTwoCurveInkType = "two_curve_ink";
// Curve data of such a curve: its strokes, camera and inked 2D curve (a FirstStroke).
inline constexpr const char* kTwoCurveInkKey = "two_curve.ink";

// What differs between the two-curve methods.
struct TwoCurveMethod {
  std::string inkTool;  // the tool of the 2D curves being inked ("symmetric", "auto.epipolar")
  std::string key;      // the tool-state key of the pending first curve
  std::string what;     // for messages: "symmetric", "epipolar"
  // Why a second curve may not be drawn in `camera` after a first curve drawn in `firstCamera`
  // (nullopt: it may).
  std::function<std::optional<std::string>(const view::Camera& firstCamera,
                                           const view::Camera& camera)>
      refuseSecond;
  // The 3D curves of the pair, in the order they are added; fills outcome's detail when given.
  // Throws InputError when the curves give no reconstruction.
  std::function<std::vector<document::Curve>(const FirstStroke& first, const FirstStroke& second,
                                             StrokeOutcome* outcome)>
      build;
};

// The ink service's options for the 2D curves: each stroke fitted closer than ink's (0.1 px over
// 4 px, twoCurveFitOptions; the averaged curve refitted within 0.1 px), because depth along the
// epipolar lines amplifies pixel deviations where the strokes run near the lines.
ink::InkOptions twoCurveInkOptions();

// The edit of one stroke of a two-curve method drawn with context.camera (see the header
// comment). Throws InputError when the stroke cannot be fitted, when refuseSecond refuses it, or
// as build does.
document::Edit twoCurveStroke(const ToolContext& context, const ToolRequest& request,
                              const TwoCurveMethod& method, const ink::InkOptions& options);

// The edit that dries the method's wet 2D curve now (a tap, the dry command): a first curve
// becomes the pending first curve, a second one leaves its built curves as they are; any other
// wet curve dries as ink::dryWetCurve does. Empty when nothing is wet or waiting.
document::Edit dryTwoCurveInk(const document::Document& doc, const TwoCurveMethod& method);

// The first curve as the next stroke would see it, for previews, guides and refusals: the pending
// first curve (state `key`), else the method's first curve being inked (wet, or dried by a tap).
std::optional<FirstStroke> firstCurve(const document::Document& doc, const TwoCurveMethod& method);

// Whether `c` is a 2D curve being inked by a two-curve method (not a model curve).
bool isTwoCurveInk(const document::Curve& c);

}  // namespace skein::tools::methods3d
