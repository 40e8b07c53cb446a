#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "paper_problems/robot_problem.hpp"
#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "peer_planners.hpp"
#include "planner/child_process.hpp"
#include "planner/external_planner.hpp"
#include "planner/planner_factory.hpp"
#include "planner/stop_joined_planner.hpp"
#include "temp_dir.hpp"

namespace mba::planner {
namespace {

using namespace mba::paper;

using namespace std::chrono_literals;
using ::testing::HasSubstr;

// Fake planners: shell commands that behave as broken (or working) planners do.
class ExternalPlannerTest : public ::testing::Test {
 protected:
  PlanResult run(const std::string& command, std::chrono::milliseconds limit = 3000ms) {
    ExternalPlanner planner({command, "fake"});
    return planner.plan(PlanRequest{&domain_, &problem_, limit, true}, std::stop_token{});
  }

  pddl::Domain domain_ = pddl::load_domain(std::string(MBA_SOURCE_DIR) + "/domains/mba/domain.pddl");
  pddl::Problem problem_ = make_robot_problem(domain_, RobotWorld{{"p1", "p2"}, {{0, 10}, {10, 0}}, 1.0, 2.0},
                                              RobotNow{"p1", 0.0}, {{DeliveryGoal{"m", "p1", "p2"}}, {}});
  std::stop_source run_stop_;  // a run's stop, for the registry's test
  // A correct plan for it: get at p1, go to p2, give.
  std::string good_ =
      "0.000: (get-message r m p1) [2.000]\n2.020: (goto r p1 p2) [10.000]\n"
      "12.040: (give-message r m p2) [2.000]\n";
};

TEST_F(ExternalPlannerTest, ReadsAPlanFromStdoutAmongOtherOutput) {
  const auto r =
      run("echo 'Initial heuristic = 3'; printf '; Plan found\\n" + good_ + "' ; echo done {domain} {problem}");
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_EQ(r.status, PlanStatus::Solved);
  EXPECT_NEAR(r.makespan, 14.04, 1e-9);
}

TEST_F(ExternalPlannerTest, ReadsPlanFilesAndKeepsTheBest) {
  // Two plans as an anytime planner writes them: {plan}.1 worse, {plan}.2 better.
  const std::string worse =
      "0.000: (goto r p1 p2) [10.000]\n10.020: (goto r p2 p1) [10.000]\n"
      "20.040: (get-message r m p1) [2.000]\n22.060: (goto r p1 p2) [10.000]\n"
      "32.080: (give-message r m p2) [2.000]\n";
  const auto r =
      run("test -f {domain} && printf '" + worse + "' > {plan}.1 && printf '" + good_ + "' > {plan}.2 # {problem}");
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_NEAR(r.makespan, 14.04, 1e-9);
  EXPECT_EQ(r.statistics.plans_found, 2U);
}

TEST_F(ExternalPlannerTest, ACrashIsACleanFailure) {
  const auto r = run("kill -SEGV $$ # {domain} {problem}");
  EXPECT_EQ(r.status, PlanStatus::Failed);
  EXPECT_THAT(r.message, HasSubstr("crashed (signal 11)"));
}

TEST_F(ExternalPlannerTest, AHangIsKilledAtTheDeadline) {
  const auto began = std::chrono::steady_clock::now();
  // The planner forks a helper that would outlive it; the group is killed.
  const auto r = run("sleep 30 & sleep 30 # {domain} {problem}", 300ms);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  EXPECT_EQ(r.status, PlanStatus::NoPlanInTime);
  EXPECT_THAT(r.message, HasSubstr("was stopped"));
  EXPECT_LT(seconds, 3.0);
}

TEST_F(ExternalPlannerTest, ATermIgnoringHangIsKilledToo) {
  const auto began = std::chrono::steady_clock::now();
  const auto r = run("trap '' TERM; sleep 30 # {domain} {problem}", 300ms);
  EXPECT_EQ(r.status, PlanStatus::NoPlanInTime);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(), 3.0);
}

TEST_F(ExternalPlannerTest, CancellationStopsTheProcess) {
  ExternalPlanner planner({"sleep 30 # {domain} {problem}", "fake"});
  std::stop_source stop;
  std::jthread canceller([&] {
    std::this_thread::sleep_for(100ms);
    stop.request_stop();
  });
  const auto r = planner.plan(PlanRequest{&domain_, &problem_, 10000ms, true}, stop.get_token());
  EXPECT_EQ(r.status, PlanStatus::Cancelled);
  EXPECT_LT(r.statistics.total_seconds, 3.0);
}

// A simulated run's calls have no stop of their own: the registry joins the
// run's stop (a signal) into every planner it makes, and the caller's own
// stop still works besides it.
TEST_F(ExternalPlannerTest, ARegistrysStopEndsTheCallsOfEveryPlannerItMakes) {
  // Not a local: GCC 12 under the sanitizers takes a local stop_source for
  // uninitialised (-Wmaybe-uninitialized in its own constructor).
  std::stop_source& run_stop = run_stop_;
  EngineRegistry engines;
  register_standard_engines(engines);
  engines.stop_all_with(run_stop.get_token());
  const auto planner = engines.make({"external", "sleep 30 # {domain} {problem}"});
  EXPECT_EQ(planner->name(), "external");
  {
    std::jthread signal([&] {
      std::this_thread::sleep_for(100ms);
      run_stop.request_stop();
    });
    const auto r = planner->plan(PlanRequest{&domain_, &problem_, 10000ms, true}, std::stop_token{});
    EXPECT_EQ(r.status, PlanStatus::Cancelled);
    EXPECT_LT(r.statistics.total_seconds, 3.0);
  }
  // Already requested: the next call ends at once.
  const auto again = planner->plan(PlanRequest{&domain_, &problem_, 10000ms, true}, std::stop_token{});
  EXPECT_EQ(again.status, PlanStatus::Cancelled);
  EXPECT_LT(again.statistics.total_seconds, 3.0);
}

TEST_F(ExternalPlannerTest, AJoinedPlannerStillStopsForItsCaller) {
  const std::stop_source never;
  StopJoinedPlanner planner(
      std::make_unique<ExternalPlanner>(ExternalPlannerConfig{"sleep 30 # {domain} {problem}", "fake"}),
      never.get_token());
  std::stop_source caller;
  std::jthread cancel([&] {
    std::this_thread::sleep_for(100ms);
    caller.request_stop();
  });
  const auto r = planner.plan(PlanRequest{&domain_, &problem_, 10000ms, true}, caller.get_token());
  EXPECT_EQ(r.status, PlanStatus::Cancelled);
  EXPECT_LT(r.statistics.total_seconds, 3.0);
}

// A planner that floods its plan file is stopped at the cap on what it may
// write, not when the disk is full, and its working folder goes with it.
TEST_F(ExternalPlannerTest, AFloodOfOutputIsStoppedAtTheCapAndItsFolderRemoved) {
  const test::TempDir here{"mba-flood-test"};
  const auto where = here.path() / "where";
  const auto r = run(
      "pwd > " + shell_quoted(where) + "; yes '0.000: (goto r p1 p2) [10.000]' > {plan} # {domain} {problem}", 20000ms);
  EXPECT_EQ(r.status, PlanStatus::Failed);
  EXPECT_THAT(r.message, HasSubstr("fake wrote 64 MiB or more to plan.txt: stopped there, no plan read"));
  EXPECT_LT(r.statistics.total_seconds, 15.0);
  std::ifstream in(where);
  std::string dir;
  std::getline(in, dir);
  ASSERT_FALSE(dir.empty());
  EXPECT_FALSE(std::filesystem::exists(dir)) << dir;
}

TEST_F(ExternalPlannerTest, GarbageIsACleanFailure) {
  const auto r = run("head -c 2000 /dev/urandom | tr -dc 'a-z()0-9:. \\n'; echo; echo '1.0: (((' # {domain} {problem}");
  EXPECT_EQ(r.status, PlanStatus::Failed);
  EXPECT_FALSE(r.has_plan());
  EXPECT_FALSE(r.message.empty());
}

TEST_F(ExternalPlannerTest, AWrongPlanIsRejectedByTheValidator) {
  // Gives the message before getting it.
  const auto r =
      run("echo '0.000: (goto r p1 p2) [10.000]'; echo '10.020: (give-message r m p2) [2.000]' # {domain} {problem}");
  EXPECT_EQ(r.status, PlanStatus::Failed);
  EXPECT_THAT(r.message, HasSubstr("invalid"));
  EXPECT_THAT(r.message, HasSubstr("(carrying r m) is false"));
}

TEST_F(ExternalPlannerTest, AMissingProgramIsNamed) {
  const auto r = run("/nonexistent/planner {domain} {problem}");
  EXPECT_EQ(r.status, PlanStatus::Failed);
  EXPECT_THAT(r.message, HasSubstr("command not found"));
}

// OPTIC and POPF leave 1 ms between dependent happenings, which VAL
// accepts with -t 0.001; a plain command is held to VAL's 0.01 s.
TEST_F(ExternalPlannerTest, PlansAreCheckedWithThePlannersOwnSeparation) {
  const std::string tight =
      "0.000: (get-message r m p1) [2.000]\n2.001: (goto r p1 p2) [10.000]\n"
      "12.002: (give-message r m p2) [2.000]\n";
  const std::string command = "printf '" + tight + "' # {domain} {problem}";
  ExternalPlanner plain({command, "plain"});
  const PlanResult refused = plain.plan(PlanRequest{&domain_, &problem_, 3000ms, true}, {});
  EXPECT_FALSE(refused.has_plan());
  EXPECT_THAT(refused.message, HasSubstr("closer than the tolerance 0.01 s"));

  ExternalPlanner optic_like({command, "optic-like", 0.001});
  const PlanResult accepted = optic_like.plan(PlanRequest{&domain_, &problem_, 3000ms, true}, {});
  ASSERT_TRUE(accepted.has_plan()) << accepted.message;
  EXPECT_DOUBLE_EQ(accepted.separation, 0.001);
  EXPECT_NEAR(accepted.makespan, 14.002, 1e-9);

  auto chosen = make_planner({"external", command, 0.001});
  EXPECT_TRUE(chosen->plan(PlanRequest{&domain_, &problem_, 3000ms, true}, {}).has_plan());
}

// OPTIC stops at a negative condition; the robot domain's Guard has one.
TEST_F(ExternalPlannerTest, APlannerWithoutNegativeConditionsGetsThemCompiledAway) {
  const test::TempDir dir{"mba-external-negation"};
  const std::filesystem::path seen = dir / "domain.pddl";
  const std::string command = "cp {domain} " + seen.string() + "; printf '" + good_ + "' # {problem}";
  ExternalPlannerConfig config{command, "positive", 0.01, false};
  ExternalPlanner planner(config);
  ASSERT_TRUE(planner.plan(PlanRequest{&domain_, &problem_, 3000ms, true}, {}).has_plan());
  std::ifstream in(seen);
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  EXPECT_THAT(text, HasSubstr("(not-guarded ?g)"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr(":negative-preconditions")));
}

// A file name with a quote or a space in it is one word for the shell.
TEST(ShellCommand, APathIsOneWordWhateverItHolds) {
  const test::TempDir dir{"mba shell 'quoted' test"};
  const auto out = dir / "it's here.txt";
  const std::string command = replace_all("printf '%s' {word} > {out}", "{word}", shell_quoted("a 'b' c"));
  const ProcessOutcome o = run_child_process(replace_all(command, "{out}", shell_quoted(out)), dir, dir / "stdout",
                                             dir / "stderr", std::chrono::steady_clock::now() + 5s, std::stop_token{});
  EXPECT_EQ(o.exit_code, 0);
  std::ifstream in(out);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "a 'b' c");
}

