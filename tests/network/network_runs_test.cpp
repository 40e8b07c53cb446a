// MBA's modules as processes on the network, as the paper ran them: the
// simulator alone as a robot (`mba sim --dds`), the decision layer driving
// it (`mba run --robot dds`), each started, watched and stopped by the test
// by its pid. Loopback only, each test on a DDS domain of its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "mba_process.hpp"
#include "net/fields.hpp"
#include "net/loopback_config.hpp"
#include "net/percept_conversions.hpp"
#include "net/reader.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"
#include "temp_dir.hpp"

namespace mba {
namespace {

using namespace std::chrono_literals;
using testing::MbaProcess;

// DDS domains of these tests (the net tests have 120-189).
constexpr int kTrial2Domain = 190;
constexpr int kDecisionKilledDomain = 191;
constexpr int kSimulatorKilledDomain = 192;
constexpr int kRequestsDomain = 193;
constexpr int kPlannerKilledDomain = 194;
constexpr int kThreeProcessesDomain = 195;
constexpr int kBroadcastDomain = 196;

const std::string kTrial2 = MBA_SOURCE_DIR "/scenarios/aaai/trial2.yaml";

// How fast the simulator runs: the decision layer must keep up with it.
#ifdef MBA_SIM_RATE
constexpr double kFast = MBA_SIM_RATE;
#else
constexpr double kFast = 20.0;
#endif

// The test's files; declared before its processes, it outlives them.
test::TempDir folder(const std::string& name) { return test::TempDir{"mba-network-" + name}; }

std::vector<std::string> net_args(int domain) { return {"--loopback", "--domain", std::to_string(domain)}; }

std::unique_ptr<MbaProcess> start_sim(const std::filesystem::path& dir, int domain, double rate,
                                      const std::string& log = "sim.log") {
  std::vector<std::string> args{"sim", kTrial2, "--dds", "--rate", std::to_string(rate)};
  for (auto& a : net_args(domain)) args.push_back(a);
  return std::make_unique<MbaProcess>(args, dir / log);
}

MbaProcess start_decision_layer(const std::filesystem::path& dir, int domain) {
  std::vector<std::string> args{"run", kTrial2, "--robot", "dds", "--out", (dir / "run").string()};
  for (auto& a : net_args(domain)) args.push_back(a);
  return MbaProcess{args, dir / "run.log"};
}

nlohmann::json task(const nlohmann::json& summary, const std::string& id) {
  for (const auto& t : summary["tasks"])
    if (t["id"] == id) return t;
  return {};
}

bool wait_for(const std::function<bool()>& condition, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(50ms);
  }
  return true;
}

TEST(NetworkRun, Trial2WithTheSimulatorInAProcessOfItsOwnEndsAsInOne) {
  const auto dir = folder("trial2");
  const auto sim = start_sim(dir, kTrial2Domain, kFast);
  MbaProcess run = start_decision_layer(dir, kTrial2Domain);
  ASSERT_TRUE(run.wait(std::chrono::seconds(static_cast<int>(60 + 900 / kFast)))) << run.output();
  EXPECT_EQ(run.exit_code(), 0) << run.output();
  sim->stop();
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["robot"], "network");
  // As in one process: the Guard on time, the delivery after it.
  RunOptions options;
  options.out = dir / "one-process";
  const auto alone = run_scenario(load_scenario(kTrial2), options).summary;
  for (const char* id : {"guard1", "msg1"}) {
    EXPECT_EQ(task(summary, id)["status"], task(alone, id)["status"]) << id;
    EXPECT_EQ(task(summary, id)["on_time"], task(alone, id)["on_time"]) << id;
  }
  EXPECT_EQ(task(summary, "guard1")["on_time"], true) << run.output();
  EXPECT_GT(task(summary, "msg1")["completed_at_s"].get<double>(),
            task(summary, "guard1")["completed_at_s"].get<double>());
}

