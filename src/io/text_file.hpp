#pragma once

#include <filesystem>
#include <string>

namespace mba {

// A whole file as text. Throws FileError when it cannot be opened.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path);

}  // namespace mba
