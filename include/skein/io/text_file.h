#pragma once
// Reading and writing whole text files, and parsing JSON text with errors that name the place.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace skein::io {

// Writes a text file atomically (io::writeFileAtomically: a temporary file beside it, synced, then
// renamed over `path`), so that the old file is never left half-written. Throws Error naming the
// file and the OS reason on failure.
void writeTextFileAtomically(const std::filesystem::path& path, const std::string& text);

// Reads a whole text file of at most kMaxTextFileBytes (1 GiB); throws InputError naming it when
// it is missing, not a regular file (saying what it is), too large, or cannot be read.
std::string readTextFile(const std::filesystem::path& path);
// Parses JSON text; throws InputError "<name>: invalid JSON at line L, column C: ...", or
// "<name>: JSON nesting is deeper than the limit of 256 levels ..." (checked before parsing).
nlohmann::json parseJsonText(const std::string& text, const std::string& name);

}  // namespace skein::io
