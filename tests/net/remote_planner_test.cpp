// The planner as a process of its own: RemotePlanner calls, PlannerServer
// answers, over DDS on the loopback configuration. Each test has a DDS
// domain of its own, 170-177 (outside tests/net/test_domains.hpp's
// 120-160, so that these tests never hear the others).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "net/fields.hpp"
#include "net/loopback_config.hpp"
#include "net/planner_server.hpp"
#include "net/planning_wire.hpp"
#include "net/reader.hpp"
#include "net/remote_planner.hpp"
#include "net/topics.hpp"
#include "net/writer.hpp"
#include "pddl/parser.hpp"
#include "planner/builtin_planner.hpp"
#include "spawned_process.hpp"

namespace mba::net {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using Clock = std::chrono::steady_clock;

namespace domain_id {
constexpr std::uint32_t server_thread = 170;
constexpr std::uint32_t no_server = 171;
constexpr std::uint32_t killed_process = 172;
constexpr std::uint32_t other_calls = 173;
constexpr std::uint32_t invalid_plan = 174;
constexpr std::uint32_t newer_call = 175;
constexpr std::uint32_t bad_engine = 176;
constexpr std::uint32_t request_fields = 177;
}  // namespace domain_id

const std::filesystem::path kExamples = std::filesystem::path{MBA_SOURCE_DIR} / "domains/mba/examples";

// The robot domain and a small problem (a delivery and a Guard), and the
// same with a Guard window too short for its Guard: no plan exists.
struct SmallProblem {
  pddl::Domain domain = pddl::load_domain(std::filesystem::path{MBA_SOURCE_DIR} / "domains/mba/domain.pddl");
  pddl::Problem problem = pddl::load_problem(kExamples / "small.pddl", domain);

  [[nodiscard]] planner::PlanRequest request(std::chrono::milliseconds limit) const {
    planner::PlanRequest r;
    r.domain = &domain;
    r.problem = &problem;
    r.time_limit = limit;
    r.anytime = false;
    return r;
  }
  [[nodiscard]] pddl::Problem unsolvable() const {
    std::string text = pddl::read_text_file(kExamples / "small.pddl");
    const std::string closes = "(at 200 (not (guard-open g1)))";
    text.replace(text.find(closes), closes.size(), "(at 120 (not (guard-open g1)))");
    return pddl::parse_problem(text, "unsolvable.pddl", domain);
  }
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A PlannerServer serving on a thread of the test, with what it logged.
class ServerThread {
 public:
  ServerThread(const Participant& p, planner::Planner& engine)
      : server_(p, engine), thread_([this](std::stop_token stop) {
          server_.serve(stop, [this](const ServedCall& c) {
            const std::lock_guard lock(mutex_);
            served_.push_back(c);
          });
        }) {}
  // What it logged, once it has logged `count` calls (it logs a call just
  // after answering it) or 20 s have passed.
  std::vector<ServedCall> served(std::size_t count) {
    const auto deadline = Clock::now() + 20s;
    for (;;) {
      {
        const std::lock_guard lock(mutex_);
        if (served_.size() >= count || Clock::now() >= deadline) return served_;
      }
      std::this_thread::sleep_for(5ms);
    }
  }

