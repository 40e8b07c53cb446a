#include "evaluation/place_distances.hpp"

#include <algorithm>

#include "nav/cost_map.hpp"
#include "scenario/scenario_simulator.hpp"

namespace mba::evaluation {

PlaceDistances::PlaceDistances(const std::filesystem::path& waypoints_file)
    : file_(waypoints_file), places_(nav::load_waypoints(waypoints_file)) {
  std::vector<nav::Waypoint> all = places_.waypoints;
  for (const auto& w : all) waypoints_.push_back(w.name);
  all.push_back(places_.dock_place());
  const nav::CostMap costs{places_.map.grid, {.robot_radius = kPlanningRadius}};
  table_.emplace(costs, all);
  for (std::size_t i = 0; i < table_->size(); ++i) {
    for (std::size_t j = 0; j < table_->size(); ++j) {
      if (const auto d = table_->between(i, j)) diameter_ = std::max(diameter_, *d);
    }
  }
}

std::optional<double> PlaceDistances::metres(const std::string& from, const std::string& to) const {
  const auto& names = table_->names();
  if (std::find(names.begin(), names.end(), from) == names.end() ||
      std::find(names.begin(), names.end(), to) == names.end())
    return std::nullopt;
  return table_->between(from, to);
}

}  // namespace mba::evaluation
