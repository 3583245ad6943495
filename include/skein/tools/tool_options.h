#pragma once
// A tool's options, parsed once from the stroke event's JSON into the tool's own struct.

#include <memory>

namespace skein::tools {

// Base of every tool's options struct (PlaneToolOptions, ...). Immutable once parsed.
struct ToolOptions {
  virtual ~ToolOptions() = default;
};

using OptionsPtr = std::shared_ptr<const ToolOptions>;

// The options as the tool's struct T; throws std::logic_error when they are of another tool.
template <typename T>
const T& optionsAs(const ToolOptions& options) {
  return dynamic_cast<const T&>(options);
}

}  // namespace skein::tools