TEST(PlannerFactory, KnowsTheBuiltinTheExternalAndThePresets) {
  EXPECT_EQ(make_planner({"builtin", ""})->name(), "builtin");
  EXPECT_EQ(make_planner({"popf", ""})->name(), "popf");
  EXPECT_EQ(make_planner({"tfd", ""})->name(), "tfd");
  EXPECT_EQ(external_preset("lpg-td")->command, "lpg-td -o {domain} -f {problem} -out {plan} -n 3");
  EXPECT_DOUBLE_EQ(external_preset("optic")->separation, 0.001);
  EXPECT_DOUBLE_EQ(external_preset("popf")->separation, 0.001);
  EXPECT_DOUBLE_EQ(external_preset("lpg-td")->separation, 0.01);
  EXPECT_FALSE(external_preset("optic")->negative_conditions);
  EXPECT_FALSE(external_preset("popf")->negative_conditions);
  EXPECT_TRUE(external_preset("tfd")->negative_conditions);
  EXPECT_THROW(make_planner({"external", ""}), std::invalid_argument);
  EXPECT_THROW(make_planner({"external", "planner-without-placeholders"}), std::invalid_argument);
  try {
    make_planner({"sapa", ""});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("unknown planner 'sapa' (expected one of: builtin, external, popf, optic, lpg-td, tfd)"));
  }
}

