// `mba eval`: the decision-quality suite (docs/EVALUATION.md). Generates
// scenarios (or takes scenario files), runs each with the planner on and
// off, and compares what was kept and done with the oracle's bounds and the
// targets.
#include <fmt/format.h>
#include <charconv>
#include <fstream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "evaluation/case_sets.hpp"
#include "evaluation/eval_report.hpp"
#include "evaluation/eval_runner.hpp"
#include "geometry/mission_time.hpp"
#include "io/file_error.hpp"
#include "stop_signals.hpp"

namespace mba::cli {

namespace {

struct EvalCommandOptions {
  std::string count = "20";
  std::string seed = "1";
  std::string maps = "office,lab,corridors";
  std::string families = "all";
  std::string challenge_app = "applications/challenge.yaml";
  std::string maps_dir = "maps";
  std::string jobs = "2";
  std::string out = "runs/eval";
  bool check = false;
  bool reuse = false;
  std::vector<std::string> scenarios;
  std::string seeds;
};

// Bad arguments: the message, and exit status 2.
class BadArgument : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Whole numbers are read here rather than by CLI11, so that a bad one exits
// with status 2 and says which option it was.
std::uint64_t whole_number(const std::string& text, const char* option, std::uint64_t least) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || value < least)
    throw BadArgument(fmt::format("{}: expected a whole number from {}, got '{}'", option, least, text));
  return value;
}

std::vector<std::filesystem::path> map_files(const EvalCommandOptions& o) {
  std::vector<std::filesystem::path> files;
  std::stringstream list{o.maps};
  for (std::string name; std::getline(list, name, ',');) {
    if (name.empty()) continue;
    // A name (office, lab) is a waypoints file in --maps-dir; a path is itself.
    const bool path = name.find('/') != std::string::npos || name.ends_with(".yaml");
    const std::filesystem::path file =
        path ? std::filesystem::path{name} : std::filesystem::path{o.maps_dir} / (name + ".waypoints.yaml");
    if (!std::filesystem::is_regular_file(file))
      throw BadArgument(fmt::format("--maps: no waypoints file {} for '{}'", file.string(), name));
    files.push_back(file);
  }
  if (files.empty()) throw BadArgument("--maps: expected map names, e.g. office,lab");
  return files;
}

std::vector<evaluation::Family> families_of(const EvalCommandOptions& o) {
  if (o.families == "all") return evaluation::all_families();
  std::vector<evaluation::Family> out;
  std::stringstream list{o.families};
  for (std::string name; std::getline(list, name, ',');) {
    if (name.empty()) continue;
    const auto f = evaluation::family_named(name);
    if (!f) {
      std::string known;
      for (const auto each : evaluation::all_families())
        known += fmt::format("{}{}", known.empty() ? "" : ", ", to_string(each));
      throw BadArgument(fmt::format("--families: no family '{}' (known: {}, or all)", name, known));
    }
    out.push_back(*f);
  }
  if (out.empty()) throw BadArgument("--families: expected family names, e.g. mixed,comes-back");
  return out;
}

std::vector<evaluation::EvalCase> cases_for(const EvalCommandOptions& o, const std::filesystem::path& out) {
  if (!o.scenarios.empty()) {
    const auto seeds = whole_number(o.seeds.empty() ? "1" : o.seeds, "--seeds", 1);
    std::vector<std::filesystem::path> files(o.scenarios.begin(), o.scenarios.end());
    return evaluation::scenario_file_cases(files, static_cast<int>(seeds));
  }
  if (!o.seeds.empty()) throw BadArgument("--seeds: goes with --scenario FILE (generated scenarios use --seed)");
  const auto count = whole_number(o.count, "--count", 1);
  const auto seed = whole_number(o.seed, "--seed", 0);
  std::vector<evaluation::PlaceDistances> maps;
  for (const auto& file : map_files(o)) maps.emplace_back(file);
  const auto families = families_of(o);
  std::optional<evaluation::PlaceDistances> conference;
  evaluation::ChallengeWorld challenge{nullptr, o.challenge_app};
  if (std::ranges::find(families, evaluation::Family::ChallengeDay) != families.end()) {
    const auto floor = std::filesystem::path{o.maps_dir} / "conference.waypoints.yaml";
    if (!std::filesystem::is_regular_file(floor))
      throw BadArgument(fmt::format("--families challenge-day: no conference floor {}", floor.string()));
    if (!std::filesystem::is_regular_file(o.challenge_app))
      throw BadArgument(fmt::format("--challenge-app: no application file {}", o.challenge_app));
    conference.emplace(floor);
    challenge.conference = &*conference;
  }
  return evaluation::generated_cases(static_cast<int>(count), seed, maps, out / "scenarios", families, challenge);
}

