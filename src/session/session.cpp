#include "skein/session/session.h"

#include "skein/error.h"
#include "skein/json/json_reader.h"
#include "skein/session/mesh_source.h"
#include "skein/tools/ink/ink_service.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <string>

namespace skein::session {

Session::Session(SceneSpec scene, std::filesystem::path baseDir,
                 std::shared_ptr<const tools::ToolRegistry> tools, ProgressSpan progress)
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
  std::size_t meshCount = 0;
  for (const LayerSpec& layerSpec : scene_.layers) {
    meshCount += layerSpec.meshes.size();
  }
  std::size_t meshIndex = 0;  // of the mesh being loaded, over all layers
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
        if (progress.cancelled()) {
          throw Cancelled(where + ": loading the scene was cancelled");
        }
        // Each mesh an equal share: its file's read, then (the last tenth) its BVH.
        const auto count = static_cast<double>(meshCount);
        const ProgressSpan share = progress.part(static_cast<double>(meshIndex) / count,
                                                 static_cast<double>(meshIndex + 1) / count);
        *loaded = session::loadMesh(spec, baseDir_, &fileWarnings, share.part(0.0, 0.9));
        triangles += loaded->triangles.size();
        session::requireWithinTriangleBudget(triangles);
        report = mesh::validateMesh(*loaded);
        sceneMesh.sceneObject = rayScene_->add(loaded);
        share.set(1.0);
        ++meshIndex;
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
  progress.set(1.0);
}

LiveStroke::~LiveStroke() = default;

void LiveStroke::extend(std::span<const document::StrokePoint> samples) {
  event_.stroke.points.insert(event_.stroke.points.end(), samples.begin(), samples.end());
  const cache::DerivedCache::NoWaiting noWaiting(*cache_);
  try {
    operation_->extend(samples);
  } catch (const cache::NotReady&) {
    incomplete_ = true;  // a field still building: no reading now, and the edit made afresh
  }
}

bool LiveStroke::setOptions(const nlohmann::json& options) {
  const tools::OptionsPtr parsed = tools::parseToolOptions(*tool_, options);
  const cache::DerivedCache::NoWaiting noWaiting(*cache_);
  try {
    if (!operation_->setOptions(parsed)) {
      return false;
    }
  } catch (const cache::NotReady&) {
    incomplete_ = true;  // as in extend(): the event takes the options, the edit is made afresh
  }
  event_.options = options;
  event_.parsed = parsed;
  return true;
}

const tools::Preview& LiveStroke::preview() const {
  return operation_->preview();
}

tools::ToolContext Session::toolContext(const view::Camera& camera,
                                        std::optional<double> atMs) const {
  return tools::ToolContext{document_, *rayScene_, camera, cache_, atMs, baseLayer()};
}

void Session::checkTime(const Event& event) const {
  const std::optional<double> at = eventTime(event);
  if (!at) {
    return;
  }
  if (!std::isfinite(*at) || *at < 0) {
    throw InputError("at_ms: expected milliseconds since the session started (>= 0), found " +
                     std::to_string(*at));
  }
  if (lastEventTime_ && *at < *lastEventTime_) {
    throw InputError("at_ms: " + std::to_string(*at) + " ms is before the previous event's " +
                     std::to_string(*lastEventTime_) + " ms; event times must not decrease");
  }
}

void Session::apply(const Event& event, LiveStroke* live) {
  checkTime(event);
  EventTiming timing;
  timing.index = events_.size();
  const auto start = std::chrono::steady_clock::now();
  bool isStroke = false;
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, CameraEvent>) {
          e.camera.validate();
          if (!hasCamera_ || !(camera_ == e.camera)) {
            cache_.invalidateCamera();
          }
          camera_ = e.camera;
          hasCamera_ = true;
        } else if constexpr (std::is_same_v<T, StrokeEvent>) {
          isStroke = true;
          applyStroke(e, timing, live);
        } else {
          applyCommand(e);
        }
      },
      event);
  events_.push_back(event);
  if (const std::optional<double> at = eventTime(event)) {
    lastEventTime_ = at;
  }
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

