#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "planner/planner.hpp"

namespace mba::planner {

// Which planner to use: an engine by name ("builtin", the default;
// "external" with a command template; a preset such as "popf"; or one a
// program registers, such as "remote"), with its command and separation.
struct PlannerChoice {
  std::string engine = "builtin";
  std::string command;
  // An external planner's separation between dependent happenings, instead
  // of its preset's (or VAL's 0.01 s for a plain command).
  std::optional<double> separation;
};

// The planner engines a run can name, each one entry: its name, one line of
// help and how to make it, as Fast Downward's plug-ins are registered. The
// planner module registers the ones it can make (register_standard_engines);
// the composition root adds those that need more than it may know (a
// planner process on the network). One per run; never global.
class EngineRegistry {
 public:
  using Maker = std::function<std::unique_ptr<Planner>(const PlannerChoice& choice)>;
  struct Engine {
    std::string name;
    std::string help;
    Maker make;
  };

  // Throws std::invalid_argument on a duplicate name.
  void add(std::string name, std::string help, Maker make);
  [[nodiscard]] const Engine* find(std::string_view name) const;
  [[nodiscard]] const std::vector<Engine>& entries() const { return engines_; }
  // "builtin, external, popf, ...", in the order they were added.
  [[nodiscard]] std::string names() const;
  // Throws std::invalid_argument for an unknown engine (naming the known
  // ones and the nearest) or a choice the engine refuses.
  [[nodiscard]] std::unique_ptr<Planner> make(const PlannerChoice& choice) const;
  // Every planner made from now on also stops its call when `stop` is
  // requested (the run's: SIGINT or SIGTERM), whatever its caller asked.
  void stop_all_with(std::stop_token stop) { stop_ = std::move(stop); }

 private:
  std::vector<Engine> engines_;
  std::stop_token stop_;
};

// builtin, external (a command of one's own) and the external presets.
void register_standard_engines(EngineRegistry& registry);

// A planner from the standard engines; throws as EngineRegistry::make does.
std::unique_ptr<Planner> make_planner(const PlannerChoice& choice);

}  // namespace mba::planner
