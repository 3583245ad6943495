#pragma once
// The headless verbs of the skein executable. Each returns the process exit code and lets
// skein::InputError (exit 2) and other exceptions (exit 1) propagate to main().

#include <filesystem>
#include <optional>
#include <string>

namespace skein::cli {

struct ReplayArgs {
  std::filesystem::path session;
  std::filesystem::path out;                       // model JSON
  std::optional<std::filesystem::path> exportObj;  // any export format, from its extension
  std::optional<std::filesystem::path> renderPng;
};
int runReplay(const ReplayArgs& args);

struct RenderArgs {
  std::filesystem::path session;
  std::filesystem::path out;
  std::optional<int> width;  // default: the viewport of the session's last camera
  std::optional<int> height;
};
int runRender(const RenderArgs& args);

struct ExportArgs {
  std::filesystem::path session;
  std::filesystem::path out;
  std::string format;       // an export format name or "svg"; "" = from the extension of `out`
  std::optional<int> page;  // SVG: the sketchbook page (default: the current page)
};
int runExport(const ExportArgs& args);

}  // namespace skein::cli
