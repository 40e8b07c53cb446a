#include "application/paper_application.hpp"

#include "application/application_file.hpp"
#include "io/file_error.hpp"

namespace mba::app {

Application paper_application() {
  const std::filesystem::path file = "applications/paper.yaml";
  return load_application(file, paper_application_text(), [](const std::filesystem::path& path) {
    if (path == std::filesystem::path{"domains/mba/domain.pddl"}) return std::string{paper_domain_text()};
    throw FileError(path, "the built-in paper application names no other file");
  });
}

Application application_or_paper(const std::filesystem::path& file) {
  return file.empty() ? paper_application() : load_application(file);
}

}  // namespace mba::app
