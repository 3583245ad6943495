#pragma once

#include "skein/json/json_reader.h"
#include "skein/view/camera.h"

namespace skein::io {

using json::JsonReader;

// {"eye", "target", "up", "fov_y_deg", "viewport": [w, h], "projection": "perspective" |
// "orthographic", "ortho_height", "near", "far"}; reading validates the camera.
view::Camera cameraFromJson(const JsonReader& r);
nlohmann::json cameraToJson(const view::Camera& camera);

}  // namespace skein::io
