#include "skein/error.h"
#include "skein/io/journal.h"
#include "skein/io/model_json.h"
#include "skein/io/session_replay.h"

#include "support/test_output.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace skein::io {
namespace {

const std::filesystem::path kSessionData =
    std::filesystem::path(skein::testing::testDataDir()) / "sessions";

std::filesystem::path tempPath(const std::string& name) {
  return skein::testing::freshTestDir() / name;
}

TEST(Journal, AJournalReplaysToTheSameModelAsTheSession) {
  const SessionFile f = readSessionFile(kSessionData / "plane_basic.json");
  const std::filesystem::path journal = skein::testing::freshTestDir() / "test.journal.jsonl";
  {
    JournalWriter w(journal, rebaseMeshPaths(f.scene, f.baseDir, journal.parent_path()));
    for (const session::Event& e : f.events) {
      w.append(e);
    }
  }
  const auto fromSession = replaySessionFile(kSessionData / "plane_basic.json");
  const auto fromJournal = replaySessionFile(journal);
  std::filesystem::remove(journal);
  // The same model; only the spelling of the mesh path differs (relative to another folder).
  nlohmann::json a = modelToJson(fromJournal->document());
  nlohmann::json b = modelToJson(fromSession->document());
  for (nlohmann::json* m : {&a, &b}) {
    for (nlohmann::json& mesh : (*m)["meshes"]) {
      mesh.erase("source");
    }
  }
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_EQ(fromJournal->document().curveCount(), 3U);
}

TEST(Journal, ACutShortLastLineIsDroppedOthersAreErrors) {
  const SessionFile f = readSessionFile(kSessionData / "plane_basic.json");
  const std::filesystem::path path = tempPath("cut.jsonl");
  { JournalWriter w(path, f.scene, f.events); }
  std::string text = readTextFile(path);
  std::filesystem::remove(path);
  const std::string cut = text.substr(0, text.size() - 20);  // mid-way through the last event
  const JournalContents c = parseJournal(cut, kSessionData);
  EXPECT_TRUE(c.droppedTail);
  ASSERT_EQ(c.session.warnings.size(), 1U);
  EXPECT_NE(c.session.warnings[0].find("cut short"), std::string::npos);
  EXPECT_EQ(c.session.events.size(), f.events.size() - 1);
  EXPECT_FALSE(parseJournal(text, kSessionData).droppedTail);
  // Damage in the middle is not a crash artefact: it is reported with its line.
  // An empty line counts: the damaged event is on line 3 of the file.
  const std::size_t second = text.find('\n') + 1;
  std::string damaged = text;
  damaged.insert(second, "\n#");
  try {
    parseJournal(damaged, kSessionData);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("journal line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseJournal("", kSessionData), InputError);
}

}  // namespace
}  // namespace skein::io
