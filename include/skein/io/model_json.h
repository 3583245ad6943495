#pragma once
// The model format written by `skein replay --out` (docs/formats.md):
// {"skein_model": 1, "layers": [names], "layer_states": [{"name", "visible", "locked"}], "curves":
// [...], "surfaces": [...], "volumes": [...], "meshes": [...],
//  "events": [{"index", "ms", "stages": {...}}]}.

#include "skein/document/document.h"
#include "skein/session/session.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace skein::io {

// The document's geometry, without timings; equal documents give equal JSON.
nlohmann::json modelToJson(const document::Document& doc);
// The model with the timings of each stroke event.
nlohmann::json modelToJson(const document::Document& doc,
                           const std::vector<session::EventTiming>& timings);
// The model with the timings and the session's layer choice: "drawing_layer" (where strokes go)
// and "base_layer" (what they are inferred against, Session::baseLayer()).
nlohmann::json modelToJson(const session::Session& session);
// Writes JSON text to a file atomically (io::writeFileAtomically); throws Error naming it and the
// OS reason on failure, leaving the old file as it was.
void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& json);

}  // namespace skein::io
