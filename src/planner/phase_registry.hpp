#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/search_options.hpp"
#include "planner/search_phase.hpp"

namespace mba::planner {

// The kinds of phase a search schedule may name, each one entry: its name,
// what its parameter is, one line of help, how to check the parameter and
// how to make the phase, as Fast Downward's search plug-ins are registered.
// The planner module registers its own (register_standard_phases); a
// researcher adds one by writing a SearchPhase and registering it, and
// hands the registry to the search (SearchOptions::registry). Never global.
class PhaseRegistry {
 public:
  using Maker = std::function<std::unique_ptr<SearchPhase>(double parameter)>;
  // What is wrong with a parameter (for instance "a weight is at least 1"), or nothing.
  using Check = std::function<std::optional<std::string>(double parameter)>;
  struct Kind {
    std::string name;
    std::string parameter;  // what it stands for, as "WIDTH"; empty: the kind takes none
    std::string help;
    Check check;  // none: any number
    Maker make;
  };

  // Throws std::invalid_argument on a duplicate name.
  void add(Kind kind);
  [[nodiscard]] const Kind* find(std::string_view name) const;
  [[nodiscard]] const std::vector<Kind>& entries() const { return kinds_; }
  // "hill, beam:WIDTH, ...", in the order they were added.
  [[nodiscard]] std::string names() const;
  // A schedule's text: phases separated by commas, e.g. "beam:16,first:5,complete:1".
  // Throws std::invalid_argument naming the phase and what was expected.
  [[nodiscard]] std::vector<PhaseSpec> parse(std::string_view text) const;
  // Throws std::invalid_argument for a kind it does not know.
  [[nodiscard]] std::unique_ptr<SearchPhase> make(const PhaseSpec& spec) const;

 private:
  [[nodiscard]] PhaseSpec parse_phase(std::string_view text) const;
  std::vector<Kind> kinds_;
};

// hill, beam, greedy, concurrent, first and complete.
void register_standard_phases(PhaseRegistry& registry);

}  // namespace mba::planner
