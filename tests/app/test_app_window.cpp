// The real app in a real window under Xvfb: synthetic mouse input draws strokes, a frame is
// rendered to PNG, and the app exits cleanly leaving a replayable journal.
#include "skein/io/session_replay.h"

#include "support/test_output.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

TEST(AppWindow, DrawsFromSyntheticInputUnderXvfbAndExitsCleanly) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0)
      << "xvfb-run is missing: run scripts/install_deps.sh";
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path png = dir / "frame.png";
  const fs::path journal = dir / "session.journal.jsonl";
  const std::string command =
      "cd " + dir.string() + " && xvfb-run -a -s '-screen 0 1600x1000x24' " + SKEIN_EXE +
      " --input-script " + (fs::path(SKEIN_TEST_DATA_DIR) / "app_draw_stroke.json").string() +
      " --screenshot " + png.string() + " --journal " + journal.string() + " > " +
      (dir / "log.txt").string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream logFile(dir / "log.txt");
  const std::string log((std::istreambuf_iterator<char>(logFile)),
                        std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 0) << log;
  ASSERT_TRUE(fs::exists(png)) << log;
  EXPECT_GT(fs::file_size(png), 10000U);  // a real picture, not an empty frame
  const auto replayed = skein::io::replaySessionFile(journal);
  EXPECT_EQ(replayed->document().curveCount(), 2U);
  if (std::getenv("SKEIN_KEEP_TEST_OUTPUT") == nullptr) {
    fs::remove_all(dir);
  }
}

}  // namespace
