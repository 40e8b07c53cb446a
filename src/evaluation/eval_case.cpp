#include "evaluation/eval_case.hpp"

#include "application/paper_application.hpp"
#include "evaluation/guard_oracle.hpp"

namespace mba::evaluation {

std::string map_name(const std::filesystem::path& waypoints_file) {
  std::string name = waypoints_file.filename().string();
  for (const std::string suffix : {".waypoints.yaml", ".yaml"}) {
    if (name.size() > suffix.size() && name.ends_with(suffix)) return name.substr(0, name.size() - suffix.size());
  }
  return name;
}

EvalCase make_case(std::string name, ScenarioSpec spec, std::optional<std::uint64_t> seed, const PlaceDistances& map) {
  EvalCase c;
  c.name = std::move(name);
  c.map = map_name(map.file());
  c.seed = seed;
  const OracleTasks tasks = oracle_tasks(spec.requests);
  const TravelMetres metres = [&map](const std::string& a, const std::string& b) { return map.metres(a, b); };
  const GuardBound bound = guards_upper_bound(tasks.guards, metres, spec.max_speed);
  c.guards_total = static_cast<int>(tasks.guards.size());
  c.deliveries_total = static_cast<int>(tasks.deliveries.size());
  c.oracle_guards = bound.keepable;
  c.oracle_chain = bound.chain;
  // The oracle knows Guards and deliveries: a day with other tasks (a
  // talk, a desk) is judged against planner off only.
  c.oracle_applies = std::ranges::all_of(spec.requests, [](const UserRequest& r) {
    const auto* t = std::get_if<TaskRequest>(&r.what);
    return t == nullptr || t->type == app::kGuardType || t->type == app::kDeliveryType;
  });
  c.deliveries_lower_bound_s = deliveries_lower_bound_s(tasks.deliveries, metres, spec.max_speed);
  // Only what a later request cancels is not judged.
  for (const auto& r : spec.requests)
    if (const auto* cancel = std::get_if<CancelRequest>(&r.what)) c.excluded.insert(cancel->id);
  c.spec = std::move(spec);
  return c;
}

}  // namespace mba::evaluation
