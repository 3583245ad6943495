#pragma once
// Reading JSON values with errors that name where they are ("events[3].plane.normal: expected an
// array of 3 numbers, found a string").

#include "skein/types.h"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace skein::json {

class JsonReader {
 public:
  // Reads `value`, which lives at `path` in its file ("" for the root).
  JsonReader(const nlohmann::json& value, std::string path);

  const nlohmann::json& value() const { return *value_; }
  const std::string& path() const { return path_; }

  // True when this is an object with the member.
  bool has(std::string_view key) const;
  // A required member of an object.
  JsonReader operator[](std::string_view key) const;
  // An element of an array (precondition: i < size()).
  JsonReader at(std::size_t i) const;
  // The element count of an array; throws when this is not an array.
  std::size_t size() const;

  void requireObject() const;
  void requireArray() const;

  double number() const;  // finite
  int integer() const;
  bool boolean() const;  // true or false
  std::string string() const;
  Vec2 vec2() const;
  Vec3 vec3() const;
  Mat4 matrix4() const;  // 4 rows of 4 numbers

  // Members with defaults when absent.
  double number(std::string_view key, double fallback) const;
  int integer(std::string_view key, int fallback) const;
  std::string string(std::string_view key, const std::string& fallback) const;
  Vec3 vec3(std::string_view key, const Vec3& fallback) const;

  // Throws InputError when this object has a member not in `known`: "<path>.bogus: <owner> has
  // no <noun> 'bogus'; its <noun>s are: a, b" ("(none)" when `known` is empty).
  void requireKnownKeys(const std::vector<std::string>& known, const std::string& owner,
                        const std::string& noun) const;

  // Throws InputError "<path>: expected <expected>, found <what this value is>".
  [[noreturn]] void fail(const std::string& expected) const;

 private:
  const nlohmann::json* value_;
  std::string path_;
};

// A short description of a JSON value for error messages: "a string \"abc\"", "null", ...
std::string describeJson(const nlohmann::json& value);

}  // namespace skein::json
