#pragma once
// The `shell` tool: SecondSkin's layered sketching (secondskin.txt, Fig. 4). A stroke drawn over
// the base layer is classified (stroke_classifier.h), its pieces' ends are anchored in context
// (shell_context.h), each piece is inferred in 3D and checked for fitness (shell_inference.h),
// and every piece becomes a curve of the drawing layer with the type inferred.

#include "skein/geometry/plane.h"
#include "skein/tools/shell/curve_type.h"
#include "skein/tools/shell/shell_context.h"
#include "skein/tools/shell/shell_inference.h"
#include "skein/tools/shell/stroke_classifier.h"
#include "skein/tools/tool.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace skein::tools::shell {

// Options of "shell": {"force_type": "shell_contour" | "shell_projection" | "tangent_plane" |
// "normal_plane"} (every piece read as that type), {"symmetry": {"point": [x, y, z], "normal":
// [x, y, z]}} (every new curve mirrored about that plane, as the symmetric tool names planes),
// {"snap_pixels": px} (ContextOptions::snapPixels), {"patch": false} (no patch when a stroke
// closes a loop; default true). All optional.
struct ShellToolOptions final : ToolOptions {
  std::optional<CurveType> forceType;       // never PlanarFallback
  std::optional<geometry::Plane> symmetry;  // unit normal
  ContextOptions context;
  bool patch = true;  // a stroke that closes a loop also makes its patch (a follow-up edit)
};

// What a shell curve records of how it was made (curve data "shell.info").
struct ShellInfo {
  CurveType classified = CurveType::ShellProjection;  // the classifier's type for the piece
  CurveType inferred = CurveType::ShellProjection;    // the curve's type (PlanarFallback too)
  bool matched = false;                               // a matched shell contour
  document::Id matchedFeature;                        // the feature curve it traced, if one
  bool snappedStart = false;  // its start snapped to an existing curve (an anchor)
  bool snappedEnd = false;    // its end did
  document::Id startAnchor;   // the curves the ends snapped to ("" = none)
  document::Id endAnchor;
  // Its 3D point at the start (end) was known before inference: a snap, or the end of a contour
  // or normal plane piece of the same stroke; such an end is an anchor of the curve graph.
  bool settledStart = false;
  bool settledEnd = false;
  bool graphHeight = false;  // an end height came from the curve graph's breadth-first search
  bool swapped = false;      // shift swapped shell projection and tangent plane
  bool forced = false;       // force_type set the type
  bool planar = false;       // space forced the planar reading
  bool fellBack = false;     // replaced by the fittest planar curve
  bool fit = true;           // the final curve passes the fitness test (isFit)
  bool mirrored = false;     // the mirror image of another new curve (symmetry)
  double height = 0.0;       // world units above the base layer (InferredCurve::height)
  std::size_t piece = 0;     // which piece of the stroke, and how many pieces it had
  std::size_t pieces = 1;
  std::string baseLayer;  // the base layer it was inferred against

  bool operator==(const ShellInfo&) const = default;
};
nlohmann::json toJson(const ShellInfo& info);

// One piece of a stroke read in 3D.
struct ShellPieceResult {
  StrokePiece piece;  // as classified (type: the classifier's)
  InferredCurve curve;
  ShellInfo info;
};

// A whole stroke read in 3D: the classification and one result per piece, in stroke order.
struct ShellStrokeResult {
  Classification classification;
  std::vector<ShellPieceResult> pieces;
};

// The modifiers of a shell stroke.
struct ShellModifiers {
  bool swap = false;    // "shift": shell projection <-> tangent plane
  bool planar = false;  // "space": the planar reading
};
ShellModifiers shellModifiers(const std::vector<std::string>& modifiers);

// Reads a stroke (pixels in context.camera's frame, >= 2 distinct points) drawn into
// `drawingLayer` against context.baseLayer (or `drawingLayer` when that is empty) and the layers
// below it: classification, context (stroke ends snap to the curves of the layers up to the
// drawing layer; ends of contour and normal plane pieces anchor their neighbours; other ends get
// the curve graph's height), inference (each piece starts exactly at the previous piece's end
// point, a closed stroke's last piece ends exactly at the first's start) and fitness. Stage times
// "classify", "context", "infer", "fitness" are appended to `stages`. Throws InputError (a forced
// normal plane with no end on the geometry, ...). Deterministic.
ShellStrokeResult readShellStroke(const ToolContext& context, const std::vector<Vec2>& pixels,
                                  const std::string& drawingLayer, const ShellToolOptions& options,
                                  const ShellModifiers& modifiers, StageTimes& stages);

// The incremental preview's schedule: with `samples` distinct samples drawn and the last full
// reading made at `lastFull` samples (0 = none yet), whether to read the stroke so far in full
// again. Full readings come every 4 samples up to 32, then each after the stroke has grown by
// 1/8 (so a stroke of n samples is read about 8 ln(n / 32) + 8 times, not n times); between them
// the preview extends the last reading by the new samples at its end's view depth.
bool fullPreviewDue(std::size_t samples, std::size_t lastFull);

// `points` mirrored about `plane` (unit normal).
Polyline3 mirrored(const Polyline3& points, const geometry::Plane& plane);

// Tool "shell".
class ShellTool final : public Tool {
 public:
  std::string_view name() const override { return "shell"; }
  std::string label() const override { return "Shell (SecondSkin)"; }
  // 2: shell projection bridges meet the offset surface with its depth slope (hermiteBridges).
  int version() const override { return 2; }
  std::vector<std::string> optionNames() const override {
    return {"force_type", "symmetry", "snap_pixels", "patch"};
  }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  // Auto, and each type forced.
  std::vector<ToolPreset> presets(const ToolContext& context) const override;
  // One curve per piece of the stroke (type curveTypeName(inferred)), tool "shell", with data
  // "shell.info" (ShellInfo), "shell.height" and "shell.heights"; with symmetry, each curve's
  // mirror image after it. The outcome's detail lists the pieces' types. When the new curves
  // close a loop (shell_loops.h; a stroke closed on itself: a single piece is a `closed` curve)
  // and options.patch, the loop's patch (solid::loopPatchEdit, as make_patch) is a follow-up
  // edit, its own undo step; with symmetry the mirrored curves' loop gets one too.
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  // The curves the stroke so far would make, and their types as the message; the 2D loop it
  // would close (Preview::loops).
  Preview preview(const ToolContext& context, const ToolRequest& request) const override;
  // The incremental preview (fullPreviewDue: a full preview() now and then, the new samples at
  // the last curve's end depth in between); finish() is apply() on the whole stroke.
  std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                         StrokeStart start) const override;
};

}  // namespace skein::tools::shell
