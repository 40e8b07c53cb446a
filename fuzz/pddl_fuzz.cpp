// PDDL domains, problems and plans: anything but a clean SyntaxError is a
// finding, and so is a domain or problem that does not survive a round trip
// through the writer.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "pddl/parser.hpp"
#include "pddl/plan.hpp"
#include "pddl/syntax_error.hpp"
#include "pddl/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const mba::pddl::Domain robot = mba::pddl::load_domain(MBA_SOURCE_DIR "/domains/mba/domain.pddl");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto domain = mba::pddl::parse_domain(text, "fuzz.pddl");
    if (mba::pddl::parse_domain(mba::pddl::write_domain(domain), "again.pddl") != domain) std::abort();
  } catch (const mba::pddl::SyntaxError&) {
  }
  try {
    const auto problem = mba::pddl::parse_problem(text, "fuzz.pddl", robot);
    if (mba::pddl::parse_problem(mba::pddl::write_problem(problem), "again.pddl", robot) != problem) std::abort();
  } catch (const mba::pddl::SyntaxError&) {
  }
  try {
    (void)mba::pddl::parse_plans(text, "plan.txt");
  } catch (const mba::pddl::SyntaxError&) {
  }
  return 0;
}
