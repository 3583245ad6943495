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

// A journal is told by its structure (a first line that is a whole object with a top-level
// "skein_journal" member), not by the word: a one-line session with a layer of that name is a
// session, and a journal still reads as one.
TEST(Journal, IsToldFromASessionByStructureNotByTheWord) {
  const std::string session =
      R"({"skein_session": 1, "layers": [{"name": "skein_journal", "meshes": []}], "events": []})";
  EXPECT_FALSE(looksLikeJournal(session));
  EXPECT_FALSE(looksLikeJournal("{\n  \"skein_journal\": 1,\n"));  // not a whole line
  EXPECT_FALSE(looksLikeJournal(R"({"skein_session": 1})"));
  const std::filesystem::path path = tempPath("skein_journal_layer.json");
  std::ofstream(path) << session;
  const SessionFile f = readSessionFile(path);
  EXPECT_FALSE(f.fromJournal);
  ASSERT_EQ(f.scene.layers.size(), 1U);
  EXPECT_EQ(f.scene.layers[0].name, "skein_journal");
  const SessionFile basic = readSessionFile(kSessionData / "plane_basic.json");
  const std::filesystem::path journal = tempPath("real.journal.jsonl");
  { JournalWriter w(journal, basic.scene, basic.events); }
  EXPECT_TRUE(looksLikeJournal(readTextFile(journal)));
  EXPECT_TRUE(readSessionFile(journal).fromJournal);
}

TEST(Journal, ACutShortLastLineIsDroppedAndDamageElsewhereEndsTheRecovery) {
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
  // Damage in the middle is not a crash artefact: the events before it are recovered, and the
  // warning names its line (an empty line counts: the damage is on line 4 of the file) and what
  // was skipped. Garbage, a NUL and a second header are damage alike.
  std::vector<std::size_t> starts;  // where each line of the journal starts
  for (std::size_t at = 0; at < text.size(); at = text.find('\n', at) + 1) {
    starts.push_back(at);
  }
  ASSERT_EQ(starts.size(), 1 + f.events.size());  // the header, then one line an event
  ASSERT_GE(f.events.size(), 4U);
  const std::string header = text.substr(0, starts[1]);
  for (const std::string& bad :
       {std::string("#garbage"), std::string("{\"type\": \"stro\0ke\"}", 19),
        header.substr(0, header.size() - 1)}) {
    std::string damaged = text;
    damaged.insert(starts[2], "\n" + bad + "\n");  // after the header and the first event
    const JournalContents d = parseJournal(damaged, kSessionData);
    ASSERT_TRUE(d.damagedLine.has_value());
    EXPECT_EQ(*d.damagedLine, 4U);
    EXPECT_EQ(d.skippedLines, f.events.size());  // the damage and the events after it
    ASSERT_EQ(d.session.events.size(), 1U);
    EXPECT_EQ(d.session.events[0], f.events[0]);
    ASSERT_EQ(d.session.warnings.size(), 1U);
    EXPECT_NE(d.session.warnings[0].find("journal line 4 is damaged"), std::string::npos)
        << d.session.warnings[0];
    EXPECT_NE(d.session.warnings[0].find("the 1 events before it were recovered"),
              std::string::npos)
        << d.session.warnings[0];
  }
  EXPECT_FALSE(parseJournal(text, kSessionData).damagedLine.has_value());
  EXPECT_THROW(parseJournal("", kSessionData), InputError);
}

}  // namespace
}  // namespace skein::io