// The real OPTIC and POPF, where installed, on the robot domain's small
// problem: a valid plan, checked with their separation of 1 ms.
class PeerPlannerTest : public ::testing::TestWithParam<test::PeerPlanner> {};

TEST_P(PeerPlannerTest, PlansTheRobotDomain) {
  const test::PeerPlanner peer = GetParam();
  const auto binary = test::find_peer(peer);
  if (!binary) GTEST_SKIP() << test::peer_missing(peer);
  const pddl::Domain domain = pddl::load_domain(std::string(MBA_SOURCE_DIR) + "/domains/mba/domain.pddl");
  const pddl::Problem problem =
      pddl::load_problem(std::string(MBA_SOURCE_DIR) + "/domains/mba/examples/small.pddl", domain);
  const auto planner = make_planner({peer.preset, test::peer_command(peer, *binary)});
  const PlanResult r = planner->plan(PlanRequest{&domain, &problem, 20000ms, true}, {});
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_DOUBLE_EQ(r.separation, 0.001);
  const auto check = pddl::validate(pddl::ground(domain, problem), *r.plan, {.tolerance = 0.001});
  EXPECT_TRUE(check.valid) << check.describe();
  // The Guard's window opens at 100 and it lasts 50 s.
  EXPECT_GE(r.makespan, 150.0);
}

INSTANTIATE_TEST_SUITE_P(Installed, PeerPlannerTest, ::testing::Values(test::kOptic, test::kPopf), test::PeerName{});

}  // namespace
}  // namespace mba::planner
