// `mba plan` and `mba validate`: the PDDL black box on its own, for planning
// researchers and for checking what a planner prints.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "commands.hpp"
#include "number_checks.hpp"
#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/syntax_error.hpp"
#include "pddl/validator.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/external_planner.hpp"
#include "planner/planner_factory.hpp"
#include "planner/search_phases.hpp"
#include "stop_signals.hpp"

namespace mba::cli {
namespace {

struct PlanOptions {
  std::string domain;
  std::string problem;
  double timeout = 10.0;
  std::string planner = "builtin";
  std::string command;
  std::optional<double> separation;
  bool anytime = false;
  std::string search;  // the built-in planner's phases; empty: its default
  bool no_polish = false;
};

struct ValidateOptions {
  std::string domain;
  std::string problem;
  std::string plan;
  double tolerance = 0.01;
};

int plan(const PlanOptions& o) {
  // --timeout is for the whole call: reading the files counts too.
  const auto started = std::chrono::steady_clock::now();
  // SIGINT and SIGTERM stop the planner as a cancellation: an external
  // planner's process is stopped and its working folder removed, and the
  // built-in planner prints the best plan it has.
  const StopSignals stop;
  pddl::Domain domain;
  pddl::Problem problem;
  std::unique_ptr<planner::Planner> engine;
  try {
    domain = pddl::load_domain(o.domain);
    problem = pddl::load_problem(o.problem, domain);
    if (o.planner == "builtin") {
      // The built-in planner reports each better plan as it finds it: long
      // anytime runs show their progress on stderr.
      planner::SearchOptions search;
      if (!o.search.empty()) search.phases = planner::parse_search_phases(o.search);
      search.polish = !o.no_polish;
      search.on_plan = [start = std::chrono::steady_clock::now()](const pddl::Plan& p, double objective) {
        fmt::print(stderr, "; {:.3f} s: a plan of {} steps, makespan {:.3f}, objective {:.3f}\n",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), p.steps.size(),
                   p.makespan(), objective);
      };
      engine = std::make_unique<planner::BuiltinPlanner>(search);
    } else {
      if (!o.search.empty() || o.no_polish)
        throw std::invalid_argument("--search and --no-polish are for the built-in planner only");
      engine = planner::make_planner(planner::PlannerChoice{o.planner, o.command, o.separation});
    }
  } catch (const pddl::SyntaxError& e) {
    fmt::print(stderr, "mba plan: {}\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "mba plan: {}\n", e.what());
    return 2;
  }
  if (o.planner == "external" && o.command.empty()) {
    fmt::print(stderr, "mba plan: --planner external needs --command \"... {{domain}} {{problem}} ...\"\n");
    return 2;
  }
  planner::PlanRequest request;
  request.domain = &domain;
  request.problem = &problem;
  const auto spent = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - started);
  request.time_limit = std::max(std::chrono::milliseconds(static_cast<long>(o.timeout * 1000.0)) - spent,
                                std::chrono::milliseconds::zero());
  request.anytime = o.anytime;
  const planner::PlanResult result = engine->plan(request, stop.token());
  // Flushed before the engine frees its search (seconds, after a long one):
  // a caller that stops this process at its deadline still reads the plan.
  const auto& s = result.statistics;
  if (!result.has_plan()) {
    fmt::print("; {}: {}\n", planner::to_string(result.status), result.message);
    fmt::print("; {} states expanded in {:.3f} s\n", s.expanded, s.total_seconds);
    std::fflush(stdout);
    return result.status == planner::PlanStatus::Failed ? 2 : 1;
  }
  fmt::print("{}", pddl::write_plan(*result.plan));
  fmt::print("; makespan {:.6f}", result.makespan);
  if (result.metric) fmt::print(", metric {:.6f}", *result.metric);
  fmt::print(" ({})\n", planner::to_string(result.status));
  fmt::print("; planner {}: {} states expanded, {} plan(s)", engine->name(), s.expanded, s.plans_found);
  if (s.first_plan_seconds) fmt::print(", first after {:.3f} s", *s.first_plan_seconds);
  if (s.best_plan_seconds) fmt::print(", best after {:.3f} s", *s.best_plan_seconds);
  fmt::print(", {:.3f} s in all\n", s.total_seconds);
  std::fflush(stdout);
  return 0;
}

int validate(const ValidateOptions& o) {
  try {
    const pddl::Domain domain = pddl::load_domain(o.domain);
    const pddl::Problem problem = pddl::load_problem(o.problem, domain);
    const pddl::Plan plan = pddl::parse_plan(pddl::read_text_file(o.plan), o.plan);
    const auto result = pddl::validate(pddl::ground(domain, problem), plan, {.tolerance = o.tolerance});
    fmt::print("{}\n", result.describe());
    return result.valid ? 0 : 1;
  } catch (const pddl::SyntaxError& e) {
    fmt::print(stderr, "mba validate: {}\n", e.what());
    return 2;
  }
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan for a PDDL 2.2 domain and problem; print the plan in IPC format");
  cmd->add_option("domain", o->domain, "PDDL domain file")->required();
  cmd->add_option("problem", o->problem, "PDDL problem file")->required();
  cmd->add_option("--timeout", o->timeout, "seconds the planner may take")
      ->capture_default_str()
      ->check(finite_between(0.001, 86'400));
  cmd->add_option("--planner", o->planner,
                  "builtin, external (with --command), or a preset: " + planner::external_preset_names())
      ->capture_default_str();
  cmd->add_option("--command", o->command, "external planner command with {domain}, {problem} and {plan} placeholders");
  cmd->add_option("--separation", o->separation,
                  "an external planner's gap between dependent happenings, which its plans are validated with "
                  "(VAL's -t); default: its preset's (0.001 for popf and optic), else 0.01")
      ->check(CLI::Range(0.001, 0.01));
  cmd->add_flag("--anytime", o->anytime, "keep improving the plan until the timeout");
  cmd->add_option("--search", o->search,
                  "the built-in planner's phases, in order: hill (enforced hill climbing over helpful actions, "
                  "until a first plan), beam:WIDTH, greedy:WEIGHT and concurrent:WEIGHT (by actions, until no better "
                  "plan), first:WEIGHT (by time, until a first plan), complete:WEIGHT (to the end of the space); "
                  "where several agents act, the leading hill, greedy, concurrent and first phases take turns until "
                  "a first plan; default, where one agent does every action one at a time: " +
                      planner::to_string(planner::one_agent_phases()) +
                      "; else: " + planner::to_string(planner::general_phases()));
  cmd->add_flag("--no-polish", o->no_polish,
                "with --anytime, do not reorder the best plan's tasks between the built-in planner's phases");
  cmd->footer(
      "Exit status: 0 a plan was found; 1 the problem is unsolvable or no plan was found in time; 2 bad input.\n"
      "Every plan printed has passed the validator.");
  cmd->callback([o, &exit_status] { exit_status = plan(*o); });

  auto v = std::make_shared<ValidateOptions>();
  CLI::App* val = app.add_subcommand("validate", "Check a temporal plan against a PDDL 2.2 domain and problem");
  val->add_option("domain", v->domain, "PDDL domain file")->required();
  val->add_option("problem", v->problem, "PDDL problem file")->required();
  val->add_option("plan", v->plan, "plan in IPC format, e.g. 0.000: (goto r p1 p3) [20.000]")->required();
  val->add_option("--tolerance", v->tolerance, "seconds within which happenings are simultaneous (VAL's default)")
      ->capture_default_str()
      ->check(finite_between(1e-9, 1));
  val->footer(
      "Prints 'valid' with the makespan and metric, or the first violation with its plan line.\n"
      "Exit status: 0 valid; 1 invalid; 2 bad input.");
  val->callback([v, &exit_status] { exit_status = validate(*v); });
}

}  // namespace mba::cli
