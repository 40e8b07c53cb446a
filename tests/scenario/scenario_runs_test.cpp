// End-to-end runs of the shipped scenarios: the architecture driving the
// simulated robot, checked through the files a run writes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "io/file_error.hpp"
#include "run_helpers.hpp"

namespace mba {
namespace {

TEST(Trial1, BehavesAsThePaperSays) {
  const RunFiles r = run("aaai/trial1.yaml");
  // Wanders until the Guard request at 3:20.
  ASSERT_GE(r.trace.size(), 3U);
  EXPECT_EQ(r.trace[1], "00:00  A(S), E(E), L(E), W(E)");
  EXPECT_THAT(r.trace, ::testing::Contains(::testing::StartsWith("03:20  A(S), E(E), L(E), W(E), G(O/p6)")));
  // At 4:12 the delivery's first place, p3, is nearer than p6: it goes there first.
  EXPECT_THAT(r.trace, ::testing::Contains("04:12  A(S), E(E), L(E), G(O/p6), D(O/p3,p8), P(ST/p3)"));
  EXPECT_THAT(stays(r), ::testing::ElementsAre("p3", "p8", "p6"));
  // Both done, the Guard on time, nothing hit.
  EXPECT_EQ(task(r, "guard1")["status"], "completed");
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  EXPECT_TRUE(task(r, "msg1")["on_time"].is_null());
  EXPECT_EQ(r.summary["collisions"], 0);
  EXPECT_DOUBLE_EQ(task(r, "guard1")["completed_at_s"].get<double>(), 8 * 60 + 200.0);
  EXPECT_LT(r.summary["sim_time_s"].get<double>(), 30 * 60.0) << "ends once every request is done";
}

TEST(Trial1, TheSameSeedGivesByteIdenticalFiles) {
  const RunFiles a = run("aaai/trial1.yaml", "_a");
  const RunFiles b = run("aaai/trial1.yaml", "_b");
  EXPECT_EQ(read(a.dir / "trace.txt"), read(b.dir / "trace.txt"));
  EXPECT_EQ(read(a.dir / "events.jsonl"), read(b.dir / "events.jsonl"));
  EXPECT_FALSE(read(a.dir / "events.jsonl").empty());
}

// Each file is loaded once: the run takes the waypoints, the map and the
// application the scenario's reader loaded to check it. Gone from the disk
// once the scenario is read, they are not missed.
TEST(ScenarioRun, LoadsEachFileOnceAndRunsWithoutThemAfterTheScenarioIsRead) {
  const test::TempDir folder{"mba-loaded-once"};
  for (const char* f : {"office.yaml", "office.pgm", "office.waypoints.yaml"})
    std::filesystem::copy_file(kScenarios.parent_path() / "maps" / f, folder.path() / f);
  std::filesystem::copy_file(kScenarios.parent_path() / "applications" / "paper.yaml", folder.path() / "app.yaml");
  std::filesystem::create_directories(folder.path() / "domains" / "mba");
  std::filesystem::copy_file(kScenarios.parent_path() / "domains" / "mba" / "domain.pddl",
                             folder.path() / "domains" / "mba" / "domain.pddl");
  {
    std::ifstream in(folder.path() / "app.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string app = text.str();
    const auto at = app.find("../domains/mba/domain.pddl");
    ASSERT_NE(at, std::string::npos);
    app.replace(at, std::string{"../domains/mba/domain.pddl"}.size(), "domains/mba/domain.pddl");
    std::ofstream(folder.path() / "app.yaml") << app;
  }
  std::ofstream(folder.path() / "s.yaml")
      << "name: loaded-once\napplication: app.yaml\nwaypoints: office.waypoints.yaml\n"
         "duration: \"2:00\"\nrobot: {start: p1}\n"
         "requests:\n  - {at: \"0:01\", id: msg1, deliver: {from: p1, to: p2}}\n";
  const ScenarioSpec spec = load_scenario(folder.path() / "s.yaml");
  for (const char* f : {"office.yaml", "office.pgm", "office.waypoints.yaml", "app.yaml", "domains/mba/domain.pddl"})
    std::filesystem::remove(folder.path() / f);
  RunOptions options;
  options.out = folder.path() / "run";
  const nlohmann::json summary = run_scenario(spec, options).summary;
  EXPECT_GT(summary["distance_m"].get<double>(), 1.0);
}

TEST(Trial1, WritesTheSummaryFields) {
  const RunFiles r = run("aaai/trial1.yaml", "_summary");
  const auto s = nlohmann::json::parse(read(r.dir / "summary.json"));
  for (const char* key :
       {"scenario", "seed", "sim_time_s", "wall_time_s", "distance_m", "collisions", "planner", "tasks"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s["planner"]["enabled"], false);
  for (const char* key :
       {"id", "type", "params", "requested_at_s", "status", "started_at_s", "completed_at_s", "on_time"}) {
    EXPECT_TRUE(s["tasks"][0].contains(key)) << key;
  }
  EXPECT_EQ(s["tasks"][0]["requested_at_s"], 200.0);
  EXPECT_EQ(s["tasks"][0]["params"]["area"]["waypoint"], "p6");
}

TEST(Trials2And3, RunToTheEnd) {
  const RunFiles two = run("aaai/trial2.yaml");
  EXPECT_EQ(two.summary["planner"]["enabled"], true);
  EXPECT_EQ(task(two, "guard1")["status"], "completed");
  EXPECT_EQ(task(two, "msg1")["status"], "completed");
  const RunFiles three = run("aaai/trial3.yaml");
  EXPECT_EQ(three.trace.front(), "00:00  A(Sur)") << "the scenario renames Survive";
  for (const char* id : {"guard1", "msg1", "msg2", "guard2"}) EXPECT_EQ(task(three, id)["status"], "completed") << id;
  EXPECT_EQ(three.summary["planner"]["enabled"], true) << "switched on at 21:35";
  EXPECT_EQ(three.summary["collisions"], 0);
}

TEST(PeopleInTheWay, AvoidTakesOverAndTheMessageGetsThrough) {
  const RunFiles r = run("people_in_corridor.yaml");
  int avoid_exploited = 0;
  for (const auto& e : events_of(r.dir)) {
    if (e["event"] == "exploitation" && e["behavior"] == "Avoid" && e["exploited"] == true) ++avoid_exploited;
  }
  EXPECT_GT(avoid_exploited, 0);
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  EXPECT_EQ(r.summary["collisions"], 0);
}

TEST(ClosedDoor, TheDeliveryWaitsForTheDoor) {
  const RunFiles r = run("closed_door.yaml");
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  EXPECT_GT(task(r, "msg1")["completed_at_s"].get<double>(), 300.0) << "the door opens at 5:00";
  EXPECT_THAT(stays(r), ::testing::ElementsAre("p3", "p8"));
  EXPECT_EQ(r.summary["collisions"], 0);
}

TEST(LowBattery, ChargingPreemptsAndTheWorkResumes) {
  const RunFiles r = run("low_battery.yaml");
  const auto events = events_of(r.dir);
  double recharge_added = -1.0;
  double recharge_done = -1.0;
  for (const auto& e : events) {
    if (e.value("type", std::string{}) != "Recharge") continue;
    if (e["event"] == "task_added") recharge_added = e["t"];
    if (e["event"] == "task_status" && e["status"] == "succeeded") recharge_done = e["t"];
  }
  ASSERT_GT(recharge_added, 0.0);
  ASSERT_GT(recharge_done, recharge_added);
  EXPECT_THAT(r.trace, ::testing::Contains(::testing::HasSubstr("C(S), P(ST/dock)")));
  const auto visits = stays(r);
  ASSERT_FALSE(visits.empty());
  EXPECT_EQ(visits.front(), "dock") << "charging before anything else";
  EXPECT_EQ(task(r, "guard1")["status"], "completed");
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  EXPECT_GT(task(r, "msg1")["completed_at_s"].get<double>(), recharge_done);
  EXPECT_GT(r.summary["battery"].get<double>(), 0.25);
}

// The paper's application declared in a file and named by the scenario,
// its requests of declared types: the same run as the shorthand's with the
// built-in application.
TEST(Applications, TrialTwoWithTheApplicationFileAndTypedRequestsRunsAsWithTheShorthand) {
  const test::TempDir dir{"mba-typed-trial2"};
  std::string text = read(kScenarios / "aaai/trial2.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("waypoints: ../../maps/office.waypoints.yaml",
          "application: " MBA_SOURCE_DIR "/applications/paper.yaml\nwaypoints: " MBA_SOURCE_DIR
          "/maps/office.waypoints.yaml");
  replace("guard: {area: p6, start: \"4:19\", duration: 360}",
          "type: Guard, params: {area: p6, start: \"4:19\", duration: 360}");
  replace("deliver: {from: p3, to: p8}", "type: Deliver-Message, params: {from: p3, to: p8}");
  std::ofstream(dir / "trial2.yaml") << text;

  RunOptions options;
  options.out = dir / "run";
  std::vector<std::string> typed;
  options.on_row = [&](const std::string& row) { typed.push_back(row); };
  (void)run_scenario(load_scenario(dir / "trial2.yaml"), options);
  const RunFiles shorthand = run("aaai/trial2.yaml", "_shorthand");
  EXPECT_EQ(typed, shorthand.trace);
  EXPECT_EQ(read(dir / "run" / "trace.txt"), read(shorthand.dir / "trace.txt"));
}

}  // namespace
}  // namespace mba

namespace mba {
namespace {

// What a part refuses stops the run before it starts, at the file's line.
class PartSettingsOfAScenario : public ::testing::Test {
 protected:
  std::string error_of(const std::string& sections) {
    return file_error_of([&] {
      return run_text(
          folder, "name: parts\nwaypoints: " MBA_SOURCE_DIR "/maps/office.waypoints.yaml\nduration: 5\n" + sections);
    });
  }
  test::TempDir folder{"mba-part-settings"};
};

TEST_F(PartSettingsOfAScenario, AMisspeltSettingIsRefusedAtItsLineWithTheNearestName) {
  const std::string error = error_of("motivations:\n  Survive: {abbreviation: Sur, low_batery: 0.3}\n");
  EXPECT_THAT(error, ::testing::HasSubstr("scenario.yaml:5:32: motivations: Survive: unknown setting 'low_batery', "
                                          "did you mean 'low_battery'?"));
}

TEST_F(PartSettingsOfAScenario, AValueOfTheWrongKindAndAnUnknownPartAreRefusedAtTheirLines) {
  EXPECT_THAT(error_of("behaviors:\n  Goto:\n    max_speed: fast\n"),
              ::testing::HasSubstr("scenario.yaml:6:5: behaviors: Goto: setting 'max_speed': expected a number"));
  EXPECT_THAT(error_of("motivations:\n  Survve: {low_battery: 0.3}\n"),
              ::testing::HasSubstr("scenario.yaml:5:3: motivations: unknown part 'Survve', did you mean 'Survive'?"));
  EXPECT_THAT(error_of("behaviors:\n  order: [Avoid, Rest, Goto, Move, Wander]\n  Wander: 3\n"),
              ::testing::HasSubstr("scenario.yaml:6:3: behaviors: Wander: expected its settings as a map"));
}

TEST_F(PartSettingsOfAScenario, ThePlannerSectionIsPlansSettingsCheckedAsTheOthers) {
  EXPECT_THAT(error_of("planner: {enabled: true, colour: red}\n"),
              ::testing::HasSubstr("scenario.yaml:4:26: planner: Plan: unknown setting 'colour'"));
  EXPECT_THAT(error_of("planner: {enabled: true, sped: 0.3}\n"),
              ::testing::HasSubstr(":4:26: planner: Plan: unknown setting 'sped', did you mean 'speed'?"));
  EXPECT_THAT(error_of("planner: {enabled: true, engine: optik}\n"),
              ::testing::HasSubstr(":4:26: planner: Plan: unknown planner 'optik', did you mean 'optic'?"));
  EXPECT_THAT(error_of("planner: {enabled: true, engine: sapa}\n"),
              ::testing::HasSubstr(":4:26: planner: Plan: unknown planner 'sapa' (expected one of: builtin, "
                                   "external, popf, optic, lpg-td, tfd, remote)"));
  // Declared once, by Plan: the scenario reader takes the section as it is.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"planner: {enabled: true, engine: external}\n", ":4:26: planner: Plan: an external planner needs a command"},
      {"planner: {enabled: true, engine: external, command: \"popf\"}\n",
       ":4:26: planner: Plan: planner command 'popf' must contain {domain} and {problem}"},
      {"planner: {latency: soon}\n",
       ":4:11: planner: latency: expected seconds from 0 to 86400 or measured, got "
       "\"soon\""},
      {"planner: {latency: -5}\n", ":4:11: planner: latency: expected seconds from 0 to 86400 or measured, got -5"},
      {"planner: {engine: optic, separation: 0.1}\n",
       ":4:26: planner: Plan: setting 'separation': expected a number from 0.001 to 0.01"},
      {"planner: {priorities: {Patrol: 3}}\n",
       ":4:11: planner: priorities: the application paper has no task type "
       "'Patrol'"},
      {"planner: {priorities: {guard: high}}\n",
       ":4:11: planner: priorities: guard: expected a number (higher is kept first)"},
      {"planner: {constants: {nope: 1}}\n", ":4:11: planner: constants: the application paper has no constant 'nope'"},
      {"planner: {guard_early: soon}\n", ":4:11: planner: Plan: setting 'guard_early': expected a number"},
      {"architecture: {motivations: [Survive, Obey, Navigate]}\nplanner: {enabled: false}\n",
       ":5:10: planner: the architecture has no Plan motivation to take these settings"},
      {"motivations:\n  Plan: {speed: 0.3}\nplanner: {enabled: true, speed: 0.35}\n",
       ":6:26: planner: 'speed' given under motivations: Plan too; give it once"},
  };
  ASSERT_FALSE(cases.empty());
  for (const auto& [section, message] : cases) EXPECT_THAT(error_of(section), ::testing::HasSubstr(message)) << section;
}

// `planner:` is another name for `motivations: Plan:`: either switches it on.
TEST(PlannerSection, IsThePlanMotivationsSettingsUnderEitherName) {
  const test::TempDir folder{"mba-planner-section"};
  const std::string head = "name: either\nwaypoints: " MBA_SOURCE_DIR
                           "/maps/office.waypoints.yaml\nduration: 60\nsensors: {localization: false}\n"
                           "requests:\n  - {at: 0, id: m, deliver: {from: p3, to: p8}}\n";
  for (const std::string section : {"planner: {enabled: true}\n", "motivations:\n  Plan: {enabled: true}\n"}) {
    const auto summary = run_text(folder.path(), head + section);
    EXPECT_GT(summary["planner"]["calls"].get<int>(), 0) << section;
  }
  EXPECT_EQ(run_text(folder.path(), head)["planner"]["calls"], 0) << "off unless the file says";
}

TEST_F(PartSettingsOfAScenario, DeclaredSettingsAreTakenAndTheRunGoesOn) {
  EXPECT_EQ(error_of("motivations:\n  Survive: {low_battery: 0.3}\n  Plan: {speed: 0.35}\nbehaviors:\n"
                     "  Goto: {max_speed: 0.4}\n  Wander: {seed: 3}\n"),
            "no error");
}

}  // namespace
}  // namespace mba
