#include "nav/gray_image.hpp"

#include <png.h>

#include <fmt/format.h>
#include <cctype>
#include <fstream>
#include <sstream>

#include "io/file_error.hpp"
#include "io/text_file.hpp"

namespace mba::nav {

namespace {

// Larger images are refused before anything is allocated for them: a
// corrupt header must not ask for gigabytes.
constexpr std::size_t kMaxPixels = std::size_t{1} << 28;

void check_size(const std::filesystem::path& file, std::size_t width, std::size_t height) {
  if (width * height > kMaxPixels) {
    throw FileError(file, fmt::format("{} x {} pixels is more than MBA reads ({} at most)", width, height, kMaxPixels));
  }
}

bool has_png_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

// Reads the next header token of a PGM, skipping white space and comments.
std::string next_token(std::istream& in) {
  std::string token;
  while (in) {
    const int c = in.get();
    if (c == EOF) break;
    if (c == '#') {
      std::string comment;
      std::getline(in, comment);
      continue;
    }
    if (std::isspace(c)) {
      if (!token.empty()) break;
      continue;
    }
    token.push_back(static_cast<char>(c));
  }
  return token;
}

int header_number(std::istream& in, const std::filesystem::path& file, const char* what) {
  const std::string token = next_token(in);
  try {
    std::size_t used = 0;
    const int value = std::stoi(token, &used);
    if (used == token.size() && value > 0) return value;
  } catch (const std::exception&) {
  }
  throw FileError(file, fmt::format("PGM header: expected a positive {}, got '{}'", what, token));
}

GrayImage read_pgm(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file, "cannot open the image");
  const std::string magic = next_token(in);
  if (magic != "P5" && magic != "P2") {
    throw FileError(file, fmt::format("not a PGM image (expected P5 or P2, found '{}')", magic));
  }
  GrayImage image;
  image.width = header_number(in, file, "width");
  image.height = header_number(in, file, "height");
  const int maxval = header_number(in, file, "maximum value");
  if (maxval > 255) throw FileError(file, fmt::format("16-bit PGM (maximum value {}) is not supported", maxval));
  check_size(file, static_cast<std::size_t>(image.width), static_cast<std::size_t>(image.height));
  const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (magic == "P5") {
    const auto here = in.tellg();
    in.seekg(0, std::ios::end);
    const auto left = static_cast<std::size_t>(in.tellg() - here);
    in.seekg(here);
    if (left < count) throw FileError(file, fmt::format("truncated: expected {} pixels, found {}", count, left));
  }
  image.pixels.resize(count);
  const auto scale = [maxval](int v) { return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval); };
  if (magic == "P5") {
    in.read(reinterpret_cast<char*>(image.pixels.data()), static_cast<std::streamsize>(count));
    if (static_cast<std::size_t>(in.gcount()) != count) {
      throw FileError(file, fmt::format("truncated: expected {} pixels, found {}", count, in.gcount()));
    }
    if (maxval != 255) {
      for (auto& p : image.pixels) p = scale(p);
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      const std::string token = next_token(in);
      int v = -1;
      try {
        v = std::stoi(token);
      } catch (const std::exception&) {
      }
      if (v < 0 || v > maxval)
        throw FileError(file, fmt::format("pixel {}: expected 0 to {}, got '{}'", i, maxval, token));
      image.pixels[i] = scale(v);
    }
  }
  return image;
}

GrayImage read_png(const std::filesystem::path& file) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, file.c_str()) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw FileError(file, fmt::format("cannot read the PNG image: {}", why));
  }
  try {
    check_size(file, png.width, png.height);
  } catch (const FileError&) {
    png_image_free(&png);
    throw;
  }
  png.format = PNG_FORMAT_GRAY;
  GrayImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw FileError(file, fmt::format("cannot read the PNG image: {}", why));
  }
  return image;
}

}  // namespace

GrayImage read_gray_image(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw FileError(file, "the image file does not exist");
  require_regular_file(file);
  return has_png_extension(file) ? read_png(file) : read_pgm(file);
}

void write_gray_image(const GrayImage& image, const std::filesystem::path& file) {
  if (has_png_extension(file)) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = PNG_FORMAT_GRAY;
    if (png_image_write_to_file(&png, file.c_str(), 0, image.pixels.data(), 0, nullptr) == 0) {
      throw FileError(file, fmt::format("cannot write the PNG image: {}", png.message));
    }
    return;
  }
  std::ofstream out(file, std::ios::binary);
  out << "P5\n" << image.width << ' ' << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()), static_cast<std::streamsize>(image.pixels.size()));
  if (!out) throw FileError(file, "cannot write the image");
}

}  // namespace mba::nav
