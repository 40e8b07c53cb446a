#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "application/application.hpp"

namespace mba::app {

// Reads the text of a file the application names (its PDDL domain).
using ReadFile = std::function<std::string(const std::filesystem::path&)>;

// Reads and checks an application file: every key known, every type's
// parameters of a known kind, every recipe's places parameters of the
// task, every template's predicate or function in the domain with its
// arity and every slot one the task has, every action of the domain given
// a meaning. Throws FileError naming the file, the line and what was
// expected (a domain that does not parse: the domain's file and line).
Application load_application(const std::filesystem::path& file);
// `text` read as if it were `file`; `read` gives the domain's text.
Application load_application(const std::filesystem::path& file, std::string_view text, const ReadFile& read);

}  // namespace mba::app
