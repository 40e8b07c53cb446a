#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/file_error.hpp"
#include "scenario/scenario_file.hpp"
#include "temp_dir.hpp"

namespace mba {
namespace {

const std::string kWaypoints = MBA_SOURCE_DIR "/maps/office.waypoints.yaml";

class ScenarioFiles : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& body) const {
    // Named after the test, so that a message names the file it came from.
    const auto path = folder / (std::string{::testing::UnitTest::GetInstance()->current_test_info()->name()} + ".yaml");
    std::ofstream(path) << "name: test\nwaypoints: " << kWaypoints << "\n" << body;
    return path;
  }
  test::TempDir folder{"mba-scenario-test"};  // one per test: ctest runs them in parallel processes
  std::string error_of(const std::string& body) const {
    try {
      (void)load_scenario(write(body));
    } catch (const FileError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(ScenarioFiles, ReadsEveryKey) {
  const ScenarioSpec s = load_scenario(write(R"(seed: 7
duration: "20:00"
end_when_idle: false
robot: {start: p4, yaw: 1.5, max_speed: 0.4, battery: 0.8, battery_wh: 50, driving_w: 24, standing_w: 0.3}
planner: {enabled: true, engine: builtin}
requests:
  - {at: "3:20", id: guard1, guard: {area: p6, start: "8:00", duration: 200}}
  - {at: 252, id: msg1, deliver: {from: p3, to: dock}}
  - {at: "10:00", planner: off}
  - {at: "12:00", cancel: msg1}
people:
  - {route: [p4, [20, 10.5], {at: p1, wait: 5}], speed: 0.7, start: "1:00", radius: 0.3, loop: true}
doors:
  - {segment: [22.25, 8.5, 23.25, 8.5], closed: [["0:00", "5:00"], ["7:00", "8:00"]]}
sensors: {localization: false, laser_noise: 0.02, laser_dropout: 0.01, odometry_noise: 0.05}
behaviors: {order: [Avoid, Goto, Wander], Goto: {max_speed: 0.3}}
motivations: {Survive: {abbreviation: Sur, low_battery: 0.3}}
)"));
  EXPECT_EQ(s.seed, 7U);
  EXPECT_EQ(s.duration, at_seconds(1200));
  EXPECT_FALSE(s.end_when_idle);
  EXPECT_EQ(s.start, "p4");
  EXPECT_DOUBLE_EQ(s.max_speed, 0.4);
  EXPECT_DOUBLE_EQ(s.battery_wh, 50.0);
  EXPECT_DOUBLE_EQ(s.driving_w, 24.0);
  EXPECT_DOUBLE_EQ(s.standing_w, 0.3);
  EXPECT_DOUBLE_EQ(s.charging_w, 60.0);  // the default
  EXPECT_EQ(planner_settings(s)["enabled"], true) << "planner: is the Plan motivation's settings";
  EXPECT_EQ(planner_settings(s)["engine"], "builtin");
  ASSERT_EQ(s.requests.size(), 3U);
  const auto& guard = std::get<TaskRequest>(s.requests[0].what);
  EXPECT_EQ(guard.type, "Guard");
  EXPECT_EQ(*guard.params.get<TimePoint>("start"), at_seconds(480));
  EXPECT_EQ(*guard.params.get<Duration>("duration"), seconds(200));
  EXPECT_EQ(s.requests[1].at, at_seconds(252));
  EXPECT_EQ(std::get<TaskRequest>(s.requests[1].what).params.get<WaypointRef>("to")->name, "dock");
  EXPECT_EQ(std::get<CancelRequest>(s.requests[2].what).id, "msg1");
  ASSERT_EQ(s.planner_switches.size(), 1U);
  EXPECT_FALSE(s.planner_switches[0].on);
  ASSERT_EQ(s.people.size(), 1U);
  EXPECT_EQ(s.people[0].route.size(), 3U);
  EXPECT_DOUBLE_EQ(s.people[0].route[2].wait_s, 5.0);
  ASSERT_EQ(s.doors.size(), 1U);
  EXPECT_TRUE(s.doors[0].initially_closed);
  EXPECT_EQ(s.doors[0].toggles.size(), 3U);
  EXPECT_FALSE(s.localization);
  EXPECT_EQ(s.behaviors["Goto"]["max_speed"], 0.3);
  EXPECT_EQ(s.motivations["Survive"]["abbreviation"], "Sur");
}

TEST_F(ScenarioFiles, RefusesEachKindOfBadFileWithItsLine) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"colour: red\n", ":3:1: scenario: unknown key 'colour'"},
      {"robot: {start: p42}\n", ":3:16: robot start: unknown waypoint 'p42'"},
      {"requests:\n  - {at: \"5:00\", guard: {area: p6, start: \"8:00\", duration: 200}}\n"
       "  - {at: \"4:00\", deliver: {from: p3, to: p8}}\n",
       ":5:10: at: requests must be in time order, but 04:00 comes after 05:00"},
      {"requests:\n  - {guard: {area: p6, start: \"8:00\", duration: 200}}\n", ":4:5: request: missing field 'at'"},
      {"requests:\n  - {at: \"4:xx\", deliver: {from: p3, to: p8}}\n",
       "at: expected a time, \"mm:ss\" or seconds, got '4:xx'"},
      {"requests:\n  - {at: 10, guard: {area: p6, start: \"8:00\"}}\n",
       "guard: expected area (a waypoint), start (a time) and duration"},
      {"requests:\n  - {at: 10, deliver: {from: p3, to: p99}}\n", "deliver to: unknown waypoint 'p99'"},
      {"requests:\n  - {at: 10, cancel: nothing}\n", "cancel: no earlier request has the id 'nothing'"},
      {"requests:\n  - {at: 10, id: a, deliver: {from: p3, to: p8}}\n  - {at: 11, id: a, deliver: {from: p3, to: "
       "p8}}\n",
       "id: 'a' is used twice"},
      {"requests:\n  - {at: 10, planner: maybe}\n", "planner: expected on or off, got 'maybe'"},
      {"requests:\n  - {at: 10}\n", "request: expected exactly one of type, guard, deliver, cancel or planner"},
      {"robot: {battery: 1.5}\n", "battery: expected a state of charge between 0 and 1"},
      {"robot: {driving_w: -1}\n", "driving_w: expected a power in watts, 0 or more"},
      {"robot: {charging_w: lots}\n", "charging_w: expected a power in watts, 0 or more"},
      {"doors:\n  - {segment: [1, 2, 3], closed: []}\n", "door: expected segment: [x1, y1, x2, y2]"},
      {"doors:\n  - {segment: [1, 2, 3, 4], closed: [[\"5:00\", \"4:00\"]]}\n", "closed: intervals must be in order"},
      {"people:\n  - {speed: 1}\n", "person: expected a route"},
      {"duration: forever\n", ":3:11: duration: expected a time"},
      {"architecture: {behaviors: [Avoid, Avoid]}\n", ":3:35: architecture behaviors: 'Avoid' twice"},
      {"architecture: {motivations: []}\n", ":3:29: architecture motivations: expected a list of names"},
      {"architecture: {wiring: x}\n", ":3:16: architecture: unknown key 'wiring'"},
      {"requests:\n  - {at: 10, deliver: {from: p3, to: p8, priority: high}}\n", "priority: expected a number"},
      {"behaviors:\n  Goto: {speed: 1}\n  Goto: {speed: 2}\n", ":5:3: key 'Goto' is given twice in this mapping"},
      // Numbers that would wrap when made microseconds, or are no number.
      {"duration: 1e308\n", ":3:11: duration: expected a time, \"mm:ss\" or seconds, got '1e308'"},
      {"requests:\n  - {at: 10, guard: {area: p6, start: 1e16, duration: 200}}\n",
       "guard start: expected a time, \"mm:ss\" or seconds, got '1e16'"},
      {"requests:\n  - {at: 10, guard: {area: p6, start: 100, duration: 1e308}}\n",
       "guard duration: expected a positive number of seconds up to 1e+09, got 1e308"},
      {"robot: {battery: .nan}\n", "battery: expected a state of charge between 0 and 1"},
      {"requests:\n  - {at: 10, id: \"a\\nb\", deliver: {from: p3, to: p8}}\n",
       "id: expected letters, digits, '-', '_' or '.' (up to 64); got 'a\nb'"},
      {"behaviors:\n  Goto: {path: &p [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}\n  Wander: {a: &q [*p, *p, *p, *p, *p, *p, *p, "
       "*p, *p, *p], b: &r [*q, *q, *q, *q, *q, *q, *q, *q, *q, *q], c: [*r, *r, *r, *r, *r, *r, *r, *r, *r, *r, "
       "*r]}\n",
       ":4:3: behaviors: more than 10000 values (aliases that stand for more than they show?)"},
  };
  for (const auto& [body, message] : cases) {
    const std::string error = error_of(body);
    EXPECT_NE(error.find(message), std::string::npos) << body << "\ngot: " << error;
    EXPECT_NE(error.find((folder / "RefusesEachKindOfBadFileWithItsLine.yaml:").string()), std::string::npos)
        << "names the file: " << error;
  }
}

TEST_F(ScenarioFiles, RefusesMissingNameOrWaypoints) {
  const auto path = folder / "bare.yaml";
  std::ofstream(path) << "seed: 1\n";
  EXPECT_THROW((void)load_scenario(path), FileError);
  std::ofstream(path) << "name: x\nwaypoints: nowhere.yaml\n";
  try {
    (void)load_scenario(path);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string{e.what()}.find(":2:12: waypoints: "), std::string::npos) << e.what();
  }
}

