// bench_ipc: the built-in planner on the IPC's temporal benchmark sets, side
// by side with OPTIC and POPF where they are installed. Every planner runs as
// a process of its own with the same time limit; every plan it prints is
// checked with MBA's validator and, when it is installed, VAL. Prints per
// domain the coverage, the median time to a first plan and the IPC quality
// score (the best makespan any planner found over this planner's, summed
// over the instances). docs/PERFORMANCE.md has the figures.
//
// A run over a whole development set at 60 s takes hours: --results keeps
// every outcome in a file as it comes, and a later run with the same file
// takes them from there instead of running them again (--rerun names the
// planners whose outcomes are run again, as after a change to mba).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/plan.hpp"
#include "pddl/validator.hpp"
#include "planner/child_process.hpp"

namespace {

namespace fs = std::filesystem;
namespace pddl = mba::pddl;
using Clock = std::chrono::steady_clock;
using mba::planner::replace_all;
using mba::planner::shell_quoted;

struct Contender {
  std::string name;
  std::string command;  // with {domain} and {problem}; empty: not installed, its outcomes come from --results only
  double separation;    // what its plans are validated with
  // Beyond the time limit: mba stops itself at its --timeout and prints its
  // best plan, which takes a moment; the peers are stopped at the limit.
  double grace = 0.0;
};

struct Instance {
  std::string set;  // the folder's name, e.g. depots-time-simple-automatic
  int number = 0;
  fs::path domain;
  fs::path problem;
};

struct Outcome {
  bool solved = false;
  double first_s = NAN;      // time to its first valid plan
  double makespan = NAN;     // of its best valid plan
  std::string verdict;       // "plan", "no plan", "unsolvable", "invalid: ...", "error: ..."
  std::optional<bool> val;   // VAL's word on the best plan, where VAL is installed
  std::string disagreement;  // a plan VAL takes and mba validate does not
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string fill(const std::string& command, const Instance& i) {
  return replace_all(replace_all(command, "{domain}", shell_quoted(i.domain)), "{problem}",
                     shell_quoted(fs::absolute(i.problem)));
}

// The potassco/pddl-instances layout: <set>/domain.pddl with
// <set>/instances/instance-N.pddl, or <set>/domains/domain-N.pddl beside
// each instance.
std::vector<Instance> find_instances(const fs::path& root, const std::set<int>& numbers,
                                     const std::vector<std::string>& sets) {
  std::vector<Instance> out;
  const std::regex instance_name{R"(instance-(\d+)\.pddl)"};
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_directory() || entry.path().filename() != "instances") continue;
    const fs::path set_dir = entry.path().parent_path();
    const std::string set = set_dir.filename().string();
    if (!sets.empty() && std::ranges::none_of(sets, [&](const std::string& s) { return set.find(s) != set.npos; }))
      continue;
    for (const auto& file : fs::directory_iterator(entry.path())) {
      std::smatch m;
      const std::string name = file.path().filename().string();
      if (!std::regex_match(name, m, instance_name)) continue;
      const int n = std::stoi(m[1]);
      if (!numbers.empty() && !numbers.contains(n)) continue;
      fs::path domain = set_dir / "domain.pddl";
      if (!fs::exists(domain)) domain = set_dir / "domains" / fmt::format("domain-{}.pddl", n);
      if (fs::exists(domain)) out.push_back({set, n, domain, file.path()});
    }
  }
  std::ranges::sort(
      out, [](const Instance& a, const Instance& b) { return std::tie(a.set, a.number) < std::tie(b.set, b.number); });
  return out;
}

// When the first plan came: the planner's own word ("; 0.012 s: a plan"
// from mba plan, "; Time 0.09" before OPTIC's and POPF's), else the run's end.
double first_plan_time(const std::string& out, const std::string& err, double ran) {
  static const std::regex mba_line{R"(; ([0-9.]+) s: a plan)"};
  static const std::regex peer_time{R"(; Time ([0-9.]+))"};
  static const std::regex step_line{R"((^|\n)[ \t]*[0-9.]+[ \t]*:[ \t]*\()"};
  std::smatch m;
  if (std::regex_search(err, m, mba_line)) return std::stod(m[1]);
  const std::string before =
      std::regex_search(out, m, step_line) ? out.substr(0, static_cast<std::size_t>(m.position(0))) : out;
  double last = NAN;
  for (auto it = std::sregex_iterator(before.begin(), before.end(), peer_time); it != std::sregex_iterator(); ++it)
    last = std::stod((*it)[1]);
  return std::isnan(last) ? ran : last;
}

