#pragma once
// Which sketched surface is under a pixel (the app's Ctrl-click on a surface makes its volume).

#include "skein/document/document.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <optional>

namespace skein::tools::solid {

// The id of the surface whose triangles the ray through `pixel` of `camera` hits first (either
// side), over every layer; nullopt when it hits none. Brute force over the surfaces' triangles.
std::optional<document::Id> surfaceAt(const document::Document& doc, const view::Camera& camera,
                                      const Vec2& pixel);

}  // namespace skein::tools::solid
