// bench_network: MBA with its modules as processes on the network, against
// the same run in one process. The simulator (here, in this process) is the
// robot; `mba run --robot dds` and `mba planner serve` are processes of their
// own, on a loopback DDS domain of this benchmark's. It measures the wall
// time from each scan the robot sends to the first cmd_vel it receives after
// it, the decision layer's own share of it, and the real-time factor, at a
// fixed rate and in lockstep (as fast as the decision layer follows).
// docs/PERFORMANCE.md has the figures.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "net/loopback_config.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"
#include "sim_node/sim_node.hpp"
#include "spawned_process.hpp"

namespace {

using mba::test::SpawnedProcess;

struct Figures {
  std::string mode;
  double real_time_factor = 0.0;
  mba::LatencyRecord across;  // scan sent to cmd_vel received, as the robot sees it
  long unanswered = 0;
  nlohmann::json run;  // the decision layer's summary.json
};

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in, nullptr, false);
}

std::string outcome(const nlohmann::json& summary) {
  if (!summary.contains("tasks")) return "no summary";
  int done = 0;
  int late = 0;
  for (const auto& t : summary["tasks"]) {
    done += t.value("status", "") == "completed" ? 1 : 0;
    late += t.contains("on_time") && t["on_time"] == false ? 1 : 0;
  }
  return fmt::format("{} of {} done, {} late", done, summary["tasks"].size(), late);
}

// One run with the decision layer and the planner in processes of their own.
Figures run_on_network(const std::filesystem::path& scenario, const mba::ScenarioSpec& spec, bool lockstep, double rate,
                       std::uint32_t domain, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  const std::vector<std::string> net{"--domain", std::to_string(domain), "--loopback"};
  std::vector<std::string> serve{MBA_CLI, "planner", "serve"};
  serve.insert(serve.end(), net.begin(), net.end());
  std::vector<std::string> run{MBA_CLI,    "run",    scenario.string(), "--robot", "dds",
                               "--engine", "remote", "--quiet",         "--out",   (out / "run").string()};
  run.insert(run.end(), net.begin(), net.end());
  SpawnedProcess planner{serve, out / "planner.log"};
  SpawnedProcess decision{run, out / "run.log"};
  if (!planner.started() || !decision.started()) throw std::runtime_error("cannot start " MBA_CLI);

  const mba::net::Participant participant{domain, mba::net::loopback_config()};
  mba::SimNodeOptions options;
  options.rate = rate;
  options.lockstep = lockstep;
  options.wait_for_driver = 30.0;
  std::stop_source stop;
  mba::SimNodeResult robot;
  std::jthread sim{[&] { robot = mba::run_sim_node(spec, participant, options, stop.get_token()); }};
  // The decision layer ends the run when its work is done (or at the
  // scenario's end); the robot goes on until told.
  const auto limit = std::chrono::milliseconds{static_cast<long>(1000 * (30 + mba::to_seconds(spec.duration) / rate))};
  const auto status = decision.wait_exit(limit);
  stop.request_stop();
  sim.join();
  (void)planner.stop();
  if (!status || *status != 0)
    throw std::runtime_error(fmt::format("the decision layer ended with {}: {}",
                                         status ? std::to_string(*status) : "a time-out", decision.output()));
  Figures f;
  f.mode = lockstep ? "network, lockstep" : fmt::format("network, {}x", rate);
  f.run = read_json(out / "run" / "summary.json");
  f.real_time_factor = robot.wall_time_s > 0 ? robot.sim_time_s / robot.wall_time_s : 0.0;
  f.across = robot.command_latency;
  f.unanswered = robot.unanswered_scans;
  return f;
}

Figures run_in_process(const mba::ScenarioSpec& spec, const std::filesystem::path& out) {
  mba::RunOptions options;
  options.out = out;
  Figures f;
  f.mode = "one process";
  f.run = mba::run_scenario(spec, options).summary;
  f.real_time_factor = f.run["sim_time_s"].get<double>() / f.run["wall_time_s"].get<double>();
  return f;
}

std::string ms(double v) { return fmt::format("{:.3f}", v); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Scan to cmd_vel latency and real-time factor with MBA's modules as processes on the network",
               "bench_network"};
  std::string scenario = std::string{MBA_SOURCE_DIR} + "/scenarios/aaai/trial2.yaml";
  double rate = 20.0;
  std::uint32_t domain = 230;
  std::string out = "bench-network";
  app.add_option("SCENARIO", scenario, "The scenario (default: the paper's trial 2)")->check(CLI::ExistingFile);
  app.add_option("--rate", rate, "The simulator's rate in the fixed-rate run (times real time)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--domain", domain, "The first of the two loopback DDS domains it uses")->capture_default_str();
  app.add_option("--out", out, "Where the runs' folders go")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    const mba::ScenarioSpec spec = mba::load_scenario(scenario);
    const std::filesystem::path dir{out};
    std::vector<Figures> rows;
    fmt::print(stderr, "bench_network: {} in one process\n", spec.name);
    rows.push_back(run_in_process(spec, dir / "one-process"));
    fmt::print(stderr, "bench_network: {} on the network at {}x (up to {:.0f} s)\n", spec.name, rate,
               mba::to_seconds(spec.duration) / rate);
    rows.push_back(run_on_network(scenario, spec, false, rate, domain, dir / "rate"));
    fmt::print(stderr, "bench_network: {} on the network in lockstep\n", spec.name);
    rows.push_back(run_on_network(scenario, spec, true, rate, domain + 1, dir / "lockstep"));

    fmt::print(
        "{}: wall times in ms; 'decision' is the decision layer's own share (percepts to motor command), "
        "'scan to cmd_vel' is the robot's view, across processes\n",
        spec.name);
    fmt::print("{:<20} {:>8} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>6}  {}\n", "mode", "speed", "decision", "p99",
               "max", "scan>cmd", "p99", "max", "unans", "outcome");
    for (const Figures& f : rows) {
      const nlohmann::json& r = f.run["reaction_ms"];
      const bool across = f.across.count() > 0;
      fmt::print("{:<20} {:>7.1f}x {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>6}  {}\n", f.mode, f.real_time_factor,
                 ms(r["median"].get<double>()), ms(r["p99"].get<double>()), ms(r["max"].get<double>()),
                 across ? ms(f.across.quantile(0.5)) : "-", across ? ms(f.across.quantile(0.99)) : "-",
                 across ? ms(f.across.max()) : "-", across ? std::to_string(f.unanswered) : "-", outcome(f.run));
    }
    const Figures& fixed = rows[1];
    fmt::print(
        "targets: scan to cmd_vel p99 under 2 ms at {}x: {:.3f} ms ({}); real time factor 20x or more: "
        "{:.1f}x at a fixed rate, {:.1f}x in lockstep ({})\n",
        rate, fixed.across.quantile(0.99), fixed.across.quantile(0.99) < 2.0 ? "met" : "missed", fixed.real_time_factor,
        rows[2].real_time_factor,
        std::max(fixed.real_time_factor, rows[2].real_time_factor) >= 20.0 ? "met" : "missed");
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_network: {}\n", e.what());
    return 1;
  }
  return 0;
}