// runs/<name> is where a run goes: a name that is a path would write elsewhere.
TEST_F(ScenarioFiles, ANameIsOneWordNotAPath) {
  const auto path = folder / "named.yaml";
  for (const std::string name : {"../../x", "/tmp/x", "..", "a b", "x/y"}) {
    std::ofstream(path) << "name: \"" << name << "\"\nwaypoints: " << kWaypoints << "\n";
    try {
      (void)load_scenario(path);
      ADD_FAILURE() << "accepted the name " << name;
    } catch (const FileError& e) {
      EXPECT_NE(std::string{e.what()}.find(":1:7: name: expected letters, digits"), std::string::npos) << e.what();
    }
  }
  std::ofstream(path) << "name: trial-1.b_2\nwaypoints: " << kWaypoints << "\n";
  EXPECT_EQ(load_scenario(path).name, "trial-1.b_2");
}

TEST_F(ScenarioFiles, ARequestOfADeclaredTypeIsTheShorthandsEqual) {
  const ScenarioSpec s = load_scenario(write(R"(requests:
  - {at: "1:00", id: a, type: Guard, params: {area: p6, start: "8:00", duration: 200}, priority: 3}
  - {at: "1:00", id: b, guard: {area: p6, start: "8:00", duration: 200, priority: 3}}
  - {at: "2:00", id: c, type: Deliver-Message, params: {from: p3, to: p8}}
)"));
  ASSERT_EQ(s.requests.size(), 3U);
  const auto& typed = std::get<TaskRequest>(s.requests[0].what);
  const auto& shorthand = std::get<TaskRequest>(s.requests[1].what);
  EXPECT_EQ(typed.type, shorthand.type);
  EXPECT_EQ(typed.params, shorthand.params);
  EXPECT_EQ(typed.priority, shorthand.priority);
  EXPECT_EQ(std::get<TaskRequest>(s.requests[2].what).params.get<WaypointRef>("to")->name, "p8");
}

TEST_F(ScenarioFiles, ARequestOfADeclaredTypeIsCheckedAgainstItsDeclaration) {
  const std::string at = "requests:\n  - {at: \"1:00\", ";
  EXPECT_NE(error_of(at + "type: Patrol}\n")
                .find(":4:24: type: the application paper has no task type 'Patrol' (it "
                      "has: Guard, Deliver-Message)"),
            std::string::npos)
      << error_of(at + "type: Patrol}\n");
  EXPECT_NE(error_of(at + "type: Guard, params: {area: p6, start: 10}}\n").find("params: Guard needs 'duration'"),
            std::string::npos);
  EXPECT_NE(error_of(at + "type: Guard, params: {area: p6, start: 10, duration: 5, speed: 2}}\n")
                .find("params: Guard has no parameter 'speed'"),
            std::string::npos);
  EXPECT_NE(error_of(at + "type: Guard, params: {area: p66, start: 10, duration: 5}}\n")
                .find("Guard area: unknown waypoint 'p66'"),
            std::string::npos);
  EXPECT_NE(error_of(at + "type: Guard, params: {area: p6, start: soon, duration: 5}}\n")
                .find("Guard start: expected a time"),
            std::string::npos);
  EXPECT_NE(error_of(at + "type: Deliver-Message, params: {from: p1, to: p2, stage: give}}\n")
                .find("has no parameter 'stage'"),
            std::string::npos)
      << "the stage is the recipe's to keep";
  EXPECT_NE(error_of(at + "guard: {area: p6, start: 10, duration: 5}, params: {x: 1}}\n")
                .find("params: only a request with a type has them"),
            std::string::npos);
}

TEST_F(ScenarioFiles, ThePlannerTakesTheApplicationsConstantsAndPrioritiesByType) {
  const ScenarioSpec s =
      load_scenario(write("planner: {guard_early: 5, priorities: {Guard: 4, delivery: 2}, "
                          "constants: {message_seconds: 3}}\n"));
  EXPECT_EQ(planner_settings(s)["guard_early"], 5);
  EXPECT_EQ(planner_settings(s)["priorities"]["Guard"], 4);
  EXPECT_EQ(planner_settings(s)["constants"]["message_seconds"], 3);
}

TEST_F(ScenarioFiles, AnApplicationThatDoesNotReadIsNamedWithTheScenariosLine) {
  const std::string what = error_of("application: nowhere.yaml\n");
  EXPECT_NE(what.find(":3:14: application: "), std::string::npos) << what;
  EXPECT_NE(what.find("nowhere.yaml"), std::string::npos) << what;
}

// The parts and their wiring: the paper's unless the file says; what it
// leaves out of the behaviors it lists is the paper's.
TEST_F(ScenarioFiles, ReadsTheArchitectureAndKeepsThePapersForWhatItLeavesOut) {
  const ScenarioSpec paper = load_scenario(write(""));
  EXPECT_EQ(paper.architecture.motivations, paper_architecture().motivations);
  EXPECT_EQ(paper.architecture.order, (std::vector<std::string>{"Avoid", "Rest", "Goto", "Move", "Wander"}));
  const ScenarioSpec fewer = load_scenario(write("architecture:\n  behaviors: [Avoid, Goto, Wander]\n"));
  EXPECT_EQ(fewer.architecture.order, (std::vector<std::string>{"Avoid", "Goto", "Wander"}));
  EXPECT_EQ(fewer.architecture.snow.size(), 3U) << "Avoid, Goto and Wander keep their bindings";
  const ScenarioSpec old_style = load_scenario(write("behaviors:\n  order: [Avoid, Goto, Rest, Move, Wander]\n"));
  EXPECT_EQ(old_style.architecture.order, (std::vector<std::string>{"Avoid", "Goto", "Rest", "Move", "Wander"}));
  EXPECT_FALSE(old_style.behaviors.contains("order")) << "the order is the architecture's, not a behavior's";
  const ScenarioSpec own =
      load_scenario(write("architecture:\n  motivations: [Survive, Curious]\n  snow: {Wander: Spin, Avoid: Avoid}\n"));
  EXPECT_EQ(own.architecture.motivations, (std::vector<std::string>{"Survive", "Curious"}))
      << "names a registry may know only when the run starts";
  ASSERT_EQ(own.architecture.snow.size(), 2U);
  EXPECT_EQ(own.architecture.snow[0], (std::pair<std::string, std::string>{"Wander", "Spin"}));
}

}  // namespace
}  // namespace mba
