// Application files: the paper's as it is built in, and every kind of
// mistake refused with the file, the line and what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>

#include "application/application_file.hpp"
#include "application/paper_application.hpp"
#include "io/file_error.hpp"

namespace mba::app {
namespace {

using ::testing::HasSubstr;

TEST(PaperApplication, DeclaresTheGuardAndTheDeliveryWithTheirRecipesAndPlanningModel) {
  const Application a = paper_application();
  EXPECT_EQ(a.name, "paper");
  ASSERT_EQ(a.types.size(), 2U);
  const TaskType* guard = a.find("Guard");
  ASSERT_NE(guard, nullptr);
  EXPECT_EQ(guard->info.letter, "G");
  std::vector<std::string> params;
  for (const auto& p : guard->info.params) params.push_back(p.name);
  EXPECT_THAT(params, ::testing::ElementsAre("area", "start", "duration", "request", "priority"));
  ASSERT_EQ(guard->recipe.size(), 1U);
  EXPECT_EQ(guard->recipe[0].stay.kind, StayRule::Kind::Period);
  ASSERT_TRUE(guard->planning);
  EXPECT_TRUE(guard->planning->combine_overlapping);
  EXPECT_EQ(guard->planning->priority, 10.0);

  const TaskType* deliver = a.find("Deliver-Message");
  ASSERT_NE(deliver, nullptr);
  params.clear();
  for (const auto& p : deliver->info.params) params.push_back(p.name);
  EXPECT_THAT(params, ::testing::ElementsAre("from", "to", "stage", "request", "priority"))
      << "a recipe of two stages gives the task a stage parameter";
  ASSERT_EQ(deliver->recipe.size(), 2U);
  EXPECT_EQ(deliver->recipe[1].name, "give");
  EXPECT_EQ(deliver->recipe[1].stay.seconds.evaluate([](std::string_view n) -> std::optional<double> {
    return n == "message_seconds" ? std::optional{5.0} : std::nullopt;
  }),
            5.0);

  ASSERT_TRUE(a.planning);
  EXPECT_EQ(a.planning->domain.name, "mba");
  EXPECT_EQ(a.constants.at("guard_early"), 10.0);
  const ActionMeaning* get = a.planning->meaning_of("get-message");
  ASSERT_NE(get, nullptr);
  EXPECT_EQ(get->role, ActionMeaning::Role::AtTask);
  EXPECT_EQ(get->until, "get");
  EXPECT_EQ(get->place, 2U);
  EXPECT_EQ(a.planning->meaning_of("goto")->role, ActionMeaning::Role::Move);
  EXPECT_TRUE(a.planning->meaning_of("guard")->hold);
}

TEST(PaperApplication, TheShippedFileIsTheOneBuiltIn) {
  const Application file = load_application(MBA_SOURCE_DIR "/applications/paper.yaml");
  const Application built_in = paper_application();
  EXPECT_EQ(file.types.size(), built_in.types.size());
  EXPECT_EQ(file.planning->domain.actions.size(), built_in.planning->domain.actions.size());
}

// The paper's file with one line replaced: the error names that line.
class BrokenApplication : public ::testing::Test {
 protected:
  std::string error_of(const std::string& from, const std::string& to) {
    std::string text{paper_application_text()};
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at == std::string::npos) return {};
    text.replace(at, from.size(), to);
    const std::filesystem::path file = std::filesystem::path{MBA_SOURCE_DIR} / "applications" / "broken.yaml";
    try {
      (void)load_application(file, text, [](const std::filesystem::path& p) {
        if (p.filename() == "domain.pddl") return std::string{paper_domain_text()};
        throw FileError(p, "cannot open the file");
      });
    } catch (const FileError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted: " << to;
    return {};
  }

