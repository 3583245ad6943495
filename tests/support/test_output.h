#pragma once
// Where tests write files: a folder of the build tree (SKEIN_TEST_OUTPUT_DIR), never the source
// tree or /tmp.

#include <filesystem>
#include <fstream>
#include <string>

namespace skein::testing {

// A fresh, empty folder `name` under the test binary's output folder in the build tree.
inline std::filesystem::path freshOutputDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SKEIN_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `bytes` to `path` (binary) and returns the path.
inline std::filesystem::path writeBytes(const std::filesystem::path& path,
                                        const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return path;
}

}  // namespace skein::testing
