#include "evaluation/run_tally.hpp"

#include <algorithm>

#include "application/paper_application.hpp"

namespace mba::evaluation {

RunTally tally_run(const nlohmann::json& summary, const std::set<std::string>& excluded) {
  RunTally t;
  for (const auto& task : summary.at("tasks")) {
    if (excluded.contains(task.at("id").get<std::string>())) continue;
    const std::string type = task.at("type").get<std::string>();
    const std::string status = task.at("status").get<std::string>();
    if (type == app::kGuardType) {
      ++t.guards_total;
      t.guards_kept += task.at("on_time").is_boolean() && task.at("on_time").get<bool>() ? 1 : 0;
    } else if (type == app::kDeliveryType) {
      ++t.deliveries_total;
      t.deliveries_done += status == "completed" ? 1 : 0;
    }
    // Done means done in time where time counts: a Guard kept late is not done.
    const bool timed = task.at("on_time").is_boolean();
    ++t.tasks_total;
    t.tasks_done += status == "completed" && (!timed || task.at("on_time").get<bool>()) ? 1 : 0;
    // A deadline its type declares (summary.json's `deadline`); a summary
    // written before it said so: the timed tasks.
    if (task.value("deadline", timed)) {
      ++t.deadlines_total;
      t.deadlines_kept += (timed ? task.at("on_time").get<bool>() : status == "completed") ? 1 : 0;
    }
    if (status == "completed" && task.at("completed_at_s").is_number())
      t.last_done_s = std::max(t.last_done_s, task.at("completed_at_s").get<double>());
    t.cancelled += status == "cancelled" ? 1 : 0;
    t.pending += status == "pending" ? 1 : 0;
    t.failed += status == "failed" ? 1 : 0;
  }
  t.longest_standstill_s = summary.value("longest_standstill_s", 0.0);
  if (const auto it = summary.find("longest_standstill_at_s"); it != summary.end() && it->is_number())
    t.longest_standstill_at_s = it->get<double>();
  t.collisions = summary.at("collisions").get<int>();
  t.lowest_battery = summary.value("lowest_battery", 1.0);
  t.recharges = summary.value("recharges", 0);
  t.preempted = summary.at("planner").value("preempted", 0);
  t.planner_calls = summary.at("planner").at("calls").get<int>();
  t.planner_cpu_s = summary.at("planner").value("cpu_s", 0.0);
  t.planner_longest_call_s = summary.at("planner").value("longest_call_s", 0.0);
  t.distance_m = summary.at("distance_m").get<double>();
  t.sim_time_s = summary.at("sim_time_s").get<double>();
  t.wall_time_s = summary.at("wall_time_s").get<double>();
  return t;
}

nlohmann::json to_json(const RunTally& t) {
  return {{"guards_total", t.guards_total},
          {"guards_kept", t.guards_kept},
          {"deliveries_total", t.deliveries_total},
          {"deliveries_done", t.deliveries_done},
          {"cancelled", t.cancelled},
          {"pending", t.pending},
          {"failed", t.failed},
          {"longest_standstill_s", t.longest_standstill_s},
          {"longest_standstill_at_s",
           t.longest_standstill_at_s ? nlohmann::json(*t.longest_standstill_at_s) : nlohmann::json(nullptr)},
          {"collisions", t.collisions},
          {"planner_calls", t.planner_calls},
          {"planner_cpu_s", t.planner_cpu_s},
          {"planner_longest_call_s", t.planner_longest_call_s},
          {"tasks_total", t.tasks_total},
          {"tasks_done", t.tasks_done},
          {"deadlines_total", t.deadlines_total},
          {"deadlines_kept", t.deadlines_kept},
          {"last_done_s", t.last_done_s},
          {"lowest_battery", t.lowest_battery},
          {"recharges", t.recharges},
          {"preempted", t.preempted},
          {"distance_m", t.distance_m},
          {"sim_time_s", t.sim_time_s},
          {"wall_time_s", t.wall_time_s}};
}

}  // namespace mba::evaluation
