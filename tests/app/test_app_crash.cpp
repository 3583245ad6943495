// The real app killed (SIGKILL) at random points while an input script draws stroke after
// stroke, many times: every event that reached the journal is recovered on reopening.
// Runs on an Xvfb server of its own; about 25 s. Label app; ctest -R AppCrash runs it alone.
#include "app/document_controller.h"

#include "skein/io/session_json.h"

#include "support/test_output.h"
#include "support/xvfb.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

namespace skein::app {
namespace {

namespace fs = std::filesystem;

using skein::testing::Xvfb;

// Starts `skein doc.json --input-script script` in `dir` on `display`; returns its pid.
pid_t startApp(const fs::path& dir, const fs::path& script, const std::string& display) {
  return skein::testing::startAppIn(dir, display, {"doc.json", "--input-script", script.string()});
}

TEST(AppCrash, KilledAtRandomPointsTheJournalRecoversEveryJournalledEvent) {
  ASSERT_EQ(std::system("command -v Xvfb >/dev/null"), 0) << "Xvfb is missing";
  const fs::path root = skein::testing::freshTestDir();
  // Many short strokes, one every few frames.
  nlohmann::json events = nlohmann::json::array();
  for (int i = 0; i < 300; ++i) {
    const int y = 150 + (i % 25) * 28;
    events.push_back({{"type", "drag"},
                      {"button", "left"},
                      {"from", {450 + (i % 4) * 50, y}},
                      {"to", {1100, y + 20}},
                      {"steps", 2}});
  }
  const fs::path script = root / "strokes.json";
  std::ofstream(script) << nlohmann::json{{"skein_input", 1}, {"events", events}}.dump();
  const std::string session =
      R"({"skein_session": 1, "layers": [{"name": "base", "meshes": [{"source": "builtin:sphere"}]}], "events": []})";

  const Xvfb x;
  ASSERT_FALSE(x.display().empty()) << "Xvfb did not start";
  // How long this build takes to journal its first stroke (a sanitized build starts several
  // times slower): a calibration run, polled until the journal holds its header and an event.
  int firstEventMs = 0;
  {
    const fs::path dir = root / "calibration";
    fs::create_directories(dir);
    std::ofstream(dir / "doc.json") << session;
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = startApp(dir, script, x.display());
    ASSERT_GT(pid, 0);
    const fs::path journal = dir / "doc.json.journal.jsonl";
    for (;;) {
      firstEventMs = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                          std::chrono::steady_clock::now() - start)
                                          .count());
      // The header line, then the first event's.
      std::ifstream in(journal);
      std::string header;
      std::string event;
      if ((in && std::getline(in, header) && std::getline(in, event) && !in.eof()) ||
          firstEventMs > 60'000) {
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    ASSERT_LT(firstEventMs, 60'000) << "the app journalled nothing in a minute";
  }
  // Kills from a little before the first stroke is journalled to 2.7 s after it.
  std::mt19937 random(20261214);  // fixed: the same kill offsets on every run
  std::uniform_int_distribution<int> delayMs(std::max(100, firstEventMs - 300),
                                             firstEventMs + 2700);
  constexpr int kRuns = 20;
  std::size_t recovered = 0;
  int withEvents = 0;  // kills that left journalled events
  int cutShort = 0;
  for (int run = 0; run < kRuns; ++run) {
    SCOPED_TRACE("run " + std::to_string(run));
    const fs::path dir = root / ("run" + std::to_string(run));
    fs::create_directories(dir);
    std::ofstream(dir / "doc.json") << session;
    const int delay = delayMs(random);
    const pid_t pid = startApp(dir, script, x.display());
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "the app ended before it was killed";

    const fs::path journal = dir / "doc.json.journal.jsonl";
    if (!fs::exists(journal)) {
      continue;  // killed before opening the document: nothing was journalled
    }
    // The journal parses; only a cut-short last line may be left out.
    const io::SessionFile f = io::readSessionFile(journal);
    EXPECT_TRUE(f.fromJournal);
    for (const std::string& w : f.warnings) {
      EXPECT_NE(w.find("cut short"), std::string::npos) << w;
      ++cutShort;
    }
    // Its events replay to a valid document.
    session::Session replayed(f.scene, f.baseDir);
    ASSERT_NO_THROW(replayed.applyAll(f.events));
    EXPECT_NO_THROW(replayed.document().validate());

    // Reopening the document offers them all, and recovers them all.
    DocumentController reopened(dir / "doc.json", findDefaultScene());
    if (f.events.empty()) {
      EXPECT_FALSE(reopened.pendingRecovery().has_value());
      continue;
    }
    ASSERT_TRUE(reopened.pendingRecovery().has_value()) << reopened.status();
    EXPECT_EQ(reopened.pendingRecovery()->journalled, f.events.size());
    ASSERT_TRUE(reopened.resolveRecovery(RecoveryChoice::Recover)) << reopened.status();
    EXPECT_EQ(reopened.session().events(), f.events);
    EXPECT_EQ(reopened.session().document().curveCount(), replayed.document().curveCount());
    EXPECT_NO_THROW(reopened.session().document().validate());
    EXPECT_TRUE(reopened.dirty());
    EXPECT_EQ(reopened.documentPath(), dir / "doc.json");
    recovered += f.events.size();
    ++withEvents;
  }
  std::cout << "recovered " << recovered << " journalled events over " << kRuns << " kills ("
            << withEvents << " with events, " << cutShort
            << " cut-short last lines; the first event journalled after " << firstEventMs
            << " ms)\n";
  // The kills came while drawing: most of them after the first stroke was journalled.
  EXPECT_GE(withEvents, kRuns / 2);
}

}  // namespace
}  // namespace skein::app
