#pragma once
// Typed data that an engine keeps in the document: per-curve data (a B-spline, flags, heights,
// chosen segments) and per-tool state (the wet curve, the first stroke of a pair, a selection).
// Values are immutable and shared, so copying a document or an edit copies pointers, and undo
// restores the very value that was there.

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace skein::document {

using Id = std::string;

// JSON of the basic value types, for TypedData.
inline nlohmann::json toJson(bool v) {
  return v;
}
inline nlohmann::json toJson(double v) {
  return v;
}
inline nlohmann::json toJson(int v) {
  return v;
}
inline nlohmann::json toJson(const std::string& v) {
  return v;
}
inline nlohmann::json toJson(const std::vector<double>& v) {
  return v;
}
inline nlohmann::json toJson(const std::vector<int>& v) {
  return v;
}

// One immutable value of an engine. Engines derive from it (or use TypedData below).
class EngineData {
 public:
  virtual ~EngineData() = default;
  EngineData() = default;
  EngineData(const EngineData&) = delete;
  EngineData& operator=(const EngineData&) = delete;

  // What this value is ("ink.wet_curve"); written in the model beside toJson().
  virtual std::string_view kind() const = 0;
  // The value as JSON, for the model file and for debugging.
  virtual nlohmann::json toJson() const = 0;
  // True when `other` holds the same kind and the same value (bit for bit).
  virtual bool equals(const EngineData& other) const = 0;
  // Ids of document items this value refers to (a selected curve); checked on every edit.
  virtual std::vector<Id> references() const { return {}; }
};

using EngineDataPtr = std::shared_ptr<const EngineData>;

// EngineData holding a value of type T. T needs operator== and a free function
// `nlohmann::json toJson(const T&)` found by argument-dependent lookup, and may have a free
// function `std::vector<Id> referencesOf(const T&)` (none by default).
template <typename T>
class TypedData final : public EngineData {
 public:
  TypedData(std::string kind, T value) : kind_(std::move(kind)), value_(std::move(value)) {}

  const T& value() const { return value_; }
  std::string_view kind() const override { return kind_; }
  nlohmann::json toJson() const override;
  bool equals(const EngineData& other) const override {
    const auto* o = dynamic_cast<const TypedData<T>*>(&other);
    return o != nullptr && o->kind_ == kind_ && o->value_ == value_;
  }
  std::vector<Id> references() const override;

 private:
  std::string kind_;
  T value_;
};

namespace detail {
// toJson() of a value, found among the overloads above or by argument-dependent lookup.
template <typename T>
nlohmann::json valueToJson(const T& value) {
  return toJson(value);
}

template <typename T>
concept HasReferences = requires(const T& t) {
  { referencesOf(t) } -> std::convertible_to<std::vector<Id>>;
};
}  // namespace detail

template <typename T>
nlohmann::json TypedData<T>::toJson() const {
  return detail::valueToJson(value_);
}

template <typename T>
std::vector<Id> TypedData<T>::references() const {
  if constexpr (detail::HasReferences<T>) {
    return referencesOf(value_);
  } else {
    return {};
  }
}

// A shared immutable value of type T under the given kind.
template <typename T>
EngineDataPtr makeData(std::string kind, T value) {
  return std::make_shared<const TypedData<T>>(std::move(kind), std::move(value));
}

// Named engine values, ordered by name. Keys are "<tool>.<name>" ("ink.wet_curve") so that
// engines never collide. Equality compares the values, not the pointers.
class DataMap {
 public:
  // The value under `key`, or nullptr.
  EngineDataPtr find(const std::string& key) const;
  // The value under `key` as T, or nullptr when absent or of another type.
  template <typename T>
  const T* get(const std::string& key) const {
    const auto* typed = dynamic_cast<const TypedData<T>*>(find(key).get());
    return typed != nullptr ? &typed->value() : nullptr;
  }
  // Sets (or, with nullptr, erases) the value under `key`.
  void set(const std::string& key, EngineDataPtr value);
  bool empty() const { return values_.empty(); }
  const std::map<std::string, EngineDataPtr>& values() const { return values_; }

  bool operator==(const DataMap& other) const;

 private:
  std::map<std::string, EngineDataPtr> values_;
};

}  // namespace skein::document