// PDDL's names are case-insensitive, and plans are written in lower case;
// VAL matches names as spelt (IPC 2004 airport's airplane_DAEWH). VAL reads
// lower-case copies of the files.
fs::path lower_case_copy(const fs::path& file, const fs::path& to) {
  std::string text = read_file(file);
  std::ranges::transform(text, text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::ofstream(to) << text;
  return to;
}

std::optional<bool> val_check(const std::string& val, const Instance& i, const pddl::Plan& plan, double separation,
                              const fs::path& dir) {
  if (val.empty()) return std::nullopt;
  const fs::path plan_file = dir / "best.plan";
  std::ofstream(plan_file) << pddl::write_plan(plan, 3);
  const std::string command = fmt::format(
      "{} -t {} {} {} {}", val, separation, shell_quoted(lower_case_copy(i.domain, dir / "val-domain.pddl")),
      shell_quoted(lower_case_copy(i.problem, dir / "val-problem.pddl")), shell_quoted(plan_file));
  (void)mba::planner::run_child_process(command, dir, dir / "val.out", dir / "val.err",
                                        Clock::now() + std::chrono::seconds(60), {});
  return read_file(dir / "val.out").find("Plan valid") != std::string::npos;
}

Outcome run(const Contender& c, const Instance& i, double limit, const std::string& val) {
  Outcome o;
  const fs::path dir = fs::temp_directory_path() / fmt::format("bench-ipc-{}-{}-{}", c.name, i.set, i.number);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long>((limit + c.grace) * 1000));
  const auto r = mba::planner::run_child_process(fill(c.command, i), dir, dir / "stdout", dir / "stderr", deadline, {});
  const std::string out = read_file(dir / "stdout");
  const std::string err = read_file(dir / "stderr");
  if (!r.started) {
    o.verdict = "error: " + r.error;
    return o;
  }
  std::optional<pddl::GroundTask> task;
  std::string unreadable;
  try {
    const pddl::Domain domain = pddl::load_domain(i.domain);
    task = pddl::ground(domain, pddl::load_problem(i.problem, domain));
  } catch (const std::exception& e) {
    unreadable = e.what();
  }
  try {
    if (!task) {
      // A domain MBA cannot read is the built-in planner's failure; a peer's
      // plans for it are VAL's to judge.
      const auto plans = pddl::parse_plans(pddl::plan_lines(out), c.name + " stdout");
      if (plans.empty() || plans.back().steps.empty() || val.empty()) {
        o.verdict = val.empty() && !plans.empty() ? "unchecked: mba cannot read the domain and VAL is absent"
                                                  : "error: " + unreadable;
      } else if (val_check(val, i, plans.back(), c.separation, dir).value_or(false)) {
        o.solved = true;
        o.val = true;
        o.makespan = plans.back().makespan();
        o.first_s = first_plan_time(out, err, r.seconds);
        o.verdict = "plan (VAL only: mba cannot read the domain)";
      } else {
        o.val = false;
        o.verdict = "invalid for VAL";
      }
      fs::remove_all(dir);
      return o;
    }
    std::optional<pddl::Plan> best;
    std::optional<pddl::Plan> refused;  // the last plan mba validate refused
    for (auto& plan : pddl::parse_plans(pddl::plan_lines(out), c.name + " stdout")) {
      if (plan.steps.empty()) continue;
      const auto check = pddl::validate(*task, plan, {.tolerance = c.separation});
      if (!check.valid) {
        if (o.verdict.empty()) o.verdict = "invalid: " + check.describe();
        refused = plan;
        continue;
      }
      if (!o.solved || check.makespan < o.makespan) {
        o.makespan = check.makespan;
        best = plan;
      }
      o.solved = true;
    }
    if (best) {
      o.verdict = "plan";
      o.first_s = first_plan_time(out, err, r.seconds);
      o.val = val_check(val, i, *best, c.separation, dir);
    } else if (refused && val_check(val, i, *refused, c.separation, dir).value_or(false)) {
      // VAL is the judge of the competitions: its word counts, and the
      // difference is reported.
      o.disagreement = o.verdict;
      o.solved = true;
      o.val = true;
      o.makespan = refused->makespan();
      o.first_s = first_plan_time(out, err, r.seconds);
      o.verdict = "plan (VAL only)";
    }
  } catch (const std::exception& e) {
    // MBA's reader refusing the domain counts against the built-in planner
    // only; a peer's output that does not read is the peer's.
    o.verdict = std::string{"error: "} + e.what();
  }
  if (!o.solved && o.verdict.empty()) {
    // mba plan says "; unsolvable: ..." only with a proof.
    o.verdict = out.find("; unsolvable") != std::string::npos                       ? "unsolvable"
                : r.timed_out || out.find("; no plan in time") != std::string::npos ? "no plan in time"
                                                                                    : "no plan";
  }
  fs::remove_all(dir);
  return o;
}

