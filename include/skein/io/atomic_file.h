#pragma once
// The one way Skein writes an output file: the bytes go to a temporary file in the destination's
// folder, are synced to disk, and the temporary file is renamed over the destination. A failure
// at any step (a full disk, a missing folder) leaves the old file untouched and no temporary file
// behind, and throws Error with the OS reason.

#include <filesystem>
#include <string_view>

namespace skein::io {

// An output written to a temporary file beside its destination, not yet in place. commit()
// renames it into place; a StagedFile destroyed before commit() removes its temporary file.
// A destination that exists and is not a regular file (a device such as /dev/full, a FIFO) cannot
// be replaced by renaming: it is written in place by the constructor.
class StagedFile {
 public:
  // Writes and syncs `bytes` to a fresh temporary file beside `path`. Throws Error naming `path`
  // and the OS reason when any write, sync or close fails (the temporary file is then removed).
  StagedFile(std::filesystem::path path, std::string_view bytes);
  // Removes the temporary file unless it was committed.
  ~StagedFile();
  StagedFile(StagedFile&& other) noexcept;
  StagedFile& operator=(StagedFile&&) = delete;
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  // Renames the temporary file over the destination and syncs the folder. Throws Error on failure
  // (the destination then still holds its old contents).
  void commit();

  // The destination.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;  // empty once committed (or when written in place)
};

// Writes `bytes` to `path` atomically (a StagedFile, committed at once). Throws Error naming the
// file and the OS reason; the old file is then left as it was.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace skein::io