  static int line_of(const std::string& what) {
    const std::string file = "broken.yaml:";
    const auto at = what.find(file);
    if (at == std::string::npos) return 0;
    int line = 0;
    for (std::size_t i = at + file.size(); i < what.size() && std::isdigit(static_cast<unsigned char>(what[i])) != 0;
         ++i)
      line = line * 10 + (what[i] - '0');
    return line;
  }
  static int line_in_paper(const std::string& text) {
    const std::string whole{paper_application_text()};
    const auto at = whole.find(text);
    return 1 + static_cast<int>(std::count(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  }
};

TEST_F(BrokenApplication, EachMistakeIsRefusedWithItsLineAndWhatWasExpected) {
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases{
      {"letter: G\n", "leter: G\n", "unknown key 'leter'"},
      {"{kind: waypoint, shown: true}", "{kind: place, shown: true}", "unknown kind 'place'"},
      {"{at: area, stay: period}", "{at: start, stay: period}", "'start' is not a waypoint parameter of Guard"},
      {"\"(guard-at {id} {area})\"", "\"(guard-near {id} {area})\"", "has no predicate 'guard-near'"},
      {"\"(guard-at {id} {area})\"", "\"(guard-at {id})\"", "'guard-at' takes 2 arguments in the domain, not 1"},
      {"\"(guard-at {id} {area})\"", "\"(guard-at {id} {place})\"", "unknown slot {place}"},
      {"\"{start} - {guard_early}\"", "\"{start} - {early}\"", "unknown number {early}"},
      {"\"{start} - {guard_early}\"", "\"{start} -\"", "expected a number"},
      {"    guard: {at: \"?p\", task: \"?g\", hold: true}\n", "",
       "the domain's action 'guard' has no meaning for the robot"},
      {"goto: {move: \"?to\"}", "goto: {move: \"?there\"}", "'?there' is not a parameter of goto"},
      {"until: get}", "until: fetch}", "Deliver-Message has no stage 'fetch'"},
      {"domain: ../domains/mba/domain.pddl", "domain: ../domains/mba/nowhere.pddl", "cannot open the file"},
      {"      - {at: area, stay: period}\n", "      - {at: area, stay: soon}\n", "expected a number"},
      {"    period: {start: start, duration: duration}\n", "", "Guard declares no period"},
      {"object: guard\n", "object: sentry\n", "has no type 'sentry'"},
      {"guard: {at: \"?p\", task: \"?g\", hold: true}", "guard: {at: \"?p\", hold: true}",
       "guard: 'hold' needs a task"},
      {"stay: \"{message_seconds}\"}\n      - {stage: give",
       "stay: \"{message_seconds}\", opens: to}\n      - {stage: give",
       "'to' is not a time parameter of Deliver-Message"},
      {"{at: area, stay: period}", "{at: area, stay: period, closes: start}",
       "closes: a stay through the period takes its times from the period"},
      {"distance: distance}", "distance: distance, dock: maybe}", "expected true or false"},
      {"goto: {move: \"?to\"}", "goto: {move: \"?to\", hold: true}", "goto: a move takes no 'hold'"},
      {"distance: distance}", "distance: distance, to_dock: to-dock}", "has no function 'to-dock' of one place"},
      {"distance: distance}", "distance: distance, to_dock: speed}", "has no function 'speed' of one place"},
      {"application: paper\n", "application: [paper]\n", "application: expected"},
      {"places: {type: waypoint, distance: distance}\n",
       "places: {type: waypoint, distance: distance}\n  measured_drain: drain_per_metre\n",
       "measured_drain: no constant 'drain_per_metre'"},
      {"      area: {kind: waypoint, shown: true}\n",
       "      area: {kind: waypoint, shown: true}\n      priority: {kind: number}\n",
       "params: 'priority' is the framework's own parameter of every task"},
      {"places: {type: waypoint, distance: distance}\n",
       "places: {type: waypoint, distance: distance}\n  spare_time: [{goal: [\"(idle {robot})\"], worth: \"{charge} - "
       "1\"}]\n",
       "unknown number {charge}"},
      {"places: {type: waypoint, distance: distance}\n",
       "places: {type: waypoint, distance: distance}\n  spare_time: [{goal: [\"(idle {robot})\"]}]\n",
       "spare_time: expected goal (a list of atoms) and worth"},
      {"places: {type: waypoint, distance: distance}\n",
       "places: {type: waypoint, distance: distance}\n  spare_time: [{goal: [\"(charged {robot})\"], worth: \"1\"}]\n",
       "has no predicate 'charged'"},
      {"places: {type: waypoint, distance: distance}\n",
       "places: {type: waypoint, distance: distance}\n  spare_time: {goal: [\"(idle {robot})\"], worth: \"1\"}\n",
       "spare_time: expected a list"},
      {"    guard: {at: \"?p\", task: \"?g\", hold: true}\n",
       "    guard: {at: \"?p\", task: \"?g\", hold: true}\narchitecture:\n  motivations: Survive\n",
       "architecture motivations: expected a list of names"},
      {"    guard: {at: \"?p\", task: \"?g\", hold: true}\n",
       "    guard: {at: \"?p\", task: \"?g\", hold: true}\narchitecture:\n  behaviours: [Avoid]\n",
       "unknown key 'behaviours', did you mean 'behaviors'?"},
      {"    guard: {at: \"?p\", task: \"?g\", hold: true}\n",
       "    guard: {at: \"?p\", task: \"?g\", hold: true}\narchitecture:\n  behaviors: [Avoid, Avoid]\n",
       "'Avoid' twice"},
  };
  for (const Case& c : cases) {
    const std::string what = error_of(c.from, c.to);
    EXPECT_THAT(what, HasSubstr(c.expected)) << c.to;
    EXPECT_THAT(what, HasSubstr("broken.yaml:")) << "names the file: " << what;
    EXPECT_GT(line_of(what), 0) << "names a line: " << what;
  }
  // The line is the mistake's own.
  EXPECT_EQ(line_of(error_of("letter: G\n", "leter: G\n")), line_in_paper("letter: G\n"));
  EXPECT_EQ(line_of(error_of("until: get}", "until: fetch}")), line_in_paper("until: get}"));
}

// The robot's parts as the application's data: each list with where the
// file gives it, for a run to check against its registries.
TEST(ApplicationArchitecture, IsReadWithWhereEachListIs) {
  std::string text{paper_application_text()};
  text += "architecture:\n  motivations: [Survive, Obey]\n  snow: {Wander: Spin}\n";
  const std::filesystem::path file = std::filesystem::path{MBA_SOURCE_DIR} / "applications" / "parts.yaml";
  const Application a =
      load_application(file, text, [](const std::filesystem::path&) { return std::string{paper_domain_text()}; });
  ASSERT_TRUE(a.architecture);
  ASSERT_TRUE(a.architecture->motivations);
  EXPECT_THAT(a.architecture->motivations->value, ::testing::ElementsAre("Survive", "Obey"));
  EXPECT_EQ(a.architecture->motivations->at.file, file);
  const auto lines = static_cast<int>(std::ranges::count(std::string{paper_application_text()}, '\n'));
  EXPECT_EQ(a.architecture->motivations->at.line, lines + 2);
  EXPECT_FALSE(a.architecture->behaviors) << "what it does not give is the paper's";
  ASSERT_TRUE(a.architecture->snow);
  EXPECT_EQ(a.architecture->snow->value.at(0), (std::pair<std::string, std::string>{"Wander", "Spin"}));
  EXPECT_FALSE(paper_application().architecture) << "the paper's file names no parts: it is the default";
}

TEST_F(BrokenApplication, ADomainThatDoesNotParseIsNamedWithItsOwnLine) {
  std::string text{paper_application_text()};
  const std::filesystem::path file = std::filesystem::path{MBA_SOURCE_DIR} / "applications" / "broken.yaml";
  try {
    (void)load_application(file, text, [](const std::filesystem::path&) { return std::string{"(define (domain"}; });
    FAIL() << "accepted a broken domain";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("broken.yaml:"));
    EXPECT_THAT(e.what(), HasSubstr("domain.pddl"));
  }
}

// The second application: an action of the robot's own (charging), the
// dock as a place, a stay within opening times.
TEST(ChallengeApplication, DeclaresChargingAsTheRobotsOwnActionAndTheDeskHours) {
  const Application app = load_application(std::filesystem::path{MBA_SOURCE_DIR} / "applications" / "challenge.yaml");
  ASSERT_TRUE(app.planning);
  EXPECT_TRUE(app.planning->dock_is_place);
  const ActionMeaning* charge = app.planning->meaning_of("charge");
  ASSERT_NE(charge, nullptr);
  EXPECT_EQ(charge->role, ActionMeaning::Role::Stay);
  EXPECT_TRUE(charge->hold);
  EXPECT_FALSE(charge->task);
  const TaskType* registration = app.find("Register");
  ASSERT_NE(registration, nullptr);
  ASSERT_EQ(registration->recipe.size(), 1U);
  EXPECT_EQ(registration->recipe.front().opens, "opens");
  EXPECT_EQ(registration->recipe.front().closes, "closes");
  EXPECT_DOUBLE_EQ(app.constants.at("reserve"), 0.3);
  EXPECT_EQ(app.planning->measured_drain, "drain_per_metre");
  ASSERT_EQ(app.planning->spare_time.size(), 1U) << "it charges in time it would wait";
  EXPECT_EQ(app.planning->spare_time[0].goal.at(0).text(), "(charged {robot})");
  for (const char* type : {"Give-Talk", "Guard", "Deliver-Message"}) EXPECT_NE(app.find(type), nullptr) << type;
}

TEST(ApplicationFile, AMissingFileIsNamed) { EXPECT_THROW((void)load_application("/nowhere/app.yaml"), FileError); }

}  // namespace
}  // namespace mba::app
