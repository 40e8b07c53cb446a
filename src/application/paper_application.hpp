#pragma once

#include <string_view>

#include "application/application.hpp"

namespace mba::app {

// The paper's application, applications/paper.yaml with its domain
// domains/mba/domain.pddl, built into the program: a run needs no file
// beside the binary to do what the paper's robot did.
[[nodiscard]] Application paper_application();

// The application in `file`, or the paper's when `file` is empty.
[[nodiscard]] Application application_or_paper(const std::filesystem::path& file);

// The texts it is read from.
std::string_view paper_application_text();
std::string_view paper_domain_text();

}  // namespace mba::app
