#include "skein/tools/tool.h"

#include "skein/error.h"

#include <stdexcept>

namespace skein::tools {

std::vector<ToolPreset> Tool::presets(const ToolContext& /*context*/) const {
  return {ToolPreset{label(), nlohmann::json::object()}};
}

std::optional<std::string> Tool::poll(const ToolContext& /*context*/) const {
  return std::nullopt;
}

std::vector<Polyline3> Tool::guides(const ToolContext& /*context*/,
                                    const ToolOptions& /*options*/) const {
  return {};
}

mesh::TriangleMesh Tool::surfaceFill(const ToolContext& /*context*/,
                                     const ToolOptions& /*options*/) const {
  return {};
}

std::optional<double> Tool::sketchability(const ToolContext& /*context*/,
                                          const ToolOptions& /*options*/) const {
  return std::nullopt;
}

std::vector<Vec3> Tool::markers(const ToolContext& /*context*/,
                                const ToolOptions& /*options*/) const {
  return {};
}

Preview Tool::preview(const ToolContext& /*context*/, const ToolRequest& /*request*/) const {
  return {};
}

std::unique_ptr<StrokeOperation> Tool::begin(const ToolContext& context, StrokeStart start) const {
  return std::make_unique<ReplayOperation>(*this, context, std::move(start));
}

document::Edit Tool::command(const ToolContext& /*context*/, const std::string& name,
                             const json::JsonReader& /*args*/) const {
  throw std::logic_error("tool '" + std::string(this->name()) + "' lists no command '" + name +
                         "' but was asked to run it");
}

OptionsPtr parseToolOptions(const Tool& tool, const nlohmann::json& options) {
  const json::JsonReader r(options, "");
  r.requireKnownKeys(tool.optionNames(), "tool '" + std::string(tool.name()) + "'", "option");
  return tool.parseOptions(r);
}

const std::vector<std::string>& reservedStrokeKeys() {
  static const std::vector<std::string> keys = {"type",  "tool",         "points", "modifiers",
                                                "layer", "tool_version", "at_ms"};
  return keys;
}

}  // namespace skein::tools