std::string progress_line(const evaluation::RunProgress& p) {
  const auto& t = p.tally;
  return fmt::format(
      "[{}/{}] {} planner {}: {}/{} guards, {}/{} deliveries, {} cancelled, {} pending/failed, "
      "stand-still {:.0f} s, {} collisions, {} simulated in {:.1f} s\n",
      p.done, p.total, p.scenario.name, p.planner ? "on" : "off", t.guards_kept, t.guards_total, t.deliveries_done,
      t.deliveries_total, t.cancelled, t.pending + t.failed, t.longest_standstill_s, t.collisions,
      format_mm_ss(at_seconds(t.sim_time_s)), t.wall_time_s);
}

int evaluate(const EvalCommandOptions& o) {
  // Before any run's thread: SIGINT and SIGTERM stop the runs under way
  // (an external planner's process and folder too).
  const StopSignals stop;
  const auto jobs = whole_number(o.jobs, "--jobs", 1);
  const std::filesystem::path out{o.out};
  const auto cases = cases_for(o, out);
  evaluation::EvalOptions options;
  options.out = out / "runs";
  options.jobs = static_cast<int>(std::min<std::uint64_t>(jobs, 256));
  options.reuse = o.reuse;
  options.stop = stop.token();
  options.on_run = [](const evaluation::RunProgress& p) {
    fmt::print(stderr, "{}", progress_line(p));
    std::fflush(stderr);
  };
  const auto results = evaluation::run_evaluation(cases, options);
  const auto totals = evaluation::totals_of(results);
  const auto verdict = evaluation::check_targets(results);
  fmt::print("{}\n{}{}", evaluation::results_table(results), evaluation::totals_block(totals, verdict),
             evaluation::families_block(evaluation::totals_by_family(results)));
  std::filesystem::create_directories(out);
  std::ofstream json(out / "eval.json");
  json << evaluation::results_json(results, totals, verdict).dump(2) << '\n';
  if (!json) throw FileError(out / "eval.json", "cannot write the results");
  fmt::print("wrote {}/eval.json; the runs are in {}/\n", out.string(), options.out.string());
  return o.check && !verdict.met() ? 1 : 0;
}

}  // namespace

void add_eval_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<EvalCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Decision quality: scenarios run with the planner on and off, against an oracle and targets");
  cmd->add_option("--count", o->count, "How many scenarios to generate (default 20)")->type_name("N");
  cmd->add_option("--seed", o->seed, "The first scenario's seed; the others follow (default 1)")->type_name("S");
  cmd->add_option("--maps", o->maps,
                  "Maps to take in turn, by name in --maps-dir or as waypoints files (default "
                  "office,lab,corridors)")
      ->type_name("LIST");
  cmd->add_option("--families", o->families,
                  "Families of generated scenarios, taken in turn each time round the maps: mixed, "
                  "overlap-elsewhere, overlap-same-place, short-gaps, short-notice, comes-back, "
                  "deliveries-before-guard, burst, day-scale, challenge-day (on the conference floor of "
                  "--maps-dir), or all (default all)")
      ->type_name("LIST");
  cmd->add_option("--challenge-app", o->challenge_app,
                  "The application challenge days run (default applications/challenge.yaml)")
      ->type_name("FILE");
  cmd->add_option("--maps-dir", o->maps_dir, "Where map names are found (default maps)")->type_name("DIR");
  cmd->add_option("--jobs", o->jobs, "Runs at once (default 2)")->type_name("J");
  cmd->add_option("--out", o->out, "Where scenarios/, runs/ and eval.json go (default runs/eval)")->type_name("DIR");
  cmd->add_flag("--check", o->check, "Exit with status 1 when a target is missed");
  cmd->add_flag("--reuse", o->reuse,
                "Take the runs whose summary.json is in --out already from it (an evaluation cut short, resumed)");
  cmd->add_option("--scenario", o->scenarios, "A scenario file to run instead of generated ones (repeatable)")
      ->type_name("FILE");
  cmd->add_option("--seeds", o->seeds, "With --scenario: run each file over seeds 1 to K (default 1)")->type_name("K");
  // Unknown arguments come to the callback, to exit with status 2 as other bad ones do.
  cmd->allow_extras();
  cmd->callback([o, cmd, &exit_status] {
    try {
      if (const auto extras = cmd->remaining(); !extras.empty())
        throw BadArgument(fmt::format("unexpected argument '{}' (see mba eval --help)", extras.front()));
      const bool generating =
          cmd->count("--count") + cmd->count("--seed") + cmd->count("--maps") + cmd->count("--families") > 0;
      if (!o->scenarios.empty() && generating)
        throw BadArgument("--scenario runs the given files; --count, --seed and --maps are for generated scenarios");
      exit_status = evaluate(*o);
    } catch (const BadArgument& e) {
      fmt::print(stderr, "mba eval: {}\n", e.what());
      exit_status = 2;
    } catch (const FileError& e) {
      fmt::print(stderr, "mba eval: {}\n", e.what());
      exit_status = 2;
    } catch (const evaluation::EvaluationStopped& e) {
      fmt::print(stderr, "mba eval: {}; the same command with --reuse resumes\n", e.what());
      exit_status = 1;
    }
  });
}

}  // namespace mba::cli
