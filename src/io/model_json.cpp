#include "skein/io/model_json.h"

#include "skein/io/atomic_file.h"
#include "skein/json/json_vec.h"

namespace skein::io {

using json::toJson;

namespace {

// {"<key>": {"kind": K, "value": V}, ...}
nlohmann::json dataToJson(const document::DataMap& data) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : data.values()) {
    out[key] = {{"kind", std::string(value->kind())}, {"value", value->toJson()}};
  }
  return out;
}

}  // namespace

nlohmann::json modelToJson(const document::Document& doc) {
  nlohmann::json curves = nlohmann::json::array();
  nlohmann::json surfaces = nlohmann::json::array();
  nlohmann::json volumes = nlohmann::json::array();
  nlohmann::json meshes = nlohmann::json::array();
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      nlohmann::json curve = {{"id", c.id},
                              {"layer", layer.name},
                              {"tool", c.tool},
                              {"type", c.type},
                              {"points", toJson(c.points)},
                              {"closed", c.closed},
                              {"stroke_count", c.strokes.size()}};
      if (!c.data.empty()) {
        curve["data"] = dataToJson(c.data);
      }
      curves.push_back(std::move(curve));
    }
    for (const document::Surface& s : layer.surfaces) {
      nlohmann::json surface = {{"id", s.id},
                                {"layer", layer.name},
                                {"type", s.type},
                                {"vertices", toJson(s.vertices)},
                                {"triangles", toJson(s.triangles)},
                                {"boundary", s.boundary}};
      if (s.grid.structured()) {
        surface["grid"] = {s.grid.rows, s.grid.columns};
      }
      if (!s.data.empty()) {
        surface["data"] = dataToJson(s.data);
      }
      surfaces.push_back(std::move(surface));
    }
    for (const document::Volume& v : layer.volumes) {
      nlohmann::json volume = {{"id", v.id},
                               {"layer", layer.name},
                               {"vertices", toJson(v.vertices)},
                               {"triangles", toJson(v.triangles)},
                               {"closed", v.closed},
                               {"surfaces", v.surfaces}};
      if (!v.hex.empty()) {
        volume["hexahedra"] = {{"vertex_count", v.hex.vertices.size()},
                               {"cell_count", v.hex.cells.size()}};
      }
      if (!v.data.empty()) {
        volume["data"] = dataToJson(v.data);
      }
      volumes.push_back(std::move(volume));
    }
    for (const document::SceneMesh& m : layer.meshes) {
      meshes.push_back({{"id", m.id},
                        {"layer", layer.name},
                        {"source", m.source},
                        {"vertex_count", m.mesh->vertices.size()},
                        {"triangle_count", m.mesh->triangles.size()}});
    }
  }
  nlohmann::json layers = nlohmann::json::array();
  nlohmann::json layerStates = nlohmann::json::array();
  for (const document::Layer& layer : doc.layers) {
    layers.push_back(layer.name);
    layerStates.push_back(
        {{"name", layer.name}, {"visible", layer.visible}, {"locked", layer.locked}});
  }
  return {{"skein_model", 1},
          {"layers", layers},
          {"layer_states", layerStates},
          {"curves", curves},
          {"surfaces", surfaces},
          {"volumes", volumes},
          {"meshes", meshes},
          {"tool_state", dataToJson(doc.toolState)}};
}

nlohmann::json modelToJson(const document::Document& doc,
                           const std::vector<session::EventTiming>& timings) {
  nlohmann::json j = modelToJson(doc);
  nlohmann::json events = nlohmann::json::array();
  for (const session::EventTiming& t : timings) {
    nlohmann::json stages = nlohmann::json::object();
    for (const auto& [name, ms] : t.stages) {
      stages[name] = ms;
    }
    nlohmann::json entry = {{"index", t.index},
                            {"ms", t.wallMs},
                            {"stages", stages},
                            {"reused_live_stroke", t.reusedLiveStroke}};
    if (!t.outcome.gesture.empty()) {
      entry["gesture"] = t.outcome.gesture;
      entry["detail"] = t.outcome.detail;
    } else if (!t.outcome.detail.empty()) {
      entry["detail"] = t.outcome.detail;  // what the tool saw (the shell tool's types)
    }
    events.push_back(std::move(entry));
  }
  j["events"] = events;
  return j;
}

nlohmann::json modelToJson(const session::Session& session) {
  nlohmann::json j = modelToJson(session.document(), session.timings());
  j["drawing_layer"] = session.drawingLayer();
  j["base_layer"] = session.baseLayer();
  return j;
}

void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& json) {
  writeFileAtomically(path, json.dump(1) + "\n");
}

}  // namespace skein::io
