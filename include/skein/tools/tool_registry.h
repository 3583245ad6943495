#pragma once

#include "skein/tools/tool.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace skein::tools {

// The tools a session can use, by name, and the commands they define.
class ToolRegistry {
 public:
  // A registry with every tool Skein ships (plane, view_plane, ...).
  static std::shared_ptr<const ToolRegistry> builtin();

  // Adds a tool. Throws std::invalid_argument when its name is taken, one of its options is a
  // stroke event's own member (reservedStrokeKeys), or one of its commands is a session command
  // (`reservedCommands`) or another tool's.
  void add(std::unique_ptr<Tool> tool);
  // The tool with this name; throws InputError listing the known tools when there is none.
  const Tool& get(std::string_view name) const;
  // The tool that defines this command, or nullptr.
  const Tool* commandOwner(std::string_view command) const;
  // Tool names in registration order.
  std::vector<std::string> names() const;
  // Every tool's command names, in registration order.
  std::vector<std::string> commandNames() const;
  // The tools in registration order.
  std::vector<const Tool*> tools() const;

  // Command names the session handles itself; tools may not define them.
  static const std::vector<std::string>& reservedCommands();

 private:
  std::vector<std::unique_ptr<Tool>> tools_;
};

}  // namespace skein::tools
