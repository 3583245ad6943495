// The one output writer: a temporary file beside the destination, synced, renamed. A failure at
// any step leaves the old file as it was, no temporary file behind, and says why.
#include "skein/io/atomic_file.h"

#include "skein/error.h"
#include "skein/io/model_json.h"
#include "skein/io/text_file.h"

#include "support/test_output.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

namespace skein::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The message of the Error that `write` throws, or "" when it throws none.
template <typename F>
std::string errorOf(F write) {
  try {
    write();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Files larger than `bytes` cannot be written while this lives (a full disk, for this process):
// write() then fails with EFBIG instead of raising SIGXFSZ.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = old_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, previous_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit old_{};
  void (*previous_)(int) = nullptr;
};

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporaryFile) {
  const fs::path dir = skein::testing::freshTestDir();
  writeFileAtomically(dir / "out.txt", "first");
  EXPECT_EQ(readTextFile(dir / "out.txt"), "first");
  ::chmod((dir / "out.txt").c_str(), 0640);
  writeFileAtomically(dir / "out.txt", std::string(100000, 'x'));
  EXPECT_EQ(readTextFile(dir / "out.txt"), std::string(100000, 'x'));
  EXPECT_EQ(fs::status(dir / "out.txt").permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  writeFileAtomically(dir / "empty.txt", "");
  EXPECT_EQ(fs::file_size(dir / "empty.txt"), 0U);
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"empty.txt", "out.txt"}));
}

TEST(AtomicFile, AFullDiskLeavesTheOldFileIntactAndNamesTheReason) {
  const fs::path dir = skein::testing::freshTestDir();
  writeFileAtomically(dir / "model.json", "the old model\n");
  std::string message;
  {
    const FileSizeLimit full(4096);
    message = errorOf([&] { writeFileAtomically(dir / "model.json", std::string(50000, 'x')); });
    // The same through the model writer.
    EXPECT_NE(errorOf([&] {
                writeJsonFile(dir / "model.json", nlohmann::json(std::string(50000, 'y')));
              }),
              "");
  }
  EXPECT_NE(message.find("model.json: cannot write (File too large)"), std::string::npos)
      << message;
  EXPECT_EQ(readTextFile(dir / "model.json"), "the old model\n");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"model.json"});
}

TEST(AtomicFile, DevFullAsTheTargetFailsWithTheOsReason) {
  ASSERT_TRUE(fs::exists("/dev/full"));
  const std::string message = errorOf([] { writeFileAtomically("/dev/full", "some bytes"); });
  EXPECT_NE(message.find("/dev/full"), std::string::npos) << message;
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_character_file("/dev/full"));  // written in place, never replaced
}

TEST(AtomicFile, AMissingFolderOrAFolderAsTargetIsAnErrorNamingIt) {
  const fs::path dir = skein::testing::freshTestDir();
  const std::string missing =
      errorOf([&] { writeFileAtomically(dir / "no" / "such" / "x.json", "x"); });
  EXPECT_NE(missing.find("x.json: cannot create a temporary file in"), std::string::npos)
      << missing;
  EXPECT_NE(missing.find("No such file or directory"), std::string::npos) << missing;
  fs::create_directories(dir / "folder");
  const std::string folder = errorOf([&] { writeFileAtomically(dir / "folder", "x"); });
  EXPECT_NE(folder.find("found a folder"), std::string::npos) << folder;
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"folder"});
}

TEST(AtomicFile, AReadOnlyFolderLeavesTheOldFileIntact) {
  if (::geteuid() == 0) {
    GTEST_SKIP() << "root writes into read-only folders; the missing-folder and /dev/full tests "
                    "cover the same failure paths";
  }
  const fs::path dir = skein::testing::freshTestDir();
  fs::create_directories(dir / "ro");
  writeFileAtomically(dir / "ro" / "model.json", "old");
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const std::string message =
      errorOf([&] { writeFileAtomically(dir / "ro" / "model.json", "new"); });
  fs::permissions(dir / "ro", fs::perms::owner_all);
  EXPECT_NE(message.find("Permission denied"), std::string::npos) << message;
  EXPECT_EQ(readTextFile(dir / "ro" / "model.json"), "old");
  EXPECT_EQ(filesIn(dir / "ro"), std::vector<std::string>{"model.json"});
}

TEST(AtomicFile, AStagedFileIsInvisibleUntilCommittedAndRemovedIfNot) {
  const fs::path dir = skein::testing::freshTestDir();
  writeFileAtomically(dir / "a.txt", "old");
  {
    StagedFile staged(dir / "a.txt", "new");
    EXPECT_EQ(readTextFile(dir / "a.txt"), "old");
    EXPECT_EQ(filesIn(dir).size(), 2U);  // a.txt and the temporary file
  }
  EXPECT_EQ(readTextFile(dir / "a.txt"), "old");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"a.txt"});
  StagedFile staged(dir / "a.txt", "new");
  staged.commit();
  EXPECT_EQ(readTextFile(dir / "a.txt"), "new");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, ASymbolicLinkIsFollowedNotReplaced) {
  const fs::path dir = skein::testing::freshTestDir();
  writeFileAtomically(dir / "real.txt", "old");
  fs::create_symlink("real.txt", dir / "link.txt");
  writeFileAtomically(dir / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(readTextFile(dir / "real.txt"), "new");
}

}  // namespace
}  // namespace skein::io
