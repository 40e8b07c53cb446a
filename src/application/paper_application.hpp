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

// Its two task types, which the paper's shorthands ask for (`guard:` and
// `deliver:` in a scenario, guard and deliver in `mba request`); the
// evaluation's generator writes them, and its tally and oracle count them.
inline constexpr std::string_view kGuardType = "Guard";
inline constexpr std::string_view kDeliveryType = "Deliver-Message";

// The texts it is read from.
std::string_view paper_application_text();
std::string_view paper_domain_text();

}  // namespace mba::app