 private:
  PlannerServer server_;
  std::mutex mutex_;
  std::vector<ServedCall> served_;
  std::jthread thread_;  // last: stops before the server goes
};

TEST(RemotePlanner, AServerThreadAnswersWithAValidPlan) {
  const SmallProblem small;
  const Participant p{domain_id::server_thread, loopback_config()};  // one per domain: both sides share it
  planner::BuiltinPlanner engine;
  ServerThread server{p, engine};
  RemotePlanner remote{p};
  ASSERT_TRUE(remote.wait_for_planners(1, 20s));

  const planner::PlanResult r = remote.plan(small.request(10s), {});
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_TRUE(r.status == planner::PlanStatus::Solved || r.status == planner::PlanStatus::SolvedOptimal);
  planner::BuiltinPlanner direct;
  const planner::PlanResult here = direct.plan(small.request(10s), {});
  ASSERT_TRUE(here.has_plan());
  EXPECT_EQ(r.status, here.status);
  EXPECT_NEAR(r.makespan, here.makespan, 1e-5);
  EXPECT_EQ(r.plan->steps.size(), here.plan->steps.size());

  // The next call on the same planner, for a problem without a plan.
  const pddl::Problem none = small.unsolvable();
  planner::PlanRequest request = small.request(10s);
  request.problem = &none;
  const planner::PlanResult u = remote.plan(request, {});
  EXPECT_EQ(u.status, planner::PlanStatus::Unsolvable) << u.message;

  const auto served = server.served(2);
  ASSERT_EQ(served.size(), 2U);
  EXPECT_EQ(served[0].status, "plan");
  EXPECT_THAT(served[0].summary, HasSubstr("steps, makespan"));
  EXPECT_EQ(served[1].status, "unsolvable");
  EXPECT_NE(served[0].call_id, served[1].call_id);
}

TEST(RemotePlanner, WithoutAPlannerProcessTheCallFailsAtItsDeadline) {
  const SmallProblem small;
  const Participant p{domain_id::no_server, loopback_config()};
  RemotePlanner remote{p};
  const auto began = Clock::now();
  const planner::PlanResult r = remote.plan(small.request(500ms), {});
  const double took = seconds_since(began);
  EXPECT_EQ(r.status, planner::PlanStatus::Failed);
  EXPECT_FALSE(r.has_plan());
  EXPECT_EQ(r.message, "no planner answered within 0.5 s (no planner process on DDS domain 171)");
  EXPECT_GE(took, 0.5);
  EXPECT_LT(took, 2.5);
}

// A planner process of the test's own making: it answers each call it hears
// with what `answers` makes of the call's id, and repeats are answered again.
class FakeServer {
 public:
  using Answers = std::function<std::vector<PlanningAnswer>(const std::string& call_id)>;
  FakeServer(const Participant& p, Answers answers)
      : requests_(p, TopicNames{}, topics::planning_request),
        results_(p, TopicNames{}, topics::planning_result),
        thread_([this, answers = std::move(answers)](std::stop_token stop) {
          while (!stop.stop_requested()) {
            if (!requests_.wait(20ms)) continue;
            for (const auto& s : requests_.take())
              for (const auto& a : answers(std::string{text(s->call_id)})) (void)results_.write(to_message(a));
          }
        }) {}

 private:
  Reader<msgs::PlanningRequest> requests_;
  Writer<msgs::PlanningResult> results_;
  std::jthread thread_;
};

TEST(RemotePlanner, ResultsForOtherCallsAreIgnored) {
  const SmallProblem small;
  const Participant p{domain_id::other_calls, loopback_config()};
  FakeServer fake{p, [](const std::string& id) {
                    return std::vector<PlanningAnswer>{
                        {"someone-else:1", "plan", "0.000: (goto r p1 p2) [10.000]\n", 10.0, 0.0, "solved"},
                        {id + "0", "unsolvable", "", NAN, 0.0, "not this one either"},
                        {id, "error", "", NAN, 0.0, "out of memory"}};
                  }};
  RemotePlanner remote{p};
  ASSERT_TRUE(remote.wait_for_planners(1, 20s));
  const planner::PlanResult r = remote.plan(small.request(10s), {});
  EXPECT_EQ(r.status, planner::PlanStatus::Failed);
  EXPECT_EQ(r.message, "the planner process failed: out of memory");
}

TEST(RemotePlanner, AnInvalidPlanIsAFailure) {
  const SmallProblem small;
  const Participant p{domain_id::invalid_plan, loopback_config()};
  FakeServer fake{
      p, [](const std::string& id) {
        // p1 to p3 takes 30 s at 1 m/s, and the goals are not met.
        return std::vector<PlanningAnswer>{{id, "plan", "0.000: (goto r p1 p3) [1.000]\n", 1.0, 0.0, "solved"}};
      }};
  RemotePlanner remote{p};
  ASSERT_TRUE(remote.wait_for_planners(1, 20s));
  const planner::PlanResult r = remote.plan(small.request(10s), {});
  EXPECT_EQ(r.status, planner::PlanStatus::Failed);
  EXPECT_FALSE(r.has_plan());
  EXPECT_THAT(r.message, StartsWith("the planner process sent an invalid plan: invalid"));
}

// A planner whose first call runs until it is stopped; later ones are the
// built-in planner's.
class StuckFirstPlanner final : public planner::Planner {
 public:
  [[nodiscard]] std::string name() const override { return "stuck-first"; }
  planner::PlanResult plan(const planner::PlanRequest& request, std::stop_token stop) override {
    if (calls_++ == 0) {
      started_ = true;
      while (!stop.stop_requested()) std::this_thread::sleep_for(5ms);
      stopped_ = true;
      planner::PlanResult r;
      r.status = planner::PlanStatus::Cancelled;
      return r;
    }
    return builtin_.plan(request, stop);
  }
  std::atomic<bool> started_{false};
  std::atomic<bool> stopped_{false};

