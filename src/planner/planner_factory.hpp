#pragma once

#include <memory>
#include <string>

#include "planner/planner.hpp"

namespace mba::planner {

// Which planner to use: "builtin" (the default), or "external" with a
// command template, or the name of a preset ("popf", "optic", "lpg-td", "tfd").
struct PlannerChoice {
  std::string engine = "builtin";
  std::string command;
};

// Throws std::invalid_argument, saying what is accepted, on a bad choice.
std::unique_ptr<Planner> make_planner(const PlannerChoice& choice);

}  // namespace mba::planner
