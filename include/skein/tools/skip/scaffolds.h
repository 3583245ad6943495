#pragma once
// Skippy's scaffolds (skippy.txt, Sec. 6.3): transient objects placed on a surface with their
// vertical axis along its normal, and tubes made from curves, that later strokes wrap around and
// that can be removed again. Both are document volumes (Volume::data kScaffoldKey = kTransientType
// or kTubeType), so
// they are undoable, saved in the model and shown like other sketched geometry; the skip scene
// adds them to the scene meshes, with a distance field each (built once per object).

#include "skein/document/document.h"
#include "skein/json/json_reader.h"
#include "skein/mesh/triangle_mesh.h"
#include "skein/tools/skip/skip_scene.h"
#include "skein/tools/tool_context.h"
#include "skein/types.h"

#include <optional>
#include <string>
#include <vector>

namespace skein::tools::skip {

inline constexpr const char* kScaffoldKey = "skip.scaffold";  // Volume::data key: what it is
inline constexpr const char* kTransientType = "transient";    // a transient object
inline constexpr const char* kTubeType = "tube";              // a curve's tube
// Volume::data key of a transient: the point it rests on [x, y, z] (it scales about it).
inline constexpr const char* kTransientAnchorKey = "skip.transient_anchor";

// Where a tube came from (Volume::data "skip.tube"): deleting the curve deletes the tube.
struct TubeRecord {
  document::Id curve;
  double radius = 0.0;
  bool operator==(const TubeRecord&) const = default;
};
nlohmann::json toJson(const TubeRecord& record);
std::vector<document::Id> referencesOf(const TubeRecord& record);

// True for the volumes that act as Skippy scaffolds (transients and tubes).
bool isScaffold(const document::Volume& volume);

// The skip scene of a context with the document's scaffolds: skipScene(context) when there are
// none; otherwise a ray scene of every scene mesh and scaffold (cached until geometry changes)
// and a distance field per object (a scaffold's is built once, when it first appears). Valid
// until the next event.
SkipScene scaffoldedScene(const ToolContext& context);

// The mesh a transient's "source" names: "builtin:sphere" (radius 1), "builtin:torus",
// "builtin:cylinder", "builtin:capsule", "builtin:box" (unit sizes, vertical axis +y, centred),
// or a mesh file (mesh::importMesh; relative paths from the working directory). Throws
// InputError naming the source.
mesh::TriangleMesh transientSource(const std::string& source);

// Places `unit` (its vertical axis +y) so that it rests on the surface point `at` with +y along
// `normal` (unit), scaled by `scale` about its lowest point along y. An `at` of nullopt places
// its centre at the origin, axis +y.
mesh::TriangleMesh placeTransient(const mesh::TriangleMesh& unit, const std::optional<Vec3>& at,
                                  const Vec3& normal, double scale);

// The "add_transient" command: {"source": as above (default "builtin:sphere"), "at": [x, y]
// pixel of context.camera (required when the scene has geometry), "scale": world size (default
// 0.1 of the scene's size, 1 in an empty scene)}. The object rests on the first surface the
// pixel's ray meets (scene meshes and scaffolds), vertical axis along its normal facing the
// camera; in an empty scene at the origin. Adds a volume to the top layer.
document::Edit addTransient(const ToolContext& context, const json::JsonReader& args);

// The "remove_transient" command: {"id": a scaffold volume} or {"at": [x, y]}: the first
// scaffold the pixel's ray meets. Throws InputError when there is none.
document::Edit removeTransient(const ToolContext& context, const json::JsonReader& args);

// The first scaffold (transient or tube) the ray of `pixel` (context.camera) meets, in front of
// or behind other geometry; nullopt when it meets none.
std::optional<document::Id> scaffoldAt(const ToolContext& context, const Vec2& pixel);

// The "scale_transient" command: {"id": a transient volume} or {"at": [x, y]} (the first scaffold
// the pixel's ray meets, which must be a transient), and "factor" > 0: scales it about the point
// it rests on (its centre when placed at the origin). The mouse wheel over a transient sends it.
document::Edit scaleTransient(const ToolContext& context, const json::JsonReader& args);

// The "curve_to_geometry" command: {"curve": ID, "radius": R > 0 (default 1 % of the scene's
// size)}: a tube of radius R around the curve (mesh::tube), a scaffold volume on the curve's
// layer. Removed with remove_transient (or with the curve).
document::Edit curveToGeometry(const ToolContext& context, const json::JsonReader& args);

}  // namespace skein::tools::skip
