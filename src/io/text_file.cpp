#include "io/text_file.hpp"

#include <fstream>
#include <sstream>

#include "io/file_error.hpp"

namespace mba {

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw FileError(path, "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace mba
