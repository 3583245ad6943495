#pragma once
// Where tests write files: a folder of their own inside the build tree (testOutputDir()), never
// the source tree or the system's temporary folder.

#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace skein::testing {

// A fresh, empty folder `name` under the test binary's output folder in the build tree.
inline std::filesystem::path freshOutputDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(skein::testing::testOutputDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A fresh, empty folder for the running test, <build>/test_output/<Suite>.<Test>[-<tag>]; what
// an earlier run left there is removed first. Left in place afterwards, for a look.
inline std::filesystem::path freshTestDir(const std::string& tag = "") {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info == nullptr ? std::string("no_test")
                                     : std::string(info->test_suite_name()) + "." + info->name();
  if (!tag.empty()) {
    name += "-" + tag;
  }
  for (char& c : name) {
    if (c == '/') {
      c = '_';  // parameterised tests
    }
  }
  return freshOutputDir(name);
}

// Writes `bytes` to `path` (binary) and returns the path.
inline std::filesystem::path writeBytes(const std::filesystem::path& path,
                                        const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return path;
}

}  // namespace skein::testing