// What a dashboard or `ros2 bag` hears of the decision layer: every DTW
// event in order, and a decision each cycle.
TEST(NetworkRun, TheDecisionLayerPublishesItsTaskEventsAndDecisions) {
  const auto dir = folder("broadcast");
  const net::Participant listener{kBroadcastDomain, net::loopback_config()};
  // Deep enough for the whole run: a reliable reader that keeps the last N
  // loses the oldest when more come between two takes.
  net::Reader<net::msgs::TaskEvent> events{listener, net::TopicNames{}, net::topics::task_events,
                                           net::with_depth(net::topics::task_events.qos, 100000)};
  net::Reader<net::msgs::Decision> decisions{listener, net::TopicNames{}, net::topics::decision,
                                             net::with_depth(net::topics::decision.qos, 100000)};
  // In lockstep: each scan waits for its command, so the run goes as fast
  // as the decision layer, under the sanitizers too.
  std::vector<std::string> sim_args{"sim", kTrial2, "--dds", "--lockstep", "--wait-for-driver", "60"};
  for (auto& a : net_args(kBroadcastDomain)) sim_args.push_back(a);
  MbaProcess sim{sim_args, dir / "sim.log"};
  MbaProcess run = start_decision_layer(dir, kBroadcastDomain);

  std::vector<std::uint64_t> seqs;
  bool guard_added = false;
  bool guard_succeeded = false;
  bool goto_active = false;
  bool guard_selected = false;
  std::size_t decision_count = 0;
  const auto take = [&] {
    for (const auto& e : events.take()) {
      seqs.push_back(e->seq);
      const std::string kind{net::text(e->kind)};
      const std::string type{net::text(e->type)};
      if (kind == "task_added" && type == "Guard") {
        guard_added = true;
        EXPECT_EQ(nlohmann::json::parse(net::text(e->params_json))["area"]["waypoint"], "p6");
        EXPECT_EQ(std::string{net::text(e->source)}, "Obey");
      }
      if (kind == "task_status" && type == "Guard" && net::text(e->status) == "succeeded") guard_succeeded = true;
    }
    for (const auto& d : decisions.take()) {
      ++decision_count;
      for (const auto& s : net::strings(d->selected)) guard_selected = guard_selected || s == "G(O/p6)";
      for (const auto& b : net::strings(d->activated)) goto_active = goto_active || b == "Goto";
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + 300s;
  while (run.running() && std::chrono::steady_clock::now() < deadline) {
    take();
    std::this_thread::sleep_for(10ms);
  }
  std::this_thread::sleep_for(200ms);
  take();
  ASSERT_FALSE(run.running()) << run.output();
  EXPECT_EQ(run.exit_code(), 0) << run.output();
  EXPECT_EQ(sim.stop(), 0) << sim.output();

  ASSERT_FALSE(seqs.empty());
  // 1, 2, 3 ...: none lost, none out of order.
  for (std::size_t i = 0; i < seqs.size(); ++i) ASSERT_EQ(seqs[i], i + 1) << "event " << i;
  const auto lines = [&] {
    std::ifstream log(dir / "run" / "events.jsonl");
    std::size_t n = 0;
    for (std::string line; std::getline(log, line);) n += line.find("\"seq\"") != std::string::npos ? 1 : 0;
    return n;
  }();
  EXPECT_EQ(seqs.size(), lines) << "every DTW event of the event log";
  EXPECT_TRUE(guard_added);
  EXPECT_TRUE(guard_succeeded);
  EXPECT_TRUE(guard_selected);
  EXPECT_TRUE(goto_active);
  // A decision every 0.1 s of the run (10:53 of trial 2).
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "run" / "summary.json"));
  EXPECT_NEAR(static_cast<double>(decision_count), summary["sim_time_s"].get<double>() * 10.0, 5.0);
  EXPECT_NE(sim.output().find("scan to cmd_vel: median"), std::string::npos) << sim.output();
}

// The robot's own view, as a ROS 2 tool would read it: odometry and /clock.
class RobotWatch {
 public:
  explicit RobotWatch(int domain)
      : participant_(static_cast<std::uint32_t>(domain), net::loopback_config()),
        odom_(participant_, net::TopicNames{}, net::topics::odom),
        clock_(participant_, net::TopicNames{}, net::topics::clock) {}

