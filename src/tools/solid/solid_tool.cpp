#include "skein/tools/solid/solid_tool.h"

#include "skein/error.h"
#include "skein/geometry/coons_patch.h"
#include "skein/tools/solid/curve_graph.h"
#include "skein/tools/solid/loop_patch.h"
#include "skein/tools/solid/swept_volume.h"

#include <limits>
#include <optional>
#include <string>

namespace skein::tools::solid {
namespace {

constexpr int kMaxResolution = 1024;  // samples per side
constexpr int kMaxLayers = 256;

int resolutionValue(const json::JsonReader& r) {
  const int v = r.integer();
  if (v < 2 || v > kMaxResolution) {
    throw InputError(r.path() + ": expected a resolution from 2 to " +
                     std::to_string(kMaxResolution) + ", found " + std::to_string(v));
  }
  return v;
}

geometry::PatchResolution parseResolution(const json::JsonReader& args) {
  geometry::PatchResolution res;
  if (!args.has("resolution")) {
    return res;
  }
  const json::JsonReader r = args["resolution"];
  if (r.value().is_array()) {
    if (r.size() != 2) {
      throw InputError(r.path() + ": expected [rows, columns], found " + std::to_string(r.size()) +
                       " numbers");
    }
    res.rows = resolutionValue(r.at(0));
    res.columns = resolutionValue(r.at(1));
  } else {
    res.rows = res.columns = resolutionValue(r);
  }
  return res;
}

document::Edit makePatch(const ToolContext& context, const json::JsonReader& args) {
  const document::Document& doc = context.document;
  if (!args.has("curves")) {
    throw InputError(args.path() + ".curves: expected the ids of a closed loop of curves");
  }
  const json::JsonReader list = args["curves"];
  list.requireArray();
  std::vector<document::Id> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    ids.push_back(list.at(i).string());
  }
  std::optional<double> tolerance;
  if (args.has("tolerance")) {
    tolerance = args["tolerance"].number();
    if (*tolerance < 0.0) {
      throw InputError(args.path() + ".tolerance: expected a distance >= 0, found " +
                       std::to_string(*tolerance));
    }
  }
  const geometry::PatchResolution res = parseResolution(args);
  CurveLoop loop;
  try {
    loop = loopOf(doc, ids, tolerance);
  } catch (const InputError& e) {
    throw withContext(args.path(), e);
  }
  if (args.has("envelope") && !args["envelope"].value().is_boolean()) {
    throw InputError(args.path() + ".envelope: expected true or false");
  }
  const bool envelope = !args.has("envelope") || args["envelope"].value().get<bool>();
  const std::vector<Polyline3> polylines = loopPolylines(doc, loop);
  std::vector<LoopPatchCurve> curves;
  for (std::size_t k = 0; k < loop.curves.size(); ++k) {
    curves.push_back({loop.curves[k].id, polylines[k], doc.findCurve(loop.curves[k].id)->type});
  }
  LoopPatchOptions options;
  options.resolution = res;
  options.envelope = envelope;
  return loopPatchEdit(context, curves, doc.layerOf(ids[0])->name, options);
}

document::Edit makeVolume(const ToolContext& context, const json::JsonReader& args) {
  const document::Document& doc = context.document;
  if (!args.has("surface")) {
    throw InputError(args.path() + ".surface: expected the id of a surface");
  }
  const std::string id = args["surface"].string();
  const document::Surface* surface = doc.findSurface(id);
  if (surface == nullptr) {
    throw InputError(args.path() + ".surface: no surface '" + id + "' in the document");
  }
  SweptVolumeOptions options;
  options.layers = args.integer("layers", options.layers);
  if (options.layers < 1 || options.layers > kMaxLayers) {
    throw InputError(args.path() + ".layers: expected 1 to " + std::to_string(kMaxLayers) +
                     ", found " + std::to_string(options.layers));
  }
  const std::string& layer = doc.layerOf(id)->name;
  const std::size_t index = doc.layerIndex(layer);
  // The base: the layers below with what was sketched on them, or the bottom layer's meshes.
  const cache::LayerSceneSpec spec = index > 0
                                         ? cache::LayerSceneSpec{doc.layers[index - 1].name, true}
                                         : cache::LayerSceneSpec{layer, false};
  const scene::RayScene& base = context.cache.layerScene(doc, spec);
  if (base.objectCount() == 0) {
    throw InputError(args.path() + ".surface: surface '" + id + "' on layer '" + layer +
                     "' has no base geometry below it to make a volume with");
  }
  const SweptVolume swept = sweptVolume(*surface, footprintOn(base), options);
  document::Volume v;
  v.vertices = swept.boundary.vertices;
  v.triangles = swept.boundary.triangles;
  v.closed = swept.solid();
  v.surfaces = {id};
  v.hex = swept.hex;
  document::Edit edit;
  edit.label = "make volume";
  edit.additions.push_back({layer, 0, std::move(v)});
  return edit;
}

}  // namespace

OptionsPtr SolidTool::parseOptions(const json::JsonReader& /*options*/) const {
  return std::make_shared<ToolOptions>();
}

std::vector<ToolPreset> SolidTool::presets(const ToolContext& /*context*/) const {
  return {};
}

document::Edit SolidTool::apply(const ToolContext& /*context*/, const ToolRequest& /*request*/,
                                StageTimes& /*stages*/) const {
  throw InputError("tool: 'solid' takes no strokes; its commands are make_patch and make_volume");
}

std::vector<CommandSpec> SolidTool::commands() const {
  return {
      {"make_patch",
       {"curves", "resolution", "tolerance", "envelope"},
       R"(the Coons patch of a closed loop of curves ({"curves": [ids], "resolution": N}))"},
      {"make_volume",
       {"surface", "layers"},
       R"(the volume a surface sandwiches with the base geometry ({"surface": id, "layers": k}))"},
  };
}

document::Edit SolidTool::command(const ToolContext& context, const std::string& name,
                                  const json::JsonReader& args) const {
  if (name == "make_patch") {
    return makePatch(context, args);
  }
  if (name == "make_volume") {
    return makeVolume(context, args);
  }
  throw InputError("command: tool 'solid' has no command '" + name +
                   "'; its commands are make_patch and make_volume");
}

}  // namespace skein::tools::solid
