#include "skein/file_access.h"

#include "skein/error.h"

#include <array>
#include <cerrno>
#include <fstream>
#include <system_error>

namespace skein {
namespace {

std::string typeName(std::filesystem::file_type type) {
  using std::filesystem::file_type;
  switch (type) {
    case file_type::directory:
      return "is a directory";
    case file_type::character:
      return "is not a regular file (a character device)";
    case file_type::block:
      return "is not a regular file (a block device)";
    case file_type::fifo:
      return "is a FIFO (a named pipe), not a regular file";
    case file_type::socket:
      return "is not a regular file (a socket)";
    default:
      return "is not a regular file";
  }
}

}  // namespace

void requireRegularFile(const std::filesystem::path& path, const std::string& what) {
  const std::string name = path.string();
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec && ec.value() == ELOOP) {
    throw InputError(name + ": " + what + " is a symlink loop (too many levels of symbolic links)");
  }
  if (status.type() == std::filesystem::file_type::not_found) {
    std::error_code linkEc;
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(path, linkEc))) {
      throw InputError(name + ": " + what + " is a dangling symlink (its target does not exist)");
    }
    throw InputError(name + ": " + what + " not found");
  }
  if (ec) {
    throw InputError(name + ": " + what + " cannot be opened: " + ec.message());
  }
  if (status.type() != std::filesystem::file_type::regular) {
    throw InputError(name + ": " + what + " " + typeName(status.type()));
  }
}

std::uintmax_t regularFileSize(const std::filesystem::path& path, const std::string& what) {
  requireRegularFile(path, what);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    throw InputError(path.string() + ": " + what + " cannot be read: " + ec.message());
  }
  return size;
}

std::string readWholeFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                          const std::string& what) {
  const std::string name = path.string();
  const std::uintmax_t size = regularFileSize(path, what);
  const std::string tooBig =
      name + ": " + what + " is larger than the limit of " + std::to_string(maxBytes) + " bytes";
  if (size > maxBytes) {
    throw InputError(tooBig + " (it has " + std::to_string(size) + ")");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(name + ": " + what + " cannot be opened for reading");
  }
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  // The file may have grown since it was measured: read on, in chunks, up to the limit.
  std::array<char, 65536> chunk{};
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    if (text.size() + static_cast<std::size_t>(in.gcount()) > maxBytes) {
      throw InputError(tooBig);
    }
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  return text;
}

}  // namespace skein