  // Takes what came: the robot's speed and time as last heard.
  void poll() {
    for (const auto& o : odom_.take()) {
      const auto r = net::from_ros_odometry(*o);
      odometry_.emplace_back(to_seconds(r.stamp), std::abs(r.velocity.linear) + std::abs(r.velocity.angular));
    }
    for (const auto& c : clock_.take()) now_ = to_seconds(net::from_ros_clock(*c));
  }
  [[nodiscard]] double now() const { return now_; }
  [[nodiscard]] double speed() const { return odometry_.empty() ? 0.0 : odometry_.back().second; }
  // When the robot came to rest for good after `since`: the first reading
  // from which every later one is still.
  [[nodiscard]] std::optional<double> still_from(double since) const {
    std::optional<double> from;
    for (const auto& [t, speed] : odometry_) {
      if (t < since) continue;
      if (speed > 0.02) {
        from.reset();
      } else if (!from) {
        from = t;
      }
    }
    return from;
  }

 private:
  net::Participant participant_;
  net::Reader<net::ros::Odometry> odom_;
  net::Reader<net::ros::Clock> clock_;
  std::vector<std::pair<double, double>> odometry_;
  double now_ = 0.0;
};

TEST(NetworkRun, TheRobotStopsWithinHalfASecondWhenTheDecisionLayerDies) {
  const auto dir = folder("decision_killed");
  RobotWatch robot(kDecisionKilledDomain);
  const auto sim = start_sim(dir, kDecisionKilledDomain, std::min(5.0, kFast));
  MbaProcess run = start_decision_layer(dir, kDecisionKilledDomain);
  // Killed while driving to the Guard (requested at 0:26).
  ASSERT_TRUE(wait_for(
      [&] {
        robot.poll();
        return robot.now() > 40.0 && robot.speed() > 0.2;
      },
      120s))
      << run.output();
  robot.poll();
  const double killed_at = robot.now();
  const double speed_at_kill = robot.speed();
  run.stop(SIGKILL);
  // 10 s of the robot's time, read as it comes (the reader keeps only the
  // last few readings).
  const auto until = std::chrono::steady_clock::now() + 2s;
  while (std::chrono::steady_clock::now() < until) {
    robot.poll();
    std::this_thread::sleep_for(10ms);
  }
  const auto still = robot.still_from(killed_at);
  ASSERT_TRUE(still.has_value()) << "the robot still moves";
  // The motors stopped half a second after the last command (sent at most a
  // decision cycle, 0.1 s, before the kill), then the base brakes at its
  // 0.8 m/s^2; give or take the odometry's period and the clock heard a
  // moment before the kill.
  const double braking = speed_at_kill / 0.8;
  EXPECT_LE(*still - killed_at, 0.5 + braking + 0.1 + 0.1 + 0.1) << "braking from " << speed_at_kill << " m/s";
  EXPECT_GE(*still - killed_at, 0.3) << "it stops for want of commands, not at once";
  EXPECT_NE(sim->output().find("no cmd_vel for 0.5 s: the robot stops"), std::string::npos) << sim->output();
}