std::unique_ptr<LiveStroke> Session::beginStroke(const StrokeEvent& header,
                                                 const view::Camera& camera) const {
  camera.validate();
  const tools::Tool* tool = nullptr;
  try {
    tool = &tools_->get(header.tool);
  } catch (const InputError& err) {
    throw withContext("tool", err);
  }
  auto live = std::unique_ptr<LiveStroke>(new LiveStroke());
  live->event_ = header;
  live->event_.stroke.points.clear();
  live->event_.toolVersion = tool->version();
  if (live->event_.layer.empty()) {
    live->event_.layer = drawingLayer();
  }
  document_.layer(live->event_.layer);  // throws for an unknown layer
  requireUnlocked(live->event_.layer);
  if (!live->event_.parsed) {
    live->event_.parsed = tools::parseToolOptions(*tool, header.options);
  }
  live->camera_ = std::make_unique<view::Camera>(camera);
  tools::ToolContext context = toolContext(*live->camera_, header.atMs);
  context.baseLayer = baseLayerFor(live->event_.layer);
  if (const std::optional<std::string> why = tool->poll(context)) {
    throw InputError("tool '" + header.tool + "' cannot be used now: " + *why);
  }
  live->cache_ = &cache_;
  const tools::StrokeStart start{live->event_.parsed, live->event_.layer, header.stroke.modifiers};
  try {
    const cache::DerivedCache::NoWaiting noWaiting(cache_);
    live->operation_ = tool->begin(context, start);
  } catch (const cache::NotReady&) {
    // A tool that reads a field still being built to begin at all waits for it here; its work
    // is not reused.
    live->incomplete_ = true;
    live->operation_ = tool->begin(context, start);
  }
  live->tool_ = tool;
  live->revision_ = revision_;
  return live;
}

void Session::applyStroke(const StrokeEvent& e, EventTiming& timing, LiveStroke* live) {
  if (!hasCamera_) {
    throw InputError("stroke: expected a camera event before the first stroke, found none");
  }
  const tools::Tool* tool = nullptr;
  try {
    tool = &tools_->get(e.tool);
  } catch (const InputError& err) {
    throw withContext("tool", err);
  }
  const std::string layer = e.layer.empty() ? drawingLayer() : e.layer;
  try {
    document_.layer(layer);
    requireUnlocked(layer);
  } catch (const InputError& err) {
    throw withContext("layer", err);
  }
  try {
    e.stroke.validate(tool->minStrokePositions());  // tools may rely on a valid stroke
  } catch (const InputError& err) {
    throw withContext("points", err);
  }
  tools::OptionsPtr options = e.parsed;
  if (!options) {
    options = tools::parseToolOptions(*tool, e.options);
  }
  tools::ToolContext context = toolContext(camera_, e.atMs);
  context.baseLayer = baseLayerFor(layer);
  if (const std::optional<std::string> why = tool->poll(context)) {
    throw InputError("tool '" + e.tool + "' cannot be used now: " + *why);
  }
  document::Edit edit;
  const bool reuse = live != nullptr && !live->incomplete_ && live->revision_ == revision_ &&
                     *live->camera_ == camera_ && live->event_.tool == e.tool &&
                     live->event_.options == e.options && live->event_.layer == layer &&
                     live->event_.stroke == e.stroke && live->event_.atMs == e.atMs;
  if (reuse) {
    edit = live->operation_->finish(timing.stages);
    timing.outcome = live->operation_->outcome();
    timing.reusedLiveStroke = true;
  } else {
    edit = tool->apply(context, tools::ToolRequest{e.stroke, *options, layer, &timing.outcome},
                       timing.stages);
  }
  // A stroke that finds the wet curve dried, or dries it, lets it settle first, with its
  // connection (its own undo step), and is made again for the settled document.
  std::optional<Settled> settled;
  if (timing.outcome.action == tools::SessionAction::None && settleDue(e.atMs, &edit)) {
    settled = settleWetCurve();
  }
  if (settled) {
    try {
      timing = EventTiming{timing.index};
      tools::ToolContext settledContext = toolContext(camera_, e.atMs);
      settledContext.baseLayer = context.baseLayer;
      edit = tool->apply(settledContext,
                         tools::ToolRequest{e.stroke, *options, layer, &timing.outcome},
                         timing.stages);
      timing.outcome.detail =
          settled->detail + (timing.outcome.detail.empty() ? "" : "; " + timing.outcome.detail);
      if (timing.outcome.action == tools::SessionAction::None) {
        commitSteps(std::move(edit), std::move(timing.outcome.followUps));
      }
    } catch (const InputError&) {
      unsettle(*settled);
      throw;
    }
  } else {
    switch (timing.outcome.action) {
      case tools::SessionAction::Undo:
        applyCommand(CommandEvent{"undo", nlohmann::json::object(), e.atMs});
        break;
      case tools::SessionAction::Redo:
        applyCommand(CommandEvent{"redo", nlohmann::json::object(), e.atMs});
        break;
      case tools::SessionAction::None:
        commitSteps(std::move(edit), std::move(timing.outcome.followUps));
        break;
    }
  }
  timing.outcome.followUps.clear();  // committed: the timing keeps only what the tool reported
  // Only once the stroke is applied: a failed event leaves the session as it was.
  if (e.toolVersion != 0 && e.toolVersion != tool->version()) {
    warnings_.push_back("events[" + std::to_string(timing.index) + "]: drawn with " + e.tool +
                        " version " + std::to_string(e.toolVersion) + ", replayed with version " +
                        std::to_string(tool->version()) + "; the result may differ");
  }
}

