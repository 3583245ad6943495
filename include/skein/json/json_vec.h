#pragma once

#include "skein/types.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace skein::json {

// [x, y, z]
inline nlohmann::json toJson(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
// [[x, y, z], ...]
nlohmann::json toJson(const std::vector<Vec3>& points);
// [[a, b, c], ...]
nlohmann::json toJson(const std::vector<Vec3i>& triangles);

}  // namespace skein::json