TEST(NetworkRun, TheDecisionLayerStopsTheRobotWhileTheSimulatorIsGoneAndGoesOnWhenItIsBack) {
  const auto dir = folder("simulator_killed");
  auto sim = start_sim(dir, kSimulatorKilledDomain, std::min(5.0, kFast));
  MbaProcess run = start_decision_layer(dir, kSimulatorKilledDomain);
  const auto said = [&](const std::string& what) { return run.output().find(what) != std::string::npos; };
  ASSERT_TRUE(wait_for([&] { return said("G(O/p6)"); }, 120s)) << run.output();  // the Guard, at 0:26
  sim->stop(SIGKILL);
  ASSERT_TRUE(wait_for([&] { return said("robot silent"); }, 10s)) << run.output();
  EXPECT_TRUE(run.running()) << "the decision layer lives on";
  sim = start_sim(dir, kSimulatorKilledDomain, std::min(5.0, kFast), "sim2.log");
  const auto heard_again = [&] {
    const std::string out = run.output();
    const auto first = out.find("robot heard");
    return first != std::string::npos && out.find("robot heard", first + 1) != std::string::npos;
  };
  ASSERT_TRUE(wait_for(heard_again, 60s)) << run.output();
  std::this_thread::sleep_for(2s);  // the run goes on
  EXPECT_EQ(run.stop(SIGTERM), 0) << "a clean stop on SIGTERM";
  sim->stop();
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "run" / "summary.json"));
  EXPECT_GT(summary["sim_time_s"].get<double>(), 30.0);
  bool silent = false;
  bool back = false;
  std::ifstream events(dir / "run" / "events.jsonl");
  for (std::string line; std::getline(events, line);) {
    const auto e = nlohmann::json::parse(line);
    silent = silent || e["event"] == "robot_silent";
    back = back || (silent && e["event"] == "robot_heard");
  }
  EXPECT_TRUE(silent);
  EXPECT_TRUE(back);
}

// `mba request`, as a user sends one to a robot at work.
MbaProcess::Result request(const std::filesystem::path& dir, int domain, std::vector<std::string> args,
                           const std::string& log) {
  std::vector<std::string> all{"request", "--timeout", "20"};
  for (auto& a : net_args(domain)) all.push_back(a);
  all.insert(all.end(), args.begin(), args.end());
  MbaProcess p{all, dir / log};
  p.wait(60s);
  return {p.exit_code(), p.output()};
}

TEST(NetworkRun, RequestsSentWhileItRunsAreCheckedAndDone) {
  const auto dir = folder("requests");
  const auto sim = start_sim(dir, kRequestsDomain, kFast);
  MbaProcess run = start_decision_layer(dir, kRequestsDomain);
  ASSERT_TRUE(wait_for([&] { return run.output().find("A(S)") != std::string::npos; }, 60s)) << run.output();
  const auto guard =
      request(dir, kRequestsDomain,
              {"guard", "--area", "p7", "--start", "13:00", "--duration", "60", "--id", "netguard"}, "guard.log");
  EXPECT_EQ(guard.exit_code, 0) << guard.output;
  EXPECT_NE(guard.output.find("accepted: task"), std::string::npos) << guard.output;
  const auto deliver =
      request(dir, kRequestsDomain, {"deliver", "--from", "p2", "--to", "p5", "--id", "netmsg"}, "deliver.log");
  EXPECT_EQ(deliver.exit_code, 0) << deliver.output;
  const auto wrong = request(dir, kRequestsDomain, {"deliver", "--from", "p2", "--to", "p42"}, "wrong.log");
  EXPECT_EQ(wrong.exit_code, 1) << wrong.output;
  EXPECT_NE(wrong.output.find("unknown waypoint 'p42'"), std::string::npos) << wrong.output;
  ASSERT_TRUE(run.wait(std::chrono::seconds(static_cast<int>(60 + 1800 / kFast)))) << run.output();
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "run" / "summary.json"));
  EXPECT_EQ(task(summary, "netguard")["status"], "completed") << summary.dump(2);
  EXPECT_EQ(task(summary, "netguard")["on_time"], true);
  EXPECT_EQ(task(summary, "netmsg")["status"], "completed");
  EXPECT_EQ(task(summary, "guard1")["on_time"], true) << "the scripted requests still apply";
  EXPECT_EQ(summary["tasks"].size(), 4U) << "the refused request changed nothing";
}

// Trial 2 with its planner in a process of its own: the scenario as it is,
// but `engine: remote`.
std::filesystem::path remote_trial2(const std::filesystem::path& dir) {
  std::ifstream in(kTrial2);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  replace("../../maps/", MBA_SOURCE_DIR "/maps/");
  replace("planner: {enabled: true}", "planner: {enabled: true, engine: remote}");
  const auto file = dir / "trial2-remote.yaml";
  std::ofstream(file) << yaml;
  return file;
}

