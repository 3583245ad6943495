// Writes the gesture corpus: generate_gesture_corpus <dir> writes <dir>/<class>.json for every
// class. The committed corpus is tests/data/gestures; test_gesture_recognizer checks it matches.

#include "tools/gestures/gesture_corpus.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: generate_gesture_corpus <output dir>\n");
    return 2;
  }
  namespace corpus = skein::tools::gestures::corpus;
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  for (const std::string& label : corpus::corpusClasses()) {
    const auto strokes = corpus::generateClass(label);
    std::ofstream out(dir / (label + ".json"), std::ios::binary);
    out << corpus::classToJsonText(label, strokes);
    if (!out.flush()) {
      std::fprintf(stderr, "cannot write %s\n", (dir / (label + ".json")).c_str());
      return 1;
    }
    std::printf("%s: %zu strokes\n", label.c_str(), strokes.size());
  }
  return 0;
}
