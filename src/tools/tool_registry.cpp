#include "skein/tools/tool_registry.h"

#include "skein/error.h"
#include "skein/tools/gestures/auto_tool.h"
#include "skein/tools/ink/ink_tool.h"
#include "skein/tools/methods3d/epipolar_tool.h"
#include "skein/tools/methods3d/oblique_extrude_tool.h"
#include "skein/tools/methods3d/ortho_extrude_tool.h"
#include "skein/tools/methods3d/ortho_plane_tool.h"
#include "skein/tools/methods3d/symmetric_tool.h"
#include "skein/tools/plane/plane_tool.h"
#include "skein/tools/shell/shell_tool.h"
#include "skein/tools/sketchbook/sketchbook_tool.h"
#include "skein/tools/skip/skip_tool.h"
#include "skein/tools/solid/extrude_tool.h"
#include "skein/tools/solid/solid_tool.h"

#include <algorithm>
#include <stdexcept>

namespace skein::tools {
namespace {

bool contains(const std::vector<std::string>& list, std::string_view name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

}  // namespace

std::shared_ptr<const ToolRegistry> ToolRegistry::builtin() {
  static const std::shared_ptr<const ToolRegistry> registry = [] {
    auto r = std::make_shared<ToolRegistry>();
    // The default sketch surface first: the app offers tools in this order.
    r->add(std::make_unique<plane::ViewPlaneTool>());
    r->add(std::make_unique<plane::PlaneTool>());
    r->add(std::make_unique<ink::InkTool>());
    r->add(std::make_unique<gestures::AutoTool>());
    r->add(std::make_unique<sketchbook::SketchbookTool>());
    // ILoveSketch's 3D curve methods (issue 7); after the first six so keys 1-6 stay put (the
    // sketchbook has commands only, no presets).
    r->add(std::make_unique<methods3d::SymmetricTool>());
    r->add(std::make_unique<methods3d::EpipolarTool>());
    r->add(std::make_unique<methods3d::OrthoPlaneTool>());
    r->add(std::make_unique<methods3d::OrthoExtrudeTool>());
    r->add(std::make_unique<methods3d::ObliqueExtrudeTool>());
    // Skippy (issue 10): curves that weave in front of and behind the scene.
    r->add(std::make_unique<skip::SkipTool>());
    // SecondSkin's patches and volumes (issue 9): commands only, no presets.
    r->add(std::make_unique<solid::SolidTool>());
    r->add(std::make_unique<solid::ExtrudeTool>());
    // SecondSkin's layered sketching (issue 8), last: its five choices end the app's list.
    r->add(std::make_unique<shell::ShellTool>());
    return r;
  }();
  return registry;
}

const std::vector<std::string>& ToolRegistry::reservedCommands() {
  static const std::vector<std::string> names = {
      "undo",      "redo",           "delete",     "set_layer",         "set_drawing_layer",
      "add_layer", "set_base_layer", "move_layer", "set_layer_visible", "set_layer_locked"};
  return names;
}

void ToolRegistry::add(std::unique_ptr<Tool> tool) {
  const std::string name(tool->name());
  for (const auto& t : tools_) {
    if (t->name() == tool->name()) {
      throw std::invalid_argument("ToolRegistry: tool '" + name + "' is already registered");
    }
  }
  for (const std::string& option : tool->optionNames()) {
    if (contains(reservedStrokeKeys(), option)) {
      throw std::invalid_argument("ToolRegistry: tool '" + name + "' has an option '" + option +
                                  "', which is a member of every stroke event");
    }
  }
  const std::vector<std::string> taken = commandNames();
  for (const CommandSpec& c : tool->commands()) {
    if (contains(reservedCommands(), c.name) || contains(taken, c.name)) {
      throw std::invalid_argument("ToolRegistry: tool '" + name + "' defines command '" + c.name +
                                  "', which is taken");
    }
  }
  tools_.push_back(std::move(tool));
}

const Tool& ToolRegistry::get(std::string_view name) const {
  for (const auto& t : tools_) {
    if (t->name() == name) {
      return *t;
    }
  }
  std::string known;
  for (const auto& t : tools_) {
    known += (known.empty() ? "" : ", ") + std::string(t->name());
  }
  throw InputError("unknown tool '" + std::string(name) + "'; known tools: " + known);
}

const Tool* ToolRegistry::commandOwner(std::string_view command) const {
  for (const auto& t : tools_) {
    for (const CommandSpec& c : t->commands()) {
      if (c.name == command) {
        return t.get();
      }
    }
  }
  return nullptr;
}

std::vector<std::string> ToolRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& t : tools_) {
    out.emplace_back(t->name());
  }
  return out;
}

std::vector<std::string> ToolRegistry::commandNames() const {
  std::vector<std::string> out;
  for (const auto& t : tools_) {
    for (const CommandSpec& c : t->commands()) {
      out.push_back(c.name);
    }
  }
  return out;
}

std::vector<const Tool*> ToolRegistry::tools() const {
  std::vector<const Tool*> out;
  for (const auto& t : tools_) {
    out.push_back(t.get());
  }
  return out;
}

}  // namespace skein::tools
