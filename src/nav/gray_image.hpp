#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace mba::nav {

// An 8-bit grayscale image; row 0 is the top row, as in the files.
struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major

  [[nodiscard]] std::uint8_t at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
  }
  friend bool operator==(const GrayImage&, const GrayImage&) = default;
};

// PGM (binary P5 or plain P2, 8-bit) and PNG (any PNG, converted to gray).
// Errors throw FileError naming the file and what is wrong.
[[nodiscard]] GrayImage read_gray_image(const std::filesystem::path& file);
// Binary PGM, or PNG when the file name ends in .png.
void write_gray_image(const GrayImage& image, const std::filesystem::path& file);

}  // namespace mba::nav
