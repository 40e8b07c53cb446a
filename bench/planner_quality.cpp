// bench_planner: planning time and plan quality of the built-in planner on
// generated robot problems, against the optimum computed independently by
// dynamic programming. Prints one row per instance.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "paper_problems/robot_instances.hpp"
#include "paper_problems/robot_optimum.hpp"
#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/writer.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/search_phases.hpp"
#include "planner/sequential_bound.hpp"
#include "planner/temporal_relaxation.hpp"

namespace {

struct Row {
  int waypoints;
  int deliveries;
  int guards;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Planning time and quality of the built-in planner on generated robot problems", "bench_planner"};
  double limit = 10.0;
  int seeds = 1;
  int max_tasks = 24;
  app.add_option("--time-limit", limit, "seconds per instance (anytime)")->capture_default_str();
  app.add_option("--seeds", seeds, "instances per size")->capture_default_str();
  app.add_option("--max-tasks", max_tasks, "largest instance, in tasks")->capture_default_str();
  int min_tasks = 0;
  app.add_option("--min-tasks", min_tasks, "smallest instance, in tasks")->capture_default_str();
  int optimum_up_to = 16;
  app.add_option("--optimum-up-to", optimum_up_to,
                 "compute the optimum for instances of up to this many tasks (24 takes minutes and about 7 GB each)")
      ->capture_default_str()
      ->check(CLI::Range(0, 26));
  std::string search;
  app.add_option("--search", search, "the built-in planner's phases (see mba plan --help)");
  std::string problems_dir;
  app.add_option("--write-problems", problems_dir,
                 "also write each instance as DIR/wpsW-tasksT-seedS.pddl, to run other planners on them");
  CLI11_PARSE(app, argc, argv);

  const auto domain = mba::pddl::load_domain(std::string(MBA_SOURCE_DIR) + "/domains/mba/domain.pddl");
  const Row rows[] = {{8, 1, 1}, {8, 3, 1}, {8, 6, 2}, {12, 9, 3}, {8, 12, 4}, {16, 12, 4}, {30, 12, 4}, {30, 18, 6}};
  fmt::print("{:>4} {:>5} {:>4} {:>4} {:>10} {:>10} {:>10} {:>10} {:>10} {:>8} {:>9}\n", "wps", "tasks", "seed", "opt?",
             "first[s]", "first/opt", "best[s]", "best/opt", "optimum", "expanded", "status");
  for (const Row& row : rows) {
    const int tasks = row.deliveries + row.guards;
    if (tasks > max_tasks || tasks < min_tasks) continue;
    for (int seed = 1; seed <= seeds; ++seed) {
      const auto inst = mba::paper::make_robot_instance(
          {row.waypoints, row.deliveries, row.guards, static_cast<std::uint32_t>(seed)});
      const auto problem = mba::paper::make_robot_problem(domain, inst.world, inst.now, inst.goals);
      if (!problems_dir.empty()) {
        std::filesystem::create_directories(problems_dir);
        std::ofstream(fmt::format("{}/wps{}-tasks{}-seed{}.pddl", problems_dir, row.waypoints, tasks, seed))
            << mba::pddl::write_problem(problem);
      }
      if (tasks > 16 && tasks <= optimum_up_to)
        fmt::print(stderr, "computing the optimum of {} tasks on {} waypoints, seed {}...\n", tasks, row.waypoints,
                   seed);
      const double optimum = tasks <= optimum_up_to ? mba::paper::optimal_makespan(inst) : NAN;
      // Beyond the dynamic programme's reach, an admissible lower bound
      // (the planner's own, at the initial state) bounds the gap from above.
      const auto task = mba::pddl::ground(domain, problem);
      mba::planner::TemporalRelaxation relaxation(task);
      const double lower_bound = std::max(relaxation.estimate(task.initial, 0.0, {}, 0).earliest_goal,
                                          mba::planner::SequentialBound(task).estimate(task.initial, 0.0, {}));
      double first_makespan = NAN;
      mba::planner::SearchOptions options;
      if (!search.empty()) options.phases = mba::planner::parse_search_phases(search);
      options.on_plan = [&](const mba::pddl::Plan& p, double) {
        if (std::isnan(first_makespan)) first_makespan = p.makespan();
      };
      mba::planner::BuiltinPlanner planner(options);
      mba::planner::PlanRequest request{&domain, &problem, std::chrono::milliseconds(static_cast<long>(limit * 1000)),
                                        true};
      const auto r = planner.plan(request, std::stop_token{});
      const auto& s = r.statistics;
      fmt::print("{:>4} {:>5} {:>4} {:>4} {:>10.4f} {:>10.4f} {:>10.3f} {:>10.4f} {:>10.1f} {:>8.3f} {:>8} {:>9}\n",
                 row.waypoints, tasks, seed, r.status == mba::planner::PlanStatus::SolvedOptimal ? "yes" : "no",
                 s.first_plan_seconds.value_or(NAN), first_makespan / optimum, s.best_plan_seconds.value_or(NAN),
                 r.makespan / optimum, optimum, r.makespan / lower_bound, s.expanded,
                 mba::planner::to_string(r.status));
      std::fflush(stdout);
    }
  }
  return 0;
}