std::unique_ptr<MbaProcess> start_planner(const std::filesystem::path& dir, int domain, const std::string& log) {
  std::vector<std::string> args{"planner", "serve"};
  for (auto& a : net_args(domain)) args.push_back(a);
  return std::make_unique<MbaProcess>(args, dir / log);
}

TEST(NetworkRun, Trial2AsThreeProcessesEndsAsInOne) {
  const auto dir = folder("three_processes");
  const auto scenario = remote_trial2(dir);
  const auto planner = start_planner(dir, kThreeProcessesDomain, "planner.log");
  std::vector<std::string> sim_args{"sim", scenario.string(), "--dds", "--rate", std::to_string(kFast)};
  std::vector<std::string> run_args{"run", scenario.string(), "--robot", "dds", "--out", (dir / "run").string()};
  for (auto& a : net_args(kThreeProcessesDomain)) {
    sim_args.push_back(a);
    run_args.push_back(a);
  }
  MbaProcess sim{sim_args, dir / "sim.log"};
  MbaProcess run{run_args, dir / "run.log"};
  ASSERT_TRUE(run.wait(std::chrono::seconds(static_cast<int>(60 + 900 / kFast)))) << run.output();
  sim.stop();
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "run" / "summary.json"));
  EXPECT_EQ(task(summary, "guard1")["on_time"], true) << summary.dump(2);
  EXPECT_EQ(task(summary, "msg1")["status"], "completed");
  EXPECT_GT(task(summary, "msg1")["completed_at_s"].get<double>(),
            task(summary, "guard1")["completed_at_s"].get<double>());
  EXPECT_EQ(summary["planner"]["failures"], 0);
  EXPECT_NE(planner->output().find("plan in"), std::string::npos) << "the planner process planned";
}

// The paper's thesis: the planner is not a component everything relies on.
TEST(NetworkRun, Trial2GoesOnWhenThePlannerProcessDiesAndUsesItAgainWhenItIsBack) {
  const auto dir = folder("planner_killed");
  const auto scenario = remote_trial2(dir);
  auto planner = start_planner(dir, kPlannerKilledDomain, "planner1.log");
  std::vector<std::string> sim_args{"sim", scenario.string(), "--dds", "--rate", std::to_string(std::min(10.0, kFast))};
  std::vector<std::string> run_args{"run", scenario.string(), "--robot", "dds", "--out", (dir / "run").string()};
  for (auto& a : net_args(kPlannerKilledDomain)) {
    sim_args.push_back(a);
    run_args.push_back(a);
  }
  MbaProcess sim{sim_args, dir / "sim.log"};
  MbaProcess run{run_args, dir / "run.log"};
  // Killed just after its first plan (for the Guard, requested at 0:26).
  ASSERT_TRUE(wait_for([&] { return planner->output().find("plan in") != std::string::npos; }, 120s))
      << planner->output() << run.output();
  planner->stop(SIGKILL);
  // The delivery's request (2:30) finds no planner: a failure, Select Task drives.
  const auto failed = [&] {
    std::ifstream events(dir / "run" / "events.jsonl");
    for (std::string line; std::getline(events, line);)
      if (line.find("no planner answered") != std::string::npos) return true;
    return false;
  };
  ASSERT_TRUE(wait_for(failed, 120s)) << run.output();
  planner = start_planner(dir, kPlannerKilledDomain, "planner2.log");
  ASSERT_TRUE(run.wait(std::chrono::seconds(static_cast<int>(60 + 1800 / std::min(10.0, kFast))))) << run.output();
  EXPECT_EQ(run.exit_code(), 0) << run.output();
  sim.stop();
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "run" / "summary.json"));
  EXPECT_EQ(task(summary, "guard1")["status"], "completed") << summary.dump(2);
  EXPECT_EQ(task(summary, "msg1")["status"], "completed") << "every task is still done";
  EXPECT_GT(summary["planner"]["failures"].get<int>(), 0);
  EXPECT_NE(planner->output().find("plan in"), std::string::npos)
      << "the planner started again is used again: " << planner->output();
  planner->stop();
}

}  // namespace
}  // namespace mba