document::AppliedEdit Session::applyAndTrack(const document::Edit& edit) {
  document::AppliedEdit applied = document::applyEdit(document_, edit);
  ++revision_;
  invalidate(applied);
  return applied;
}

void Session::revertAndTrack(const document::AppliedEdit& applied) {
  document::revertEdit(document_, applied);
  ++revision_;
  invalidate(applied);
}

void Session::invalidate(const document::AppliedEdit& applied) {
  cache::DocumentChange change;
  for (const auto* list : {&applied.added, &applied.replaced, &applied.removed}) {
    for (const document::PlacedItem& p : *list) {
      change.items.insert(document::itemId(p.item));
      (std::holds_alternative<document::Curve>(p.item) ? change.curveLayers : change.geometryLayers)
          .insert(p.layer);
    }
  }
  // Added or moved layers change which layers are below which.
  change.layerList =
      !applied.edit.addedLayers.empty() ||
      std::ranges::any_of(applied.edit.layerChanges,
                          [](const document::LayerChange& c) { return c.moveTo.has_value(); });
  cache_.invalidate(change);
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
    done_.push_back({applyAndTrack(edit)});
  } catch (const InputError&) {
    document_.restoreIdCounters(counters);  // keep the strong guarantee: ids as before
    throw;
  }
  undone_.clear();
}

void Session::commitSteps(document::Edit edit, std::vector<document::Edit> followUps) {
  // An empty edit (a tap with nothing wet) leaves nothing to undo.
  if (followUps.empty()) {
    if (!edit.empty()) {
      commit(std::move(edit));
    }
    return;
  }
  // Several undo steps from one event: all of them or none (strong guarantee).
  const document::Document::IdCounters counters = document_.idCounters();
  const std::vector<UndoStep> redo = undone_;
  std::size_t committed = 0;
  try {
    if (!edit.empty()) {
      commit(std::move(edit));
      ++committed;
    }
    for (document::Edit& step : followUps) {
      if (!step.empty()) {
        commit(std::move(step));
        ++committed;
      }
    }
  } catch (const InputError&) {
    for (; committed > 0; --committed) {
      revertStep(done_.back());
      done_.pop_back();
    }
    document_.restoreIdCounters(counters);
    undone_ = redo;
    throw;
  }
}

void Session::revertStep(const UndoStep& step) {
  for (auto it = step.rbegin(); it != step.rend(); ++it) {
    revertAndTrack(*it);
  }
}

bool Session::settleDue(std::optional<double> atMs, const document::Edit* edit) const {
  if (tools::ink::wetCurveDriedBy(document_, atMs)) {
    return undone_.empty();  // restored by an undo, it dries unconnected
  }
  return edit != nullptr && tools::ink::editDriesWetCurve(document_, *edit);
}

