#include "skein/json/json_vec.h"

namespace skein::json {

nlohmann::json toJson(const std::vector<Vec3>& points) {
  nlohmann::json a = nlohmann::json::array();
  for (const Vec3& p : points) {
    a.push_back(toJson(p));
  }
  return a;
}

nlohmann::json toJson(const std::vector<Vec3i>& triangles) {
  nlohmann::json a = nlohmann::json::array();
  for (const Vec3i& t : triangles) {
    a.push_back({t[0], t[1], t[2]});
  }
  return a;
}

}  // namespace skein::json
