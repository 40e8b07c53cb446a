#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "planner/planner.hpp"

namespace mba::planner {

// Which planner to use: "builtin" (the default), or "external" with a
// command template, or the name of a preset ("popf", "optic", "lpg-td", "tfd").
struct PlannerChoice {
  std::string engine = "builtin";
  std::string command;
  // An external planner's separation between dependent happenings, instead
  // of its preset's (or VAL's 0.01 s for a plain command).
  std::optional<double> separation;
};

// Throws std::invalid_argument, saying what is accepted, on a bad choice.
std::unique_ptr<Planner> make_planner(const PlannerChoice& choice);

// Makes the planners this module cannot: those that need what it must not
// know, such as "remote", a planner process on the network (net). Returns
// null for a choice it does not know either. The composition root gives
// one to whoever makes planners from configuration.
using PlannerMaker = std::function<std::unique_ptr<Planner>(const PlannerChoice& choice)>;

// make_planner for the engines it knows, `others` for the rest; throws as
// make_planner does when neither knows the choice.
std::unique_ptr<Planner> make_planner(const PlannerChoice& choice, const PlannerMaker& others);

}  // namespace mba::planner
