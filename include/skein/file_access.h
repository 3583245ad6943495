#pragma once
// Opening input files safely: a path that is a directory, a device, a FIFO or a symlink loop is
// named as what it is, and no file is read past a size cap.

#include <cstdint>
#include <filesystem>
#include <string>

namespace skein {

// The largest text file (session, journal, input script, glTF JSON) that Skein reads: 1 GiB.
constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{1} << 30;

// Throws InputError "<path>: <what>" unless `path` names a regular file (after following
// symlinks): "file not found", "is a directory", "is not a regular file (a character device)",
// "is a FIFO", "is a symlink loop", ... `what` prefixes the message ("mesh file not found").
void requireRegularFile(const std::filesystem::path& path, const std::string& what = "file");

// The size of a regular file in bytes; throws InputError naming it when it cannot be found.
std::uintmax_t regularFileSize(const std::filesystem::path& path, const std::string& what = "file");

// Reads a whole regular file (checked as requireRegularFile does) of at most `maxBytes` bytes;
// a larger file is an InputError saying the limit, and nothing past the limit is read.
std::string readWholeFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                          const std::string& what = "file");

}  // namespace skein
