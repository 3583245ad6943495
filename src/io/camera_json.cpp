#include "skein/io/camera_json.h"

#include "skein/error.h"
#include "skein/json/json_vec.h"

namespace skein::io {

using json::toJson;

view::Camera cameraFromJson(const JsonReader& r) {
  r.requireObject();
  view::Camera c;
  c.eye = r["eye"].vec3();
  c.target = r["target"].vec3();
  c.up = r.vec3("up", c.up);
  c.fovYDeg = r.number("fov_y_deg", c.fovYDeg);
  c.orthoHeight = r.number("ortho_height", c.orthoHeight);
  c.nearClip = r.number("near", c.nearClip);
  c.farClip = r.number("far", c.farClip);
  if (r.has("viewport")) {
    const JsonReader vp = r["viewport"];
    if (vp.size() != 2) {
      vp.fail("[width, height] in pixels");
    }
    c.width = vp.at(0).integer();
    c.height = vp.at(1).integer();
  }
  const std::string projection = r.string("projection", "perspective");
  if (projection == "perspective") {
    c.projection = view::Projection::Perspective;
  } else if (projection == "orthographic") {
    c.projection = view::Projection::Orthographic;
  } else {
    r["projection"].fail(R"("perspective" or "orthographic")");
  }
  try {
    c.validate();
  } catch (const InputError& e) {
    throw withContext(r.path(), e);
  }
  return c;
}

nlohmann::json cameraToJson(const view::Camera& c) {
  nlohmann::json j;
  j["eye"] = toJson(c.eye);
  j["target"] = toJson(c.target);
  j["up"] = toJson(c.up);
  j["fov_y_deg"] = c.fovYDeg;
  j["viewport"] = {c.width, c.height};
  j["projection"] = c.projection == view::Projection::Perspective ? "perspective" : "orthographic";
  j["ortho_height"] = c.orthoHeight;
  j["near"] = c.nearClip;
  j["far"] = c.farClip;
  return j;
}

}  // namespace skein::io
