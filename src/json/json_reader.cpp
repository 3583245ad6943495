#include "skein/json/json_reader.h"

#include "skein/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skein::json {

namespace {

constexpr std::size_t kShownChars = 40;

// A scalar as JSON text, a string cut to kShownChars first (so a huge string costs nothing), and
// an array or object only as "[...]" or "{...}": nothing here recurses into a container.
std::string scalarText(const nlohmann::json& value) {
  if (value.is_array()) {
    return value.empty() ? "[]" : "[...]";
  }
  if (value.is_object()) {
    return value.empty() ? "{}" : "{...}";
  }
  if (value.is_string()) {
    const auto& s = value.get_ref<const std::string&>();
    const nlohmann::json cut = s.size() > kShownChars ? s.substr(0, kShownChars) : s;
    return cut.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  return value.dump();
}

// One level of a value: scalars as JSON, containers with their members one level deep.
std::string shallowText(const nlohmann::json& value) {
  if (!value.is_array() && !value.is_object()) {
    return scalarText(value);
  }
  std::string text = value.is_array() ? "[" : "{";
  bool first = true;
  for (auto it = value.begin(); it != value.end() && text.size() <= kShownChars; ++it) {
    text += first ? "" : ", ";
    first = false;
    if (value.is_object()) {
      text += scalarText(nlohmann::json(it.key())) + ": ";
    }
    text += scalarText(*it);
  }
  return text + (value.is_array() ? "]" : "}");
}

}  // namespace

std::string describeJson(const nlohmann::json& value) {
  std::string text = shallowText(value);
  if (text.size() > kShownChars) {
    text = text.substr(0, kShownChars - 3) + "...";
  }
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object " + text;
    case nlohmann::json::value_t::array:
      return "an array of " + std::to_string(value.size()) + " " + text;
    case nlohmann::json::value_t::string:
      return "a string " + text;
    case nlohmann::json::value_t::boolean:
      return "a boolean " + text;
    case nlohmann::json::value_t::discarded:
      return "nothing";
    default:
      return "a number " + text;
  }
}

JsonReader::JsonReader(const nlohmann::json& value, std::string path)
    : value_(&value), path_(std::move(path)) {}

void JsonReader::fail(const std::string& expected) const {
  throw InputError((path_.empty() ? std::string("(root)") : path_) + ": expected " + expected +
                   ", found " + describeJson(*value_));
}

void JsonReader::requireKnownKeys(const std::vector<std::string>& known, const std::string& owner,
                                  const std::string& noun) const {
  requireObject();
  for (const auto& [key, value] : value_->items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) {
      continue;
    }
    std::string list;
    for (const std::string& k : known) {
      list += (list.empty() ? "" : ", ") + k;
    }
    const std::string child = path_.empty() ? key : path_ + "." + key;
    throw InputError(child + ": " + owner + " has no " + noun + " '" + key + "'; its " + noun +
                     "s are: " + (list.empty() ? "(none)" : list));
  }
}

bool JsonReader::has(std::string_view key) const {
  return value_->is_object() && value_->contains(key);
}

JsonReader JsonReader::operator[](std::string_view key) const {
  requireObject();
  const std::string child = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  auto it = value_->find(key);
  if (it == value_->end()) {
    throw InputError(child + ": missing required field");
  }
  return {*it, child};
}

JsonReader JsonReader::at(std::size_t i) const {
  requireArray();
  return {(*value_)[i], path_ + "[" + std::to_string(i) + "]"};
}

std::size_t JsonReader::size() const {
  requireArray();
  return value_->size();
}

void JsonReader::requireObject() const {
  if (!value_->is_object()) {
    fail("an object");
  }
}

void JsonReader::requireArray() const {
  if (!value_->is_array()) {
    fail("an array");
  }
}

double JsonReader::number() const {
  if (!value_->is_number()) {
    fail("a number");
  }
  const double v = value_->get<double>();
  if (!std::isfinite(v)) {
    fail("a finite number");
  }
  return v;
}

int JsonReader::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > std::numeric_limits<int>::max()) {
    fail("an integer");
  }
  return static_cast<int>(v);
}

bool JsonReader::boolean() const {
  if (!value_->is_boolean()) {
    fail("true or false");
  }
  return value_->get<bool>();
}

std::string JsonReader::string() const {
  if (!value_->is_string()) {
    fail("a string");
  }
  return value_->get<std::string>();
}

Vec2 JsonReader::vec2() const {
  if (!value_->is_array() || value_->size() != 2) {
    fail("an array of 2 numbers");
  }
  return {at(0).number(), at(1).number()};
}

Vec3 JsonReader::vec3() const {
  if (!value_->is_array() || value_->size() != 3) {
    fail("an array of 3 numbers");
  }
  return {at(0).number(), at(1).number(), at(2).number()};
}

Mat4 JsonReader::matrix4() const {
  if (!value_->is_array() || value_->size() != 4) {
    fail("a 4x4 matrix (an array of 4 rows of 4 numbers)");
  }
  Mat4 m;
  for (int r = 0; r < 4; ++r) {
    const JsonReader row = at(static_cast<std::size_t>(r));
    if (!row.value().is_array() || row.value().size() != 4) {
      row.fail("a row of 4 numbers");
    }
    for (int c = 0; c < 4; ++c) {
      m(r, c) = row.at(static_cast<std::size_t>(c)).number();
    }
  }
  return m;
}

double JsonReader::number(std::string_view key, double fallback) const {
  return has(key) ? (*this)[key].number() : fallback;
}

int JsonReader::integer(std::string_view key, int fallback) const {
  return has(key) ? (*this)[key].integer() : fallback;
}

std::string JsonReader::string(std::string_view key, const std::string& fallback) const {
  return has(key) ? (*this)[key].string() : fallback;
}

Vec3 JsonReader::vec3(std::string_view key, const Vec3& fallback) const {
  return has(key) ? (*this)[key].vec3() : fallback;
}

}  // namespace skein::json
