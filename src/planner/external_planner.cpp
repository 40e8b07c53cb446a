#include "planner/external_planner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <fstream>

#include "pddl/ground_task.hpp"
#include "pddl/negation_compilation.hpp"
#include "pddl/parser.hpp"
#include "pddl/syntax_error.hpp"
#include "pddl/validator.hpp"
#include "pddl/writer.hpp"
#include "planner/child_process.hpp"

namespace mba::planner {
namespace {

namespace fs = std::filesystem;

struct Preset {
  std::string_view name;
  std::string_view command;
  double separation;
  bool negative_conditions = true;
};

// What each planner is usually called as, on its own command line, and the
// gap it leaves between dependent happenings: POPF and OPTIC schedule with
// an epsilon of 0.001 s (VAL accepts their plans with -t 0.001). Both get
// their tasks without negative conditions: OPTIC stops at one ("does not
// fully support ADL"), and POPF's search does not see them (the robot
// domain's small problem: no plan in 30 s as it is, one in 0.04 s without).
constexpr std::array<Preset, 4> kPresets = {{
    {"popf", "popf {domain} {problem}", 0.001, false},
    {"optic", "optic-clp -N {domain} {problem}", 0.001, false},
    {"lpg-td", "lpg-td -o {domain} -f {problem} -out {plan} -n 3", 0.01},
    {"tfd", "plan.py {domain} {problem} {plan}", 0.01},
}};

fs::path make_work_directory() {
  std::string pattern = (fs::temp_directory_path() / "mba-plan-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a working directory for the planner");
  return pattern;
}

// What the planner wrote, up to the cap its files were held to.
std::string read_or_empty(const fs::path& p) {
  std::error_code error;
  const auto size = fs::file_size(p, error);
  if (error) return {};
  std::ifstream in(p, std::ios::binary);
  std::string text(std::min<std::uintmax_t>(size, kMaxChildFileBytes), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

// The call's working folder goes with the call, on every way out.
struct RemovedAtEnd {
  explicit RemovedAtEnd(fs::path folder) : dir(std::move(folder)) {}
  fs::path dir;
  RemovedAtEnd(const RemovedAtEnd&) = delete;
  RemovedAtEnd& operator=(const RemovedAtEnd&) = delete;
  ~RemovedAtEnd() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

}  // namespace

std::optional<ExternalPlannerConfig> external_preset(std::string_view name) {
  for (const auto& p : kPresets)
    if (p.name == name)
      return ExternalPlannerConfig{std::string(p.command), std::string(p.name), p.separation, p.negative_conditions};
  return std::nullopt;
}

std::vector<std::string> external_preset_list() {
  std::vector<std::string> out;
  for (const auto& p : kPresets) out.emplace_back(p.name);
  return out;
}

std::string external_preset_names() { return fmt::format("{}", fmt::join(external_preset_list(), ", ")); }

ExternalPlanner::ExternalPlanner(ExternalPlannerConfig config) : config_(std::move(config)) {
  if (config_.command.find("{domain}") == std::string::npos || config_.command.find("{problem}") == std::string::npos)
    throw std::invalid_argument(
        fmt::format("planner command '{}' must contain {{domain}} and {{problem}}", config_.command));
}

namespace {

// The task as the planner reads it, in `dir`: with its negative conditions
// compiled away for a planner that has none (its plans are plans for the
// original too: the actions are the same).
void write_task(const ExternalPlannerConfig& config, const PlanRequest& request, const fs::path& dir) {
  if (config.negative_conditions) {
    std::ofstream(dir / "domain.pddl") << pddl::write_domain(*request.domain);
    std::ofstream(dir / "problem.pddl") << pddl::write_problem(*request.problem);
    return;
  }
  const pddl::DomainAndProblem positive = pddl::compile_negative_conditions(*request.domain, *request.problem);
  std::ofstream(dir / "domain.pddl") << pddl::write_domain(positive.domain);
  std::ofstream(dir / "problem.pddl") << pddl::write_problem(positive.problem);
}

// A file at the cap was cut short (its writer stopped by SIGXFSZ): what it
// holds is no plan, and reading megabytes of it would be wasted. Says which.
std::optional<std::string> cut_short(const std::string& planner, const fs::path& dir, std::vector<fs::path> written) {
  for (const char* stream : {"stdout.txt", "stderr.txt"}) written.push_back(dir / stream);
  for (const fs::path& f : written) {
    std::error_code error;
    if (fs::file_size(f, error) >= kMaxChildFileBytes && !error)
      return fmt::format("{} wrote {} MiB or more to {}: stopped there, no plan read", planner,
                         kMaxChildFileBytes >> 20, f.filename().string());
  }
  return std::nullopt;
}

// The best valid plan among `sources` (name, text) into `result`; what was
// wrong with the first one that was not, if any.
std::string take_best_plan(const ExternalPlannerConfig& config, const PlanRequest& request,
                           const std::vector<std::pair<std::string, std::string>>& sources, PlanResult& result) {
  const pddl::GroundTask task = pddl::ground(*request.domain, *request.problem);
  const bool minimise = !request.problem->metric || request.problem->metric->minimize;
  std::optional<double> best_objective;
  std::string first_problem;
  for (const auto& [source, text] : sources) {
    std::vector<pddl::Plan> plans;
    try {
      plans = pddl::parse_plans(text, config.name + " " + source);
    } catch (const pddl::SyntaxError& e) {
      if (first_problem.empty()) first_problem = fmt::format("unreadable plan: {}", e.what());
      continue;
    }
    for (auto& plan : plans) {
      const auto check = pddl::validate(task, plan, {.tolerance = config.separation});
      if (!check.valid) {
        if (first_problem.empty())
          first_problem = fmt::format("its plan in {} is invalid: {}", source, check.describe());
        continue;
      }
      const double objective = check.metric.value_or(check.makespan);
      if (!best_objective || (minimise ? objective < *best_objective : objective > *best_objective)) {
        best_objective = objective;
        result.plan = std::move(plan);
        result.makespan = check.makespan;
        result.metric = check.metric;
        ++result.statistics.plans_found;
      }
    }
  }
  return first_problem;
}

// Why the run left no plan, most telling first.
void explain_no_plan(const ExternalPlannerConfig& config, const ProcessOutcome& run, const std::string& first_problem,
                     std::chrono::milliseconds time_limit, PlanResult& result) {
  if (!run.started) {
    result.message = run.error;
  } else if (run.cancelled) {
    result.status = PlanStatus::Cancelled;
    result.message = fmt::format("{} was cancelled and stopped", config.name);
  } else if (run.timed_out) {
    result.status = PlanStatus::NoPlanInTime;
    result.message = fmt::format("{} found no plan within {} ms and was stopped", config.name, time_limit.count());
  } else if (run.signal != 0) {
    result.message = fmt::format("{} crashed (signal {})", config.name, run.signal);
  } else if (!first_problem.empty()) {
    result.message = fmt::format("{}: {}", config.name, first_problem);
  } else if (run.exit_code == 127) {
    result.message = fmt::format("{}: command not found or not runnable: {}", config.name, config.command);
  } else {
    result.message = fmt::format("{} printed no plan (exit status {})", config.name, run.exit_code);
  }
}

}  // namespace

PlanResult ExternalPlanner::plan(const PlanRequest& request, std::stop_token stop) {
  PlanResult result;
  const auto began = std::chrono::steady_clock::now();
  fs::path dir;
  try {
    dir = make_work_directory();
  } catch (const std::exception& e) {
    result.message = e.what();
    return result;
  }
  const RemovedAtEnd removed{dir};
  write_task(config_, request, dir);
  std::string command = config_.command;
  command = replace_all(command, "{domain}", shell_quoted(dir / "domain.pddl"));
  command = replace_all(command, "{problem}", shell_quoted(dir / "problem.pddl"));
  command = replace_all(command, "{plan}", shell_quoted(dir / "plan.txt"));

  const ProcessOutcome run =
      run_child_process(command, dir, dir / "stdout.txt", dir / "stderr.txt", began + request.time_limit, stop);
  result.statistics.total_seconds = run.seconds;

  // Every plan it left: on stdout, in {plan}, in {plan}.N and {plan}_N.SOL.
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().starts_with("plan.txt")) files.push_back(entry.path());
  std::ranges::sort(files);
  if (auto why = cut_short(config_.name, dir, files)) {
    result.message = std::move(*why);
    return result;
  }
  std::vector<std::pair<std::string, std::string>> sources;  // name, text
  sources.emplace_back("stdout", pddl::plan_lines(read_or_empty(dir / "stdout.txt")));
  for (const auto& f : files) sources.emplace_back(f.filename().string(), pddl::plan_lines(read_or_empty(f)));
  const std::string first_problem = take_best_plan(config_, request, sources, result);
  if (result.plan) {
    result.status = PlanStatus::Solved;
    result.separation = config_.separation;
    return result;
  }
  explain_no_plan(config_, run, first_problem, request.time_limit, result);
  return result;
}

}  // namespace mba::planner