// One line of a results file per planner, instance and time limit.
nlohmann::json to_json(const std::string& planner, const Instance& i, double limit, const Outcome& o) {
  nlohmann::json j{{"planner", planner}, {"set", i.set},       {"instance", i.number},
                   {"limit", limit},     {"solved", o.solved}, {"verdict", o.verdict}};
  if (o.solved) {
    j["first_s"] = o.first_s;
    j["makespan"] = o.makespan;
  }
  if (o.val) j["val"] = *o.val;
  if (!o.disagreement.empty()) j["disagreement"] = o.disagreement;
  return j;
}

Outcome outcome_of(const nlohmann::json& j) {
  Outcome o;
  o.solved = j.at("solved").get<bool>();
  o.verdict = j.at("verdict").get<std::string>();
  if (o.solved) {
    o.first_s = j.at("first_s").get<double>();
    o.makespan = j.at("makespan").get<double>();
  }
  if (j.contains("val")) o.val = j["val"].get<bool>();
  o.disagreement = j.value("disagreement", "");
  return o;
}

using Key = std::tuple<std::string, std::string, int, double>;  // planner, set, instance, limit

// What an earlier run with this results file found; a line that does not
// read is named and the run stops, as a results file is the bench's own.
std::map<Key, Outcome> load_results(const fs::path& file) {
  std::map<Key, Outcome> out;
  std::ifstream in(file);
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line.empty()) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      out[{j.at("planner").get<std::string>(), j.at("set").get<std::string>(), j.at("instance").get<int>(),
           j.at("limit").get<double>()}] = outcome_of(j);
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("{}:{}: not a bench_ipc result: {}", file.string(), line_number, e.what()));
    }
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::ranges::sort(v);
  return v.size() % 2 == 1 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
}

// outcomes[set][instance][planner]
using Outcomes = std::map<std::string, std::map<int, std::map<std::string, Outcome>>>;

void print_table(const Outcomes& outcomes, const std::vector<Contender>& contenders, double limit,
                 std::size_t instance_count) {
  fmt::print("{} s per planner and instance; quality: best makespan found by any over this planner's, summed\n", limit);
  fmt::print("{:<52} {:>9}", "set", "instances");
  for (const Contender& c : contenders) fmt::print(" | {:>6} {:>9} {:>7}", c.name, "first[s]", "quality");
  fmt::print("\n");
  std::map<std::string, std::vector<double>> all_firsts;
  std::map<std::string, std::pair<int, double>> totals;
  for (const auto& [set, by_instance] : outcomes) {
    std::map<std::string, std::vector<double>> firsts;
    std::map<std::string, std::pair<int, double>> row;
    for (const auto& [n, by_planner] : by_instance) {
      double best = INFINITY;
      for (const auto& [name, o] : by_planner)
        if (o.solved) best = std::min(best, o.makespan);
      for (const auto& [name, o] : by_planner) {
        if (!o.solved) continue;
        row[name].first += 1;
        row[name].second += o.makespan > 0 ? best / o.makespan : 1.0;
        firsts[name].push_back(o.first_s);
        all_firsts[name].push_back(o.first_s);
      }
    }
    fmt::print("{:<52} {:>9}", set, by_instance.size());
    for (const Contender& c : contenders) {
      fmt::print(" | {:>6} {:>9.3f} {:>7.2f}", row[c.name].first, median(firsts[c.name]), row[c.name].second);
      totals[c.name].first += row[c.name].first;
      totals[c.name].second += row[c.name].second;
    }
    fmt::print("\n");
  }
  fmt::print("{:<52} {:>9}", "all", instance_count);
  for (const Contender& c : contenders)
    fmt::print(" | {:>6} {:>9.3f} {:>7.2f}", totals[c.name].first, median(all_firsts[c.name]), totals[c.name].second);
  fmt::print("\n");
}