std::optional<Session::Settled> Session::settleWetCurve() {
  std::optional<tools::ink::Settling> s = tools::ink::settleWetCurve(document_);
  if (!s) {
    return std::nullopt;
  }
  Settled settled{done_, undone_, document_.idCounters(), 0, s->detail};
  // The step that made the wet state takes its drying, so that undoing the connection gives the
  // unconnected result and no wet curve to connect again.
  const document::EngineDataPtr wet = document_.toolState.find(tools::ink::kWetCurveKey);
  const bool fold =
      !done_.empty() && std::ranges::any_of(done_.back().back().edit.stateChanges,
                                            [&wet](const document::StateChange& c) {
                                              return c.key == tools::ink::kWetCurveKey &&
                                                     c.value == wet;
                                            });
  try {
    document::AppliedEdit dried = applyAndTrack(s->dry);
    ++settled.applied;
    if (fold) {
      done_.back().push_back(std::move(dried));
    } else {
      done_.push_back({std::move(dried)});
    }
    done_.push_back({applyAndTrack(s->connect)});
    ++settled.applied;
    undone_.clear();
  } catch (const InputError&) {
    unsettle(settled);
    throw;
  }
  return settled;
}

void Session::unsettle(const Settled& settled) {
  // The settling's edits are the last ones applied before the event's own, which were reverted.
  std::vector<const document::AppliedEdit*> applied;
  for (auto step = done_.rbegin(); step != done_.rend() && applied.size() < settled.applied;
       ++step) {
    for (auto it = step->rbegin(); it != step->rend() && applied.size() < settled.applied; ++it) {
      applied.push_back(&*it);
    }
  }
  for (const document::AppliedEdit* a : applied) {
    revertAndTrack(*a);
  }
  done_ = settled.done;
  undone_ = settled.undone;
  document_.restoreIdCounters(settled.counters);
}

const std::string& Session::drawingLayer() const {
  // An undone add_layer may have taken the layer away: then strokes go to the top layer.
  return document_.hasLayer(activeLayer_) ? activeLayer_ : document_.layers.back().name;
}

std::string Session::baseLayerFor(const std::string& drawingLayer) const {
  if (!baseLayer_.empty() && document_.hasLayer(baseLayer_)) {
    return baseLayer_;
  }
  if (!document_.hasLayer(drawingLayer)) {
    return drawingLayer;
  }
  const std::size_t i = document_.layerIndex(drawingLayer);
  return document_.layers[i == 0 ? 0 : i - 1].name;
}

void Session::requireUnlocked(const std::string& layer) const {
  if (document_.layer(layer).locked) {
    throw InputError("layer '" + layer +
                     "' is locked; unlock it (set_layer_locked) or draw on another layer");
  }
}

bool Session::applyLayerCommand(const CommandEvent& e, const json::JsonReader& args) {
  auto only = [&args, &e](const std::vector<std::string>& names) {
    args.requireKnownKeys(names, "command '" + e.name + "'", "argument");
  };
  // The existing layer args["layer"] names.
  auto namedLayer = [&args, this]() {
    const std::string name = args["layer"].string();
    try {
      document_.layer(name);
    } catch (const InputError& err) {
      throw withContext(args["layer"].path(), err);
    }
    return name;
  };
  auto commitLayerEdit = [&args, this](document::Edit edit) {
    try {
      commit(std::move(edit));
    } catch (const InputError& err) {
      throw withContext(args.path(), err);
    }
  };
  if (e.name == "set_layer" || e.name == "set_drawing_layer") {
    only({"layer"});
    activeLayer_ = namedLayer();
  } else if (e.name == "set_base_layer") {
    // No layer (or "") goes back to the default: the layer below the drawing layer.
    only({"layer"});
    baseLayer_ = args.has("layer") && !args["layer"].string().empty() ? namedLayer() : "";
  } else if (e.name == "add_layer") {
    only({"layer"});
    document::Edit edit;
    edit.label = "add layer";
    edit.addedLayers.push_back(args["layer"].string());
    try {
      commit(std::move(edit));
    } catch (const InputError& err) {
      throw withContext(args["layer"].path(), err);
    }
  } else if (e.name == "move_layer") {
    only({"layer", "index"});
    const std::string name = namedLayer();
    const int index = args["index"].integer();
    if (index < 0 || static_cast<std::size_t>(index) >= document_.layers.size()) {
      throw InputError(args["index"].path() + ": expected a layer index from 0 (bottom) to " +
                       std::to_string(document_.layers.size() - 1) + ", found " +
                       args["index"].value().dump());
    }
    document::Edit edit;
    edit.label = "move layer";
    edit.layerChanges.push_back(
        {name, std::nullopt, std::nullopt, static_cast<std::size_t>(index)});
    commitLayerEdit(std::move(edit));
  } else if (e.name == "set_layer_visible") {
    only({"layer", "visible"});
    const std::string name = namedLayer();
    document::Edit edit;
    edit.label = args["visible"].boolean() ? "show layer" : "hide layer";
    edit.layerChanges.push_back({name, args["visible"].boolean(), std::nullopt, std::nullopt});
    commitLayerEdit(std::move(edit));
  } else if (e.name == "set_layer_locked") {
    only({"layer", "locked"});
    const std::string name = namedLayer();
    document::Edit edit;
    edit.label = args["locked"].boolean() ? "lock layer" : "unlock layer";
    edit.layerChanges.push_back({name, std::nullopt, args["locked"].boolean(), std::nullopt});
    commitLayerEdit(std::move(edit));
  } else {
    return false;
  }
  return true;
}

