// Input scripts cannot ask for unbounded work: waits, drags and whole scripts have limits.
#include "app/input_script.h"
#include "skein/error.h"
#include "support/test_output.h"

#include <gtest/gtest.h>

#include <string>

namespace skein::app {
namespace {

std::filesystem::path script(const std::string& name, const std::string& events) {
  static const auto dir = skein::testing::freshOutputDir("scripts");
  return skein::testing::writeBytes(dir / name,
                                    R"({"skein_input": 1, "events": [)" + events + "]}");
}

std::string scriptError(const std::filesystem::path& path) {
  try {
    readInputScript(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << ": expected an InputError";
  return "";
}

TEST(InputScript, AWaitOverTheLimitIsAnErrorNotABillionFrames) {
  const auto path = script("wait.json", R"({"type": "wait", "frames": 1000000000})");
  EXPECT_EQ(scriptError(path), path.string() +
                                   ": events[0].frames: expected an integer in [0, 100000], found "
                                   "a number 1000000000");
  EXPECT_EQ(readInputScript(script("ok.json", R"({"type": "wait", "frames": 100000})")).size(),
            100000U);
  EXPECT_NE(
      scriptError(script("neg.json", R"({"type": "wait", "frames": -1})")).find("[0, 100000]"),
      std::string::npos);
}

TEST(InputScript, ADragWithTooManyStepsIsAnError) {
  const auto path =
      script("drag.json", R"({"type": "drag", "from": [0, 0], "to": [10, 10], "steps": 1e12})");
  EXPECT_EQ(scriptError(path),
            path.string() +
                ": events[0].steps: expected an integer in [1, 100000], found a number "
                "1000000000000.0");
}

TEST(InputScript, TheWholeScriptHasAFrameBudget) {
  std::string events;
  for (int i = 0; i < 11; ++i) {  // 11 x 100,000 frames
    events += std::string(i == 0 ? "" : ", ") + R"({"type": "wait", "frames": 100000})";
  }
  const std::string what = scriptError(script("long.json", events));
  EXPECT_NE(what.find("events[10]: the script would take 1100000 frames with this event, more "
                      "than the limit of 1000000"),
            std::string::npos)
      << what;
}

TEST(InputScript, DeepNestingAndNonFilesAreErrors) {
  const std::string deep = std::string(60000, '[') + std::string(60000, ']');
  const std::string what =
      scriptError(script("deep.json", R"({"type": "key", "key": )" + deep + "}"));
  EXPECT_NE(what.find("JSON nesting is deeper than the limit of 256 levels"), std::string::npos)
      << what;
  EXPECT_NE(scriptError("/dev/zero").find("a character device"), std::string::npos);
}

}  // namespace
}  // namespace skein::app
