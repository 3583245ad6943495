#pragma once
// The labelled gesture corpus (tests/data/gestures/*.json): a seeded, deterministic generator of
// "recorded-like" strokes for each gesture and for design strokes, with variations in scale,
// speed, rotation and noise, and its JSON form. See docs/gestures.md.

#include "skein/document/stroke.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace skein::tools::gestures::corpus {

// One labelled stroke: `label` is a gesture kind name ("tap", ..., "flick") or "design".
struct CorpusStroke {
  std::string id;  // "<label>-<base>-<variation>"
  std::string label;
  bool afterLasso = false;  // the context it is recognized in
  std::string variation;    // "recorded" or the scale, speed, rotation and noise applied
  document::Stroke stroke;
};

// The corpus classes, one file each: the seven gesture labels, then "design".
std::vector<std::string> corpusClasses();

// The strokes of one class, generated from a fixed seed (identical on every run). Salt 0 gives
// the committed corpus; any other salt a fresh one from the same distributions (held out).
std::vector<CorpusStroke> generateClass(const std::string& label, std::uint64_t salt = 0);

// The file text of one class (compact: one stroke per line).
std::string classToJsonText(const std::string& label, const std::vector<CorpusStroke>& strokes);

// The strokes of a class file's JSON; throws nlohmann::json::exception on a malformed file.
std::vector<CorpusStroke> classFromJson(const nlohmann::json& j);

}  // namespace skein::tools::gestures::corpus
