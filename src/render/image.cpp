#include "skein/render/image.h"

#include "skein/error.h"
#include "skein/io/atomic_file.h"

#include <stb_image_write.h>

#include <algorithm>
#include <string>

namespace skein::render {
namespace {

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<std::size_t>(size));
}

}  // namespace

std::string encodePng(const Image& image, const std::string& name) {
  const std::size_t expected =
      4 * static_cast<std::size_t>(std::max(image.width, 0)) * std::max(image.height, 0);
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != expected) {
    throw Error(name + ": expected a non-empty image with 4 bytes per pixel, " + "found " +
                std::to_string(image.width) + " x " + std::to_string(image.height) + " with " +
                std::to_string(image.rgba.size()) + " bytes");
  }
  std::string bytes;
  if (stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 4, image.rgba.data(),
                             4 * image.width) == 0 ||
      bytes.empty()) {
    throw Error(name + ": the PNG encoder failed (out of memory?)");
  }
  return bytes;
}

void writePng(const Image& image, const std::filesystem::path& path) {
  io::writeFileAtomically(path, encodePng(image, "PNG " + path.string()));
}

}  // namespace skein::render
