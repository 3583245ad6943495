#include "skein/document/engine_data.h"

namespace skein::document {

EngineDataPtr DataMap::find(const std::string& key) const {
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : it->second;
}

void DataMap::set(const std::string& key, EngineDataPtr value) {
  if (value) {
    values_[key] = std::move(value);
  } else {
    values_.erase(key);
  }
}

bool DataMap::operator==(const DataMap& other) const {
  if (values_.size() != other.values_.size()) {
    return false;
  }
  auto b = other.values_.begin();
  for (auto a = values_.begin(); a != values_.end(); ++a, ++b) {
    if (a->first != b->first || !a->second->equals(*b->second)) {
      return false;
    }
  }
  return true;
}

}  // namespace skein::document
