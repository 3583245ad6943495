#include "skein/io/text_file.h"

#include "skein/error.h"
#include "skein/file_access.h"
#include "skein/io/atomic_file.h"
#include "skein/json/json_depth.h"

#include <fstream>

namespace skein::io {

std::string readTextFile(const std::filesystem::path& path) {
  return readWholeFile(path, kMaxTextFileBytes);
}

nlohmann::json parseJsonText(const std::string& text, const std::string& name) {
  json::requireJsonDepth(text, name);  // before nlohmann, whose parse and dump recurse
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    if (const auto pos = what.find(": syntax error"); pos != std::string::npos) {
      what = what.substr(pos + 2);
    }
    throw InputError(name + ": invalid JSON at line " + std::to_string(line) + ", column " +
                     std::to_string(column) + ": " + what);
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    throw InputError(name + ": invalid JSON: " + e.what());
  }
}

void writeTextFileAtomically(const std::filesystem::path& path, const std::string& text) {
  writeFileAtomically(path, text);
}

}  // namespace skein::io
