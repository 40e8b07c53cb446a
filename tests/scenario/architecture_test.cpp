// A robot composed from data: the scenario's `architecture:` names the
// parts, and a part of the test's own is one class and one registration,
// with nothing in src/ to edit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/behavior.hpp"
#include "core/motivation.hpp"
#include "io/file_error.hpp"
#include "run_helpers.hpp"

namespace mba {
namespace {

// The test's behavior: turns on the spot.
class Spin final : public Behavior {
 public:
  explicit Spin(Settings& s) : rate_(s.number("rate", 0.8, "rad/s it turns at")) {}
  BehaviorOutput compute(const Percepts&, TimePoint) override { return {MotorCommand{0.0, rate_}, {}, {}}; }

 private:
  double rate_;
};

// The test's motivation: asks for a Wander, always.
class Restless final : public Motivation {
 public:
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return seconds(1.0); }
  void start(MotivationContext& c) override { c.recommend(c.submit("Wander"), Recommendation::Recommend); }
  void tick(MotivationContext&) override {}
};

// The test's planner engine: answers every call with no plan.
class NeverPlanner final : public planner::Planner {
 public:
  std::string name() const override { return "never"; }
  planner::PlanResult plan(const planner::PlanRequest&, std::stop_token) override {
    planner::PlanResult r;
    r.message = "never plans";
    return r;
  }
};

class ComposedRun : public ::testing::Test {
 protected:
  // Runs the office scenario with `sections`, the test's parts registered.
  nlohmann::json run(const std::string& sections) {
    RunOptions options;
    options.add_parts = [](RunRegistries& r) {
      r.behaviors.add<Spin>("Spin", {}, "turns on the spot");
      r.motivations.add<Restless>("Restless", {"Rs"}, "asks for a Wander, always");
      r.engines.add("never", "a planner that never finds a plan",
                    [](const planner::PlannerChoice&) { return std::make_unique<NeverPlanner>(); });
    };
    return run_text(folder,
                    "name: composed\nwaypoints: " MBA_SOURCE_DIR
                    "/maps/office.waypoints.yaml\n"
                    "duration: 20\nsensors: {localization: false}\n" +
                        sections,
                    options);
  }
  std::string error_of(const std::string& sections) {
    return file_error_of([&] { return run(sections); });
  }
  test::TempDir folder{"mba-composed"};
};

TEST_F(ComposedRun, TheScenarioNamesItsPartsAndATestsOwnAreUsedAsTheStandardOnes) {
  const auto wandering =
      run("architecture:\n  motivations: [Survive, Restless]\n"
          "  behaviors: [Avoid, Wander]\n  order: [Avoid, Wander]\n"
          "  snow: {Avoid: Avoid, Wander: Wander}\n");
  EXPECT_GT(wandering["distance_m"].get<double>(), 2.0) << "Wander drives about";
  const auto spinning =
      run("architecture:\n  motivations: [Survive, Restless]\n"
          "  behaviors: [Avoid, Spin]\n  order: [Avoid, Spin]\n"
          "  snow: {Avoid: Avoid, Wander: Spin}\n"
          "behaviors:\n  Spin: {rate: 0.5}\n");
  EXPECT_LT(spinning["distance_m"].get<double>(), 0.05) << "the Wander task bound to Spin: the robot turns in place";
  const auto events = events_of(folder / "run");
  EXPECT_TRUE(std::ranges::any_of(events, [](const nlohmann::json& e) {
    return e["event"] == "task_added" && e.value("source", "") == "Restless";
  })) << "the test's motivation adds its task";
}

// The paper's application with `parts` as its architecture section.
std::string application_with(const std::string& parts) {
  std::ifstream in{MBA_SOURCE_DIR "/applications/paper.yaml"};
  std::string text{std::istreambuf_iterator<char>{in}, {}};
  const std::string relative = "domain: ../domains/mba/domain.pddl";
  text.replace(text.find(relative), relative.size(), "domain: " MBA_SOURCE_DIR "/domains/mba/domain.pddl");
  return text + parts;
}

TEST_F(ComposedRun, TheApplicationNamesTheRobotsPartsAndTheScenarioMayChangeThem) {
  std::ofstream{folder / "parts.yaml"} << application_with(
      "architecture:\n  motivations: [Survive, Restless]\n  behaviors: [Avoid, Wander, Spin]\n"
      "  order: [Avoid, Wander, Spin]\n");
  const auto wandering = run("application: parts.yaml\n");
  EXPECT_GT(wandering["distance_m"].get<double>(), 2.0) << "the application's Restless asks for a Wander";
  EXPECT_TRUE(std::ranges::any_of(events_of(folder / "run"), [](const nlohmann::json& e) {
    return e["event"] == "task_added" && e.value("source", "") == "Restless";
  }));
  const auto spinning = run("application: parts.yaml\narchitecture:\n  snow: {Avoid: Avoid, Wander: Spin}\n");
  EXPECT_LT(spinning["distance_m"].get<double>(), 0.05)
      << "the scenario binds Wander to Spin over the application's parts";
}

TEST_F(ComposedRun, APartTheApplicationNamesAndNoRegistryKnowsIsRefusedAtTheApplicationsLine) {
  std::ofstream{folder / "parts.yaml"} << application_with("architecture:\n  motivations: [Survive, Restles]\n");
  const std::string what = error_of("application: parts.yaml\n");
  EXPECT_THAT(what, ::testing::HasSubstr("parts.yaml:"));
  EXPECT_THAT(what, ::testing::HasSubstr("architecture.motivations: no motivation 'Restles', did you mean "
                                         "'Restless'?"));
  EXPECT_THAT(what, ::testing::Not(::testing::HasSubstr("scenario.yaml"))) << "the line is the application's";
}

TEST_F(ComposedRun, APlannerEngineOfTheTestsOwnIsNamedInThePlannerSection) {
  const auto summary =
      run("planner: {enabled: true, engine: never}\nrequests:\n"
          "  - {at: 0, id: m, deliver: {from: p3, to: p8}}\n");
  EXPECT_GT(summary["planner"]["calls"].get<int>(), 0);
  EXPECT_EQ(summary["planner"]["calls"], summary["planner"]["failures"]) << "every call of the test's engine fails";
}

TEST_F(ComposedRun, APartNoRegistryKnowsOrABindingToAnUnlistedBehaviorIsRefusedAtItsLine) {
  EXPECT_THAT(error_of("architecture:\n  behaviors: [Avoid, Spinn]\n"),
              ::testing::HasSubstr("scenario.yaml:6:14: architecture.behaviors: no behavior 'Spinn', did you mean "
                                   "'Spin'?"));
  EXPECT_THAT(error_of("architecture:\n  behaviors: [Avoid, Wander]\n  snow: {Goto: Goto}\n"),
              ::testing::HasSubstr("architecture.snow: no behavior of the architecture 'Goto'"));
  EXPECT_THAT(error_of("architecture:\n  motivations: [Survive]\nmotivations:\n  Plan: {speed: 0.3}\n"),
              ::testing::HasSubstr("motivations: unknown part 'Plan'"));
  EXPECT_THAT(error_of("architecture:\n  order: [Avoid]\nbehaviors:\n  order: [Avoid, Goto]\n"),
              ::testing::HasSubstr("behaviors order: given in architecture too"));
}

}  // namespace
}  // namespace mba