 private:
  int calls_ = 0;
  planner::BuiltinPlanner builtin_;
};

TEST(RemotePlanner, ANewerCallStopsTheOneRunningAndIsServed) {
  const SmallProblem small;
  const Participant p{domain_id::newer_call, loopback_config()};
  StuckFirstPlanner engine;
  ServerThread server{p, engine};
  RemotePlanner remote{p};
  ASSERT_TRUE(remote.wait_for_planners(1, 20s));

  std::stop_source cancel;
  auto first = std::async(std::launch::async, [&] { return remote.plan(small.request(20s), cancel.get_token()); });
  const auto deadline = Clock::now() + 20s;
  while (!engine.started_ && Clock::now() < deadline) std::this_thread::sleep_for(5ms);
  ASSERT_TRUE(engine.started_);
  const auto cancelled_at = Clock::now();
  cancel.request_stop();  // as the reactive engine does before its next call
  const planner::PlanResult r1 = first.get();
  EXPECT_EQ(r1.status, planner::PlanStatus::Cancelled);
  EXPECT_LT(seconds_since(cancelled_at), 1.0);

  const planner::PlanResult r2 = remote.plan(small.request(20s), {});
  ASSERT_TRUE(r2.has_plan()) << r2.message;
  EXPECT_TRUE(engine.stopped_);
  const auto served = server.served(2);
  ASSERT_EQ(served.size(), 2U);
  EXPECT_EQ(served[0].status, "superseded");
  EXPECT_EQ(served[1].status, "plan");
}

std::filesystem::path make_temp_dir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "mba-remote-planner-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) return {};
  return pattern;
}

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<std::string> serve_args(std::uint32_t domain, const std::vector<std::string>& more) {
  std::vector<std::string> args{MBA_CLI, "planner", "serve", "--loopback", "--domain", std::to_string(domain)};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// The paper's thesis at the planner's end: a planner process killed
// mid-call is a failure at the call's deadline, nothing worse, and the next
// planner process started is used at the next call.
TEST(RemotePlanner, APlannerProcessKilledMidCallFailsThenANewOneServes) {
  const SmallProblem small;
  const std::filesystem::path dir = make_temp_dir();
  ASSERT_FALSE(dir.empty());
  const std::filesystem::path marker = dir / "planner.pid";
  // An external planner that says it has started (its pid, and its working
  // directory, which the planner process killed cannot remove), then hangs.
  const std::string hang = "echo $$ \"$PWD\" > '" + marker.string() + "'; exec sleep 60 # {domain} {problem}";
  const Participant p{domain_id::killed_process, loopback_config()};
  RemotePlanner remote{p};

  pid_t hung = -1;
  std::filesystem::path left_behind;
  {
    test::SpawnedProcess first{serve_args(domain_id::killed_process, {"--engine", "external", "--command", hang}),
                               dir / "first.out"};
    ASSERT_TRUE(first.started());
    ASSERT_TRUE(remote.wait_for_planners(1, 20s)) << first.output();
    const auto began = Clock::now();
    auto call = std::async(std::launch::async, [&] { return remote.plan(small.request(3s), {}); });
    // Mid-call: the planner process has started its planner.
    while (Clock::now() < began + 3s) {
      const std::string said = read_all(marker);
      if (!said.empty() && said.back() == '\n') {
        const std::size_t space = said.find(' ');
        hung = std::stoi(said.substr(0, space));
        left_behind = said.substr(space + 1, said.size() - space - 2);
        break;
      }
      std::this_thread::sleep_for(10ms);
    }
    first.signal(SIGKILL);
    EXPECT_EQ(first.wait_exit(10s), 128 + SIGKILL);
    if (hung > 0) ::kill(hung, SIGKILL);  // the planner it ran, orphaned
    std::error_code ignored;
    if (left_behind.filename().string().starts_with("mba-plan-")) std::filesystem::remove_all(left_behind, ignored);
    ASSERT_GT(hung, 0) << "the planner process did not start its planner: " << first.output();
    const planner::PlanResult r = call.get();
    EXPECT_EQ(r.status, planner::PlanStatus::Failed);
    EXPECT_EQ(r.message, "no planner answered within 3 s");
    EXPECT_GE(seconds_since(began), 3.0);
    EXPECT_LT(seconds_since(began), 6.0);
  }

  // Another planner process, the built-in planner: the next call is its.
  test::SpawnedProcess second{serve_args(domain_id::killed_process, {}), dir / "second.out"};
  ASSERT_TRUE(second.started());
  const planner::PlanResult r = remote.plan(small.request(20s), {});
  ASSERT_TRUE(r.has_plan()) << r.message << "\n" << second.output();
  second.signal(SIGTERM);
  EXPECT_EQ(second.wait_exit(10s), 0) << second.output();
  EXPECT_THAT(second.output(), HasSubstr(": plan in ")) << second.output();

  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
}

TEST(PlannerServeCommand, AnUnknownEngineExitsTwo) {
  const std::filesystem::path dir = make_temp_dir();
  ASSERT_FALSE(dir.empty());
  test::SpawnedProcess serve{serve_args(domain_id::bad_engine, {"--engine", "sapa"}), dir / "out"};
  EXPECT_EQ(serve.wait_exit(20s), 2);
  EXPECT_THAT(serve.output(), HasSubstr("unknown planner 'sapa'"));
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
}

// Says no plan, and keeps what it was asked.
class RecordingPlanner final : public planner::Planner {
 public:
  [[nodiscard]] std::string name() const override { return "recording"; }
  planner::PlanResult plan(const planner::PlanRequest& request, std::stop_token) override {
    const std::lock_guard lock(mutex_);
    requests_.push_back({request.anytime, request.max_expansions});
    planner::PlanResult r;
    r.status = planner::PlanStatus::NoPlanInTime;
    return r;
  }
  [[nodiscard]] std::vector<std::pair<bool, std::size_t>> requests() const {
    const std::lock_guard lock(mutex_);
    return requests_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<bool, std::size_t>> requests_;
};

// A simulated run's planner asks for an expansion budget, not time, so that
// its plans are the same on any machine: the planner process must plan so.
TEST(RemotePlanner, TheCallSaysWhetherToImproveAndItsExpansionBudget) {
  const SmallProblem small;
  const Participant p{domain_id::request_fields, loopback_config()};
  RecordingPlanner engine;
  ServerThread server{p, engine};
  RemotePlanner remote{p};
  ASSERT_TRUE(remote.wait_for_planners(1, 20s));

  planner::PlanRequest first = small.request(5s);
  first.anytime = false;
  first.max_expansions = 0;
  planner::PlanRequest budgeted = small.request(5s);
  budgeted.anytime = true;
  budgeted.max_expansions = 12345;
  EXPECT_FALSE(remote.plan(first, {}).has_plan());
  EXPECT_FALSE(remote.plan(budgeted, {}).has_plan());
  ASSERT_EQ(server.served(2).size(), 2U);
  const auto asked = engine.requests();
  ASSERT_EQ(asked.size(), 2U);
  EXPECT_EQ(asked[0], std::make_pair(false, std::size_t{0}));
  EXPECT_EQ(asked[1], std::make_pair(true, std::size_t{12345}));
}

TEST(PlannerServeCommand, HelpNamesTheEnginesAndOptions) {
  const std::filesystem::path dir = make_temp_dir();
  ASSERT_FALSE(dir.empty());
  test::SpawnedProcess serve{{MBA_CLI, "planner", "serve", "--help"}, dir / "out"};
  EXPECT_EQ(serve.wait_exit(20s), 0);
  const std::string out = serve.output();
  for (const char* word : {"--engine", "--command", "--domain", "--loopback", "popf", "engine: remote"})
    EXPECT_THAT(out, HasSubstr(word));
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
}

TEST(PlanningWire, CallIdsReadBack) {
  const CallId id = parse_call_id(format_call_id({"host-12-ab:c", 42}));
  EXPECT_EQ(id.client, "host-12-ab:c");
  EXPECT_EQ(id.number, 42U);
  const CallId other = parse_call_id("call-1");
  EXPECT_EQ(other.client, "call-1");
  EXPECT_EQ(other.number, 0U);
  EXPECT_EQ(parse_call_id("x:0").number, 0U);
}

}  // namespace
}  // namespace mba::net
