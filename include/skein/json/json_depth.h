#pragma once
// A guard against JSON nested so deeply that parsing, printing or destroying it would overflow
// the stack: a linear scan of the raw text, run before any JSON parser sees it.

#include <cstddef>
#include <string>
#include <string_view>

namespace skein::json {

// The deepest nesting of arrays and objects that any JSON Skein reads may have.
constexpr std::size_t kMaxJsonDepth = 256;

// The deepest nesting of arrays and objects in `text`, skipping string contents and escapes; a
// linear scan with constant memory that does not otherwise validate the text.
std::size_t jsonNestingDepth(std::string_view text);

// Throws InputError "<name>: JSON nesting is deeper than the limit of <maxDepth> levels (level
// <maxDepth + 1> opens at line L, column C)" when `text` nests deeper than `maxDepth`.
void requireJsonDepth(std::string_view text, const std::string& name,
                      std::size_t maxDepth = kMaxJsonDepth);

}  // namespace skein::json
