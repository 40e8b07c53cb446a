#include "io/text_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <system_error>

#include "io/file_error.hpp"

namespace mba {

void require_regular_file(const std::filesystem::path& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) throw FileError(path, "cannot open the file");
  if (!std::filesystem::is_regular_file(status))
    throw FileError(path, std::filesystem::is_directory(status)
                              ? "a folder, where a file was expected"
                              : "not a regular file (a device or a pipe): MBA reads inputs from files only");
}

std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes) {
  require_regular_file(path);
  const auto too_large = [&] {
    return FileError(path, max_bytes % (std::size_t{1} << 20) == 0
                               ? fmt::format("larger than {} MiB: not an input MBA reads", max_bytes >> 20)
                               : fmt::format("larger than {} bytes: not an input MBA reads", max_bytes));
  };
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw FileError(path, "cannot open the file");
  if (size > max_bytes) throw too_large();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open the file");
  // As large as the file, and one byte more: it may have grown since.
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > size) throw too_large();
  return text;
}

}  // namespace mba
