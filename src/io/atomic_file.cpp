#include "skein/io/atomic_file.h"

#include "skein/error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

namespace skein::io {
namespace {

std::string reason(int error) {
  return std::strerror(error);
}

// Writes all of `bytes` to `fd`; returns 0 or the errno of the failure.
int writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      return errno;
    }
    if (n == 0) {
      return EIO;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

// Writes, syncs and closes `fd` (always closed); throws Error naming `name` on any failure.
void writeSyncClose(int fd, std::string_view bytes, const std::filesystem::path& name, bool sync) {
  int error = writeAll(fd, bytes);
  const char* what = "cannot write";
  if (error == 0 && sync && ::fsync(fd) != 0 && errno != EINVAL) {
    error = errno;
    what = "cannot sync to disk";
  }
  if (::close(fd) != 0 && error == 0) {
    error = errno;
    what = "cannot finish writing";
  }
  if (error != 0) {
    throw Error(name.string() + ": " + what + " (" + reason(error) + ")");
  }
}

void syncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);  // best effort: the rename itself has already succeeded
    ::close(fd);
  }
}

std::filesystem::path folderOf(const std::filesystem::path& path) {
  const std::filesystem::path parent = path.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

}  // namespace

StagedFile::StagedFile(std::filesystem::path path, std::string_view bytes)
    : path_(std::move(path)) {
  std::error_code ec;
  std::filesystem::path target = path_;
  if (std::filesystem::is_symlink(target, ec)) {  // replace what the link points at, not the link
    target = std::filesystem::weakly_canonical(target, ec);
    if (ec) {
      throw Error(path_.string() + ": cannot follow the symbolic link (" + ec.message() + ")");
    }
  }
  struct stat existing {};
  const bool exists = ::stat(target.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) {
    throw Error(path_.string() + ": expected a file to write, found a folder");
  }
  if (exists && !S_ISREG(existing.st_mode)) {  // a device or a FIFO: written in place
    const int fd = ::open(target.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) {
      throw Error(path_.string() + ": cannot open for writing (" + reason(errno) + ")");
    }
    writeSyncClose(fd, bytes, path_, false);
    return;
  }
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path folder = folderOf(target);
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    std::string name = ".";  // hidden, and named after the destination and this process
    name.append(target.filename().string())
        .append(".tmp-")
        .append(std::to_string(::getpid()))
        .append("-")
        .append(std::to_string(counter++));
    temporary_ = folder / name;
    fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) {
      const int error = errno;
      temporary_.clear();
      throw Error(path_.string() + ": cannot create a temporary file in " + folder.string() + " (" +
                  reason(error) + ")");
    }
  }
  if (fd < 0) {
    temporary_.clear();
    throw Error(path_.string() + ": cannot create a temporary file in " + folder.string() +
                " (too many stale temporary files)");
  }
  if (exists) {
    ::fchmod(fd, existing.st_mode & 07777);  // keep the old file's permissions
  }
  try {
    writeSyncClose(fd, bytes, path_, true);
  } catch (...) {
    std::filesystem::remove(temporary_, ec);
    temporary_.clear();
    throw;
  }
  path_ = target;
}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : path_(std::move(other.path_)), temporary_(std::move(other.temporary_)) {
  other.temporary_.clear();
}

StagedFile::~StagedFile() {
  if (!temporary_.empty()) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

void StagedFile::commit() {
  if (temporary_.empty()) {
    return;  // written in place, or committed already
  }
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) {
    throw Error(path_.string() + ": cannot replace the file (" + reason(errno) + ")");
  }
  temporary_.clear();
  syncFolder(folderOf(path_));
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  StagedFile staged(path, bytes);
  staged.commit();
}

}  // namespace skein::io