// The table's medians are over each planner's own plans, which favours the
// planner that solves only the easy instances; a time to a first plan is
// compared fairly only where both planners found one.
void print_head_to_head(const Outcomes& outcomes, const std::vector<Contender>& contenders) {
  for (const Contender& peer : contenders) {
    if (peer.name == "mba") continue;
    std::vector<double> ours;
    std::vector<double> theirs;
    std::vector<std::string> only_theirs;  // where to look first for what mba lacks
    for (const auto& [set, by_instance] : outcomes)
      for (const auto& [n, by_planner] : by_instance) {
        const auto a = by_planner.find("mba");
        const auto b = by_planner.find(peer.name);
        if (a == by_planner.end() || b == by_planner.end() || !b->second.solved) continue;
        if (!a->second.solved) {
          only_theirs.push_back(fmt::format("{} {}", set, n));
          continue;
        }
        ours.push_back(a->second.first_s);
        theirs.push_back(b->second.first_s);
      }
    if (!ours.empty())
      fmt::print("on the {} instances mba and {} both solve, median first plan: mba {:.3f} s, {} {:.3f} s\n",
                 ours.size(), peer.name, median(ours), peer.name, median(theirs));
    if (!only_theirs.empty())
      fmt::print("{} solves {} that mba does not: {}\n", peer.name, only_theirs.size(), fmt::join(only_theirs, ", "));
  }
}

void print_warnings(const Outcomes& outcomes) {
  for (const auto& [set, by_instance] : outcomes)
    for (const auto& [n, by_planner] : by_instance)
      for (const auto& [name, o] : by_planner)
        if (!o.disagreement.empty())
          fmt::print("VAL takes {}'s plan for {} {}; mba validate: {}\n", name, set, n, o.disagreement);
  // Where mba said "unsolvable", another planner's valid plan proves it wrong.
  for (const auto& [set, by_instance] : outcomes)
    for (const auto& [n, by_planner] : by_instance) {
      const auto it = by_planner.find("mba");
      if (it == by_planner.end() || it->second.verdict != "unsolvable") continue;
      for (const auto& [name, o] : by_planner)
        if (o.solved) fmt::print("WRONG: mba said unsolvable for {} {}, {} found a plan\n", set, n, name);
    }
}

