#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "pddl/model.hpp"

namespace mba::pddl {

// The PDDL 2.2 subset MBA reads, by requirement flag. A domain or problem
// that declares any other requirement is refused with its name. Domains
// declare :duration-inequalities when some of them use it (IPC 2002 rovers
// declares it and uses none): the flag is accepted, and a duration given
// by an inequality is refused where it is written.
inline constexpr std::string_view kSupportedRequirements[] = {
    ":strips",
    ":typing",
    ":negative-preconditions",
    ":disjunctive-preconditions",
    ":existential-preconditions",
    ":universal-preconditions",
    ":quantified-preconditions",
    ":conditional-effects",
    ":derived-predicates",
    ":adl",
    ":equality",
    ":durative-actions",
    ":numeric-fluents",
    ":fluents",
    ":timed-initial-literals",
    ":duration-inequalities",
};

// Parse a domain or problem text; `file` names it in errors. Throws
// SyntaxError ("file:line:column: what was expected") on anything malformed,
// undeclared or unsupported. A problem is checked against its domain: the
// domain's name, predicates, functions, types and constants.
Domain parse_domain(std::string_view text, const std::string& file);
Problem parse_problem(std::string_view text, const std::string& file, const Domain& domain);

// The same, from files; a file that cannot be read is a SyntaxError too.
Domain load_domain(const std::filesystem::path& path);
Problem load_problem(const std::filesystem::path& path, const Domain& domain);

// The whole of a text file (PDDL, plans); throws SyntaxError naming the file.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace mba::pddl
