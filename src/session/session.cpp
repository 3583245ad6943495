#include "skein/session/session.h"

#include "skein/error.h"
#include "skein/json/json_reader.h"
#include "skein/session/mesh_source.h"

#include <chrono>
#include <string>

namespace skein::session {

Session::Session(SceneSpec scene, std::filesystem::path baseDir,
                 std::shared_ptr<const tools::ToolRegistry> tools)
    : scene_(std::move(scene)),
      baseDir_(std::move(baseDir)),
      tools_(std::move(tools)),
      rayScene_(std::make_unique<scene::RayScene>()) {
  if (scene_.layers.empty()) {
    scene_.layers.push_back(LayerSpec{"base", {}});
  }
  // Refuse a scene over the triangle budget before building anything; files that do not declare
  // their counts are checked as they load.
  session::requireSceneWithinTriangleBudget(scene_, baseDir_);
  std::uint64_t triangles = 0;
  for (std::size_t l = 0; l < scene_.layers.size(); ++l) {
    const LayerSpec& layerSpec = scene_.layers[l];
    const std::string layerPath = "layers[" + std::to_string(l) + "]";
    try {
      document_.addLayer(layerSpec.name);
    } catch (const InputError& e) {
      throw withContext(layerPath, e);
    }
    for (std::size_t m = 0; m < layerSpec.meshes.size(); ++m) {
      const MeshSpec& spec = layerSpec.meshes[m];
      const std::string where =
          layerPath + ".meshes[" + std::to_string(m) + "] (" + spec.source + ")";
      auto loaded = std::make_shared<mesh::TriangleMesh>();
      mesh::MeshReport report;
      document::SceneMesh sceneMesh;
      std::vector<std::string> fileWarnings;
      try {
        *loaded = session::loadMesh(spec, baseDir_, &fileWarnings);
        triangles += loaded->triangles.size();
        session::requireWithinTriangleBudget(triangles);
        report = mesh::validateMesh(*loaded);
        sceneMesh.sceneObject = rayScene_->add(loaded);
      } catch (const InputError& e) {
        throw withContext(where, e);
      }
      for (const std::string& w : fileWarnings) {
        warnings_.push_back(where + ": " + w);
      }
      if (report.degenerateTriangles > 0) {
        warnings_.push_back(where + ": " + std::to_string(report.degenerateTriangles) + " of " +
                            std::to_string(report.triangleCount) +
                            " triangles are degenerate (zero area)");
      }
      if (report.unreferencedVertices > 0) {
        warnings_.push_back(where + ": " + std::to_string(report.unreferencedVertices) +
                            " vertices are not used by any triangle");
      }
      sceneMesh.id = document_.allocateId(document::ItemKind::Mesh);
      sceneMesh.source = spec.source;
      sceneMesh.mesh = std::move(loaded);
      document_.layer(layerSpec.name).meshes.push_back(std::move(sceneMesh));
    }
  }
  activeLayer_ = document_.layers.back().name;
}

void Session::apply(const Event& event) {
  EventTiming timing;
  timing.index = events_.size();
  const auto start = std::chrono::steady_clock::now();
  bool isStroke = false;
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, CameraEvent>) {
          e.camera.validate();
          camera_ = e.camera;
          hasCamera_ = true;
        } else if constexpr (std::is_same_v<T, StrokeEvent>) {
          isStroke = true;
          applyStroke(e, timing);
        } else {
          applyCommand(e);
        }
      },
      event);
  events_.push_back(event);
  if (isStroke) {
    timing.wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    timings_.push_back(std::move(timing));
  }
}

void Session::applyAll(const std::vector<Event>& events, std::size_t firstIndex) {
  for (std::size_t i = 0; i < events.size(); ++i) {
    try {
      apply(events[i]);
    } catch (const InputError& e) {
      throw withContext("events[" + std::to_string(firstIndex + i) + "]", e);
    }
  }
}

void Session::applyStroke(const StrokeEvent& e, EventTiming& timing) {
  if (!hasCamera_) {
    throw InputError("stroke: expected a camera event before the first stroke, found none");
  }
  const tools::Tool* tool = nullptr;
  try {
    tool = &tools_->get(e.tool);
  } catch (const InputError& err) {
    throw withContext("tool", err);
  }
  const std::string& layer = e.layer.empty() ? activeLayer_ : e.layer;
  try {
    document_.layer(layer);
  } catch (const InputError& err) {
    throw withContext("layer", err);
  }
  try {
    e.stroke.validate();  // tools may rely on a valid stroke
  } catch (const InputError& err) {
    throw withContext("points", err);
  }
  const tools::ToolContext context{document_, *rayScene_, camera_};
  const tools::ToolRequest request{e.stroke, e.options, layer};
  document::Edit edit = tool->apply(context, request, timing.stages);
  commit(std::move(edit));
}

void Session::commit(document::Edit edit) {
  const document::Document::IdCounters counters = document_.idCounters();
  for (document::PlacedItem& added : edit.additions) {
    std::visit(
        [this](auto& item) {
          using T = std::decay_t<decltype(item)>;
          if (item.id.empty()) {
            constexpr document::ItemKind kind =
                std::is_same_v<T, document::Curve>     ? document::ItemKind::Curve
                : std::is_same_v<T, document::Surface> ? document::ItemKind::Surface
                                                       : document::ItemKind::Volume;
            item.id = document_.allocateId(kind);
          }
        },
        added.item);
  }
  try {
    done_.push_back(document::applyEdit(document_, edit));
  } catch (const InputError&) {
    document_.restoreIdCounters(counters);  // keep the strong guarantee: ids as before
    throw;
  }
  undone_.clear();
}

void Session::applyCommand(const CommandEvent& e) {
  const json::JsonReader args(e.args, "args");
  if (e.name == "undo") {
    if (!done_.empty()) {
      document::revertEdit(document_, done_.back());
      undone_.push_back(std::move(done_.back()));
      done_.pop_back();
    }
  } else if (e.name == "redo") {
    if (!undone_.empty()) {
      done_.push_back(document::applyEdit(document_, undone_.back().edit));
      undone_.pop_back();
    }
  } else if (e.name == "delete") {
    const json::JsonReader ids = args["ids"];
    document::Edit edit;
    edit.label = "delete";
    for (std::size_t i = 0; i < ids.size(); ++i) {
      edit.removals.push_back(ids.at(i).string());
    }
    if (edit.removals.empty()) {
      ids.fail("at least one id");
    }
    try {
      commit(std::move(edit));
    } catch (const InputError& err) {
      throw withContext("ids", err);
    }
  } else if (e.name == "set_layer") {
    const std::string name = args["name"].string();
    document_.layer(name);  // throws for an unknown layer
    activeLayer_ = name;
  } else {
    throw InputError("command: unknown command '" + e.name +
                     "'; known commands: undo, redo, delete, set_layer");
  }
}

Polyline3 Session::preview(const StrokeEvent& stroke,
                           const std::optional<view::Camera>& camera) const {
  if (!camera && !hasCamera_) {
    return {};
  }
  try {
    const tools::Tool& tool = tools_->get(stroke.tool);
    const std::string& layer = stroke.layer.empty() ? activeLayer_ : stroke.layer;
    const tools::ToolContext context{document_, *rayScene_, camera ? *camera : camera_};
    return tool.preview(context, tools::ToolRequest{stroke.stroke, stroke.options, layer});
  } catch (const InputError&) {
    return {};
  }
}

}  // namespace skein::session
