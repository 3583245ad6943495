#include "skein/json/json_depth.h"

#include "skein/error.h"

namespace skein::json {
namespace {

// Scans `text`; returns the offset where nesting first exceeds `maxDepth`, or npos. `deepest`
// receives the deepest nesting seen (up to that point).
std::size_t scan(std::string_view text, std::size_t maxDepth, std::size_t& deepest) {
  std::size_t depth = 0;
  deepest = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;  // skip the escaped character (\" in particular)
      } else if (c == '"') {
        inString = false;
      }
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      ++depth;
      if (depth > deepest) {
        deepest = depth;
      }
      if (depth > maxDepth) {
        return i;
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

}  // namespace

std::size_t jsonNestingDepth(std::string_view text) {
  std::size_t deepest = 0;
  scan(text, std::string_view::npos, deepest);
  return deepest;
}

void requireJsonDepth(std::string_view text, const std::string& name, std::size_t maxDepth) {
  std::size_t deepest = 0;
  const std::size_t at = scan(text, maxDepth, deepest);
  if (at == std::string_view::npos) {
    return;
  }
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  throw InputError(name + ": JSON nesting is deeper than the limit of " + std::to_string(maxDepth) +
                   " levels (level " + std::to_string(maxDepth + 1) + " opens at line " +
                   std::to_string(line) + ", column " + std::to_string(column) + ")");
}

}  // namespace skein::json
