#pragma once
// Which sketched surface is under a pixel (the app's Ctrl-click on a surface makes its volume).

#include "skein/document/document.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <optional>

namespace skein::tools::solid {

// Where a pixel's ray meets a surface: its id, the world point and the unit normal of the
// triangle hit (its winding's side).
struct SurfaceHit {
  document::Id id;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double t = 0.0;  // along the ray, world units
};

// The first surface hit by the ray through `pixel` of `camera` (either side), over every layer;
// nullopt when it hits none. Brute force over the surfaces' triangles.
std::optional<SurfaceHit> surfaceHit(const document::Document& doc, const view::Camera& camera,
                                     const Vec2& pixel);

// The id of the surface whose triangles the ray through `pixel` of `camera` hits first (either
// side), over every layer; nullopt when it hits none. Brute force over the surfaces' triangles.
std::optional<document::Id> surfaceAt(const document::Document& doc, const view::Camera& camera,
                                      const Vec2& pixel);

}  // namespace skein::tools::solid