void Session::applyCommand(const CommandEvent& e) {
  const json::JsonReader args(e.args, "args");
  args.requireObject();
  auto only = [&args, &e](const std::vector<std::string>& names) {
    args.requireKnownKeys(names, "command '" + e.name + "'", "argument");
  };
  if (e.name == "undo") {
    only({});
    if (settleDue(e.atMs, nullptr)) {
      // Dried by now, the wet curve connected then: this undo gives the unconnected result.
      settleWetCurve();
    }
    if (!done_.empty()) {
      revertStep(done_.back());
      undone_.push_back(std::move(done_.back()));
      done_.pop_back();
    }
  } else if (e.name == "redo") {
    only({});
    if (!undone_.empty()) {
      UndoStep step;
      for (const document::AppliedEdit& part : undone_.back()) {
        step.push_back(applyAndTrack(part.edit));
      }
      done_.push_back(std::move(step));
      undone_.pop_back();
    }
  } else if (e.name == "delete") {
    only({"ids"});
    const json::JsonReader ids = args["ids"];
    std::vector<document::Id> named;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      named.push_back(ids.at(i).string());
    }
    if (named.empty()) {
      ids.fail("at least one id");
    }
    for (std::size_t i = 0; i < named.size(); ++i) {
      const document::Layer* in = document_.layerOf(named[i]);
      if (in == nullptr) {
        throw InputError(ids.at(i).path() + ": no curve, surface or volume with id '" + named[i] +
                         "'");
      }
      try {
        requireUnlocked(in->name);
      } catch (const InputError& err) {
        throw withContext(ids.at(i).path(), err);
      }
    }
    document::Edit edit;
    edit.label = "delete";
    // Deleting an item deletes what is built on it (a curve's surfaces and their volumes) and
    // clears tool state that names it.
    edit.removals = document::withDependents(document_, named);
    edit.stateChanges = document::clearStateReferring(document_, edit.removals);
    try {
      commit(std::move(edit));
    } catch (const InputError& err) {
      throw withContext("ids", err);
    }
  } else if (applyLayerCommand(e, args)) {
  } else if (const tools::Tool* owner = tools_->commandOwner(e.name)) {
    for (const tools::CommandSpec& spec : owner->commands()) {
      if (spec.name == e.name) {
        only(spec.args);
      }
    }
    document::Edit edit = owner->command(toolContext(camera_, e.atMs), e.name, args);
    // A command that dries the wet curve (ink_dry, a page turn) lets it settle first, with its
    // connection, and then runs on the settled document.
    std::optional<Settled> settled = settleDue(e.atMs, &edit) ? settleWetCurve() : std::nullopt;
    try {
      if (settled) {
        edit = owner->command(toolContext(camera_, e.atMs), e.name, args);
      }
      if (!settled || !edit.empty()) {  // ink_dry has nothing left to dry: no empty step
        commit(std::move(edit));
      }
    } catch (const InputError&) {
      if (settled) {
        unsettle(*settled);
      }
      throw;
    }
  } else {
    std::string known;
    for (const std::string& n : tools::ToolRegistry::reservedCommands()) {
      known += (known.empty() ? "" : ", ") + n;
    }
    for (const std::string& n : tools_->commandNames()) {
      known += ", " + n;
    }
    throw InputError("command: unknown command '" + e.name + "'; known commands: " + known);
  }
}

}  // namespace skein::session
