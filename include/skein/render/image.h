#pragma once
// An 8-bit RGBA picture in memory, as read back from a framebuffer, and PNG output.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace skein::render {

// Pixels row by row, row 0 being the TOP row of the picture (the pixel convention of
// view::Camera); 4 bytes per pixel (R, G, B, A), rgba.size() == 4 * width * height.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

// The image encoded as PNG bytes. Throws Error when the image is inconsistent (size does not
// match width x height) or cannot be encoded; `name` goes in the message.
std::string encodePng(const Image& image, const std::string& name = "PNG");

// Writes the image as a PNG file atomically (io::writeFileAtomically), replacing any existing
// file. Throws Error when the image is inconsistent or the file cannot be written (with the OS
// reason); the old file is then left as it was.
void writePng(const Image& image, const std::filesystem::path& path);

}  // namespace skein::render
