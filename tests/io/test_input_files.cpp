// Inputs that used to crash or hang: deeply nested JSON, and paths that are not regular files.
#include "skein/error.h"
#include "skein/file_access.h"
#include "skein/io/journal.h"
#include "skein/io/session_json.h"
#include "skein/io/text_file.h"
#include "support/test_output.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <string>

namespace skein::io {
namespace {

// The message of the InputError that `f` throws, or "" (a test failure) when it throws none.
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(InputFiles, DeeplyNestedJsonInAnyFieldIsAnInputErrorNamingTheFile) {
  const auto dir = skein::testing::freshOutputDir("deep_json");
  const std::string deep = std::string(60000, '[') + std::string(60000, ']');
  const auto path = skein::testing::writeBytes(
      dir / "deep.json",
      R"({"skein_session": 1, "layers": [{"name": "base", "meshes": [{"source": "builtin:sphere", )"
      R"("radius": )" +
          deep + "}]}]}");
  const std::string what = inputErrorOf([&] { readSessionFile(path); });
  EXPECT_TRUE(contains(what, path.string() + ": JSON nesting is deeper than the limit of 256"))
      << what;
}

// A journal line nested too deep is damage (the events before it are kept, the warning names the
// line); a file nested too deep is an error.
TEST(InputFiles, DeeplyNestedJournalLinesAreDamageNamingTheLine) {
  const std::string deep = std::string(60000, '{') + std::string(60000, '}');
  const std::string header = R"({"skein_journal": 1, "layers": []})";
  const JournalContents c = parseJournal(header + "\n" + deep + "\n{}\n", {});
  ASSERT_TRUE(c.damagedLine.has_value());
  EXPECT_EQ(*c.damagedLine, 2U);
  EXPECT_EQ(c.skippedLines, 2U);
  ASSERT_EQ(c.session.warnings.size(), 1U);
  EXPECT_TRUE(
      contains(c.session.warnings[0], "journal line 2: JSON nesting is deeper than the limit"))
      << c.session.warnings[0];
  EXPECT_TRUE(contains(inputErrorOf([&] { parseJsonText(deep, "x.json"); }), "x.json: JSON"));
  // A million levels overflow nlohmann's recursive dump() on an 8 MB stack even in a release
  // build; the scan refuses them before nlohmann sees them.
  const std::string million = std::string(1000000, '[') + std::string(1000000, ']');
  EXPECT_TRUE(contains(inputErrorOf([&] { parseJsonText(million, "m.json"); }), "m.json: JSON"));
}

TEST(InputFiles, NestingWithinTheLimitAndBracketsInStringsAreFine) {
  const std::string ok = std::string(256, '[') + std::string(256, ']');
  EXPECT_NO_THROW(parseJsonText(ok, "ok.json"));
  EXPECT_NO_THROW(parseJsonText("[\"" + std::string(60000, '[') + "\\\"\"]", "s.json"));
}

TEST(InputFiles, ADirectoryIsNamedAsADirectory) {
  const auto dir = skein::testing::freshOutputDir("a_directory.json");
  EXPECT_TRUE(contains(inputErrorOf([&] { readTextFile(dir); }), ": file is a directory"));
  EXPECT_TRUE(contains(inputErrorOf([&] { readSessionFile(dir); }),
                       dir.string() + ": file is a directory"));
}

TEST(InputFiles, DevZeroIsACharacterDeviceAndIsNotRead) {
  const std::string what = inputErrorOf([] { readTextFile("/dev/zero"); });
  EXPECT_EQ(what, "/dev/zero: file is not a regular file (a character device)");
}

TEST(InputFiles, AFifoIsNamedAndNotOpened) {
  const auto dir = skein::testing::freshOutputDir("fifo");
  const auto fifo = dir / "session.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO with no writer would block forever; it must be refused before that.
  EXPECT_TRUE(contains(inputErrorOf([&] { readTextFile(fifo); }), "is a FIFO"));
}

TEST(InputFiles, ASymlinkLoopIsNamed) {
  const auto dir = skein::testing::freshOutputDir("loop");
  std::filesystem::create_symlink(dir / "b.json", dir / "a.json");
  std::filesystem::create_symlink(dir / "a.json", dir / "b.json");
  EXPECT_TRUE(contains(inputErrorOf([&] { readTextFile(dir / "a.json"); }), "symlink loop"));
  std::filesystem::create_symlink(dir / "nowhere.json", dir / "dangling.json");
  EXPECT_TRUE(
      contains(inputErrorOf([&] { readTextFile(dir / "dangling.json"); }), "dangling symlink"));
  EXPECT_TRUE(contains(inputErrorOf([&] { readTextFile(dir / "missing.json"); }),
                       "missing.json: file not found"));
}

TEST(InputFiles, ATextFileOverTheSizeCapIsRefusedUnread) {
  const auto dir = skein::testing::freshOutputDir("huge");
  const auto path = dir / "huge.json";
  skein::testing::writeBytes(path, "{}");
  std::filesystem::resize_file(path, kMaxTextFileBytes + 1);  // sparse: costs no disk
  const std::string what = inputErrorOf([&] { readTextFile(path); });
  EXPECT_TRUE(contains(what, "is larger than the limit of 1073741824 bytes")) << what;
  std::filesystem::remove(path);
  // Below the cap the whole file is read.
  skein::testing::writeBytes(path, "0123456789");
  EXPECT_EQ(readWholeFile(path, 10), "0123456789");
  EXPECT_TRUE(contains(inputErrorOf([&] { readWholeFile(path, 9); }), "limit of 9 bytes"));
}

}  // namespace
}  // namespace skein::io