std::string from_env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The built-in planner on the IPC temporal sets, beside OPTIC and POPF, every plan validated",
               "bench_ipc"};
  std::string root = from_env("MBA_IPC_DIR");
  double limit = 60.0;
  std::string numbers_text = "1,2,3,5";
  std::vector<std::string> sets;
  std::string optic = from_env("MBA_OPTIC");
  std::string popf = from_env("MBA_POPF");
  std::string val = from_env("MBA_VAL");
  std::string mba = MBA_CLI;
  std::string mba_options = "--anytime";
  std::string results_file;
  std::vector<std::string> rerun;
  std::vector<std::string> only = {"mba", "optic", "popf"};
  int jobs = 1;
  app.add_option("DIR", root, "A folder in the layout of potassco/pddl-instances (default: $MBA_IPC_DIR)");
  app.add_option("--time-limit", limit, "Seconds per planner and instance")->capture_default_str();
  app.add_option("--instances", numbers_text, "Instance numbers, comma-separated; 'all' for every one")
      ->capture_default_str();
  app.add_option("--sets", sets, "Only the sets whose folder name contains one of these (comma-separated)")
      ->delimiter(',');
  app.add_option("--optic", optic, "OPTIC's binary, optic-clp (default: $MBA_OPTIC)");
  app.add_option("--popf", popf, "POPF's binary (default: $MBA_POPF)");
  app.add_option("--val", val, "VAL's Validate (default: $MBA_VAL)");
  app.add_option("--mba-options", mba_options, "Options for mba plan")->capture_default_str();
  app.add_option("--mba", mba, "The mba binary to run (default: the one built beside this bench)")
      ->capture_default_str();
  app.add_option("--results", results_file,
                 "A file of outcomes (JSON lines): each outcome is added as it comes, and those already in it are "
                 "taken from it instead of run again");
  app.add_option("--rerun", rerun,
                 "Planners whose outcomes in --results are run again (comma-separated: mba,optic,popf)")
      ->delimiter(',');
  app.add_option("--planners", only,
                 "The planners to run (comma-separated); the others' outcomes already in --results still count")
      ->delimiter(',')
      ->check(CLI::IsMember({"mba", "optic", "popf"}))
      ->capture_default_str();
  app.add_option("--jobs", jobs, "Runs at once, each a planner on an instance (each planner uses one core)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  if (root.empty()) {
    fmt::print(stderr,
               "bench_ipc: no benchmark folder (DIR or MBA_IPC_DIR): nothing run. The IPC sets stay outside the "
               "project: fetch potassco/pddl-instances (docs/PERFORMANCE.md).\n");
    return 0;
  }
  std::set<int> numbers;
  if (numbers_text != "all") {
    std::stringstream s{numbers_text};
    for (std::string n; std::getline(s, n, ',');) numbers.insert(std::stoi(n));
  }
  const std::vector<Instance> instances = find_instances(root, numbers, sets);
  if (instances.empty()) {
    fmt::print(stderr, "bench_ipc: no instance-N.pddl under {}\n", root);
    return 2;
  }
  std::vector<Contender> contenders{
      {"mba", fmt::format("{} plan {{domain}} {{problem}} --timeout {} {}", mba, limit, mba_options), 0.01, 5.0}};
  for (const auto& [name, binary, options] : {std::tuple{"optic", optic, ""}, std::tuple{"popf", popf, ""}}) {
    if (binary.empty() || !fs::exists(binary)) {
      fmt::print(stderr, "bench_ipc: {} is not installed (--{} or MBA_{}): not run{}\n", name, name,
                 name == std::string{"optic"} ? "OPTIC" : "POPF",
                 results_file.empty() ? "" : "; its outcomes in --results still count");
      contenders.push_back({name, "", 0.001});
      continue;
    }
    // Line-buffered, so that the plans an anytime run printed survive its
    // being stopped at the limit.
    contenders.push_back({name, fmt::format("stdbuf -oL {} {}{{domain}} {{problem}}", binary, options), 0.001});
  }
  if (val.empty() || !fs::exists(val)) {
    fmt::print(stderr,
               "bench_ipc: VAL is not installed (--val or MBA_VAL): plans are checked by mba's validator only\n");
    val.clear();
  }

  std::map<Key, Outcome> saved;
  if (!results_file.empty()) {
    try {
      saved = load_results(results_file);
    } catch (const std::exception& e) {
      fmt::print(stderr, "bench_ipc: {}\n", e.what());
      return 2;
    }
  }
  // A peer that is not installed is shown only where the file has its outcomes.
  std::erase_if(contenders, [&](const Contender& c) {
    return c.command.empty() &&
           std::ranges::none_of(saved, [&](const auto& kv) { return std::get<0>(kv.first) == c.name; });
  });
  std::ofstream results_out;
  if (!results_file.empty()) results_out.open(results_file, std::ios::app);

  // Instance 1 of every set, then instance 2 of every set, ...: a run
  // stopped half-way has covered every set alike.
  std::vector<std::pair<const Instance*, const Contender*>> runs;
  for (const Instance& i : instances)
    for (const Contender& c : contenders) {
      const bool recorded = saved.contains(Key{c.name, i.set, i.number, limit});
      if (recorded || (!c.command.empty() && std::ranges::find(only, c.name) != only.end())) runs.emplace_back(&i, &c);
    }
  std::ranges::stable_sort(runs, [](const auto& a, const auto& b) { return a.first->number < b.first->number; });

  Outcomes outcomes;
  std::mutex lock;  // outcomes, done, stderr and the results file
  std::size_t done = 0;
  std::atomic<std::size_t> next = 0;
  const auto work = [&] {
    for (std::size_t k = next++; k < runs.size(); k = next++) {
      const Instance& i = *runs[k].first;
      const Contender& c = *runs[k].second;
      const auto it = saved.find(Key{c.name, i.set, i.number, limit});
      const bool again = !c.command.empty() && (it == saved.end() || std::ranges::find(rerun, c.name) != rerun.end());
      Outcome o = again ? run(c, i, limit, val) : it->second;
      // VAL is the competitions' judge: a plan it refuses counts for no one,
      // whatever mba validate says (the refusal is printed).
      if (o.solved && o.val == false) {
        o.solved = false;
        o.verdict = "refused by VAL (mba validate took it)";
      }
      const std::scoped_lock hold{lock};
      ++done;
      fmt::print(stderr, "[{}/{}] {} {} {}: {}{}{}{}\n", done, runs.size(), i.set, i.number, c.name, o.verdict,
                 o.solved ? fmt::format(", first after {:.2f} s, makespan {:.3f}", o.first_s, o.makespan) : "",
                 o.val ? (*o.val ? ", VAL: valid" : ", VAL: INVALID") : "", again ? "" : " (from --results)");
      if (again && results_out.is_open()) results_out << to_json(c.name, i, limit, o).dump() << std::endl;
      outcomes[i.set][i.number][c.name] = o;
    }
  };
  std::vector<std::jthread> workers;
  for (int w = 1; w < jobs; ++w) workers.emplace_back(work);
  work();
  workers.clear();

  print_table(outcomes, contenders, limit, instances.size());
  print_head_to_head(outcomes, contenders);
  print_warnings(outcomes);
  return 0;
}
