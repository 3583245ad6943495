#pragma once
// What the two extruded-surface tools (ortho_extrude, oblique_extrude) share: the generator
// curve (named in the options, or the auto tool's lasso selection), the surface, its guides, and
// the inked stroke on it.

#include "skein/geometry/extruded_surface.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/methods3d/crossing_snap.h"
#include "skein/tools/tool.h"

#include <optional>
#include <string>

namespace skein::tools::methods3d {

// The curve an extrusion tool extrudes: `curve` when given, else the curve of the auto tool's
// selection (auto.selection). Throws InputError (prefixed by `tool`) when neither names a curve
// of the document.
const document::Curve& generatorCurve(const ToolContext& context,
                                      const std::optional<document::Id>& curve,
                                      std::string_view tool);

// The surface of an extrusion tool: the generator (generatorCurve) extruded along `direction`;
// nullopt when there is no generator or the surface is degenerate (for drawing, never throws).
std::optional<geometry::ExtrudedSurface> extrusionSurface(const ToolContext& context,
                                                          const std::optional<document::Id>& curve,
                                                          const Vec3& direction,
                                                          std::string_view tool);

// Why an extrusion tool cannot apply: no curve in the document; nullopt otherwise.
std::optional<std::string> extrusionPoll(const ToolContext& context, std::string_view tool);

// Rulings and offset copies of the generator showing the surface (world polylines): the
// generator moved by +-half its size along the direction, and a ruling every tenth of it.
std::vector<Polyline3> extrusionGuides(const geometry::ExtrudedSurface& surface);

// The band between those two offset copies as triangles (two per generator segment), for the
// app's translucent fill of the surface.
mesh::TriangleMesh extrusionFill(const geometry::ExtrudedSurface& surface);

// The inked stroke (ink::inkStroke) on the surface, curves of type "extruded", snapped to the
// crossings of the other curves with the surface (snapToCrossings).
document::Edit inkOnExtrusion(const ToolContext& context, const ToolRequest& request,
                              std::string_view tool, const document::Id& generator,
                              const geometry::ExtrudedSurface& surface,
                              const ink::InkOptions& options, const SnapOptions& snap,
                              StageTimes& stages);

// The markers of an extrusion tool: the crossings of the other curves with the surface of
// `generator` along `direction`; none when the generator is missing.
std::vector<Vec3> extrusionMarkers(const ToolContext& context,
                                   const std::optional<document::Id>& curve, const Vec3& direction,
                                   std::string_view tool, const SnapOptions& snap);

// The live operation of an extrusion tool: samples previewed on the surface, sketchability in
// the message, `markers` (the crossings), finish() = tool.apply(); when the generator is missing,
// an empty preview naming the problem.
std::unique_ptr<StrokeOperation> extrusionOperation(
    const Tool& tool, const ToolContext& context, StrokeStart start,
    const std::optional<geometry::ExtrudedSurface>& surface, std::string message,
    std::vector<Vec3> markers = {});

// Parses an optional curve id option ("curve": "c3").
std::optional<document::Id> parseCurveOption(const json::JsonReader& options);

}  // namespace skein::tools::methods3d
