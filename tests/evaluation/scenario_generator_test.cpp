#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "evaluation/challenge_day_generator.hpp"
#include "evaluation/eval_case.hpp"
#include "evaluation/guard_oracle.hpp"
#include "evaluation/scenario_generator.hpp"
#include "evaluation/seeded_random.hpp"
#include "scenario/scenario_file.hpp"
#include "temp_dir.hpp"

namespace mba::evaluation {
namespace {

const std::filesystem::path kMaps = MBA_SOURCE_DIR "/maps";

// The two maps' places and distances, built once for each test.
class ScenarioGenerator : public ::testing::Test {
 protected:
  const PlaceDistances& office() const { return office_; }
  const PlaceDistances& lab() const { return lab_; }

 private:
  PlaceDistances office_{kMaps / "office.waypoints.yaml"};
  PlaceDistances lab_{kMaps / "lab.waypoints.yaml"};
};

std::string bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(SeededRandom, DrawsDependOnlyOnTheSeed) {
  // mt19937_64's sequence is fixed by the standard, and the rules that turn
  // it into numbers are ours: these are the same on every machine.
  SeededRandom r{42};
  std::vector<std::int64_t> dice;
  for (int i = 0; i < 8; ++i) dice.push_back(r.integer(1, 6));
  SeededRandom again{42};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(again.integer(1, 6), dice[static_cast<std::size_t>(i)]);
  SeededRandom other{43};
  std::vector<std::int64_t> other_dice;
  for (int i = 0; i < 8; ++i) other_dice.push_back(other.integer(1, 6));
  EXPECT_NE(dice, other_dice);
}

TEST(SeededRandom, StaysInItsBoundsAndReachesThem) {
  SeededRandom r{7};
  std::set<std::int64_t> seen;
  for (int i = 0; i < 2000; ++i) {
    const auto v = r.integer(-2, 3);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 3);
    seen.insert(v);
    const double x = r.real(1.5, 2.5);
    ASSERT_GE(x, 1.5);
    ASSERT_LT(x, 2.5);
    ASSERT_LT(r.index(3), 3U);
  }
  EXPECT_EQ(seen.size(), 6U);
  EXPECT_EQ(r.integer(5, 5), 5);
}

TEST_F(ScenarioGenerator, TheSameSeedGivesTheSameBytes) {
  const test::TempDir dir{"mba-generator-same"};
  for (const PlaceDistances* map : {&office(), &lab()}) {
    const auto first = bytes(write_scenario(generate_scenario(*map, {.seed = 17}), *map, dir));
    const auto second = bytes(write_scenario(generate_scenario(*map, {.seed = 17}), *map, dir));
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(first, second);
    EXPECT_NE(scenario_yaml(generate_scenario(*map, {.seed = 17}), "w.yaml"),
              scenario_yaml(generate_scenario(*map, {.seed = 18}), "w.yaml"));
  }
}

TEST_F(ScenarioGenerator, NamesTheMapRelativeToTheFileInTheSameTree) {
  const test::TempDir dir{"mba-generator-ref"};
  const auto file = write_scenario(generate_scenario(lab(), {.seed = 3}), lab(), dir);
  const ScenarioSpec spec = load_scenario(file);
  EXPECT_EQ(std::filesystem::weakly_canonical(spec.waypoints),
            std::filesystem::weakly_canonical(kMaps / "lab.waypoints.yaml"));
  EXPECT_EQ(spec.name, "eval-0003");
}

// Every generated scenario is a valid scenario file and keeps the rules of
// docs/EVALUATION.md; over 40 seeds each kind of Guard shows up.
// The oracle bounds the Guards of days of Guards and deliveries; a
// Challenge day (a talk, a desk) is judged against planner off alone.
TEST_F(ScenarioGenerator, TheOracleAppliesToGuardsAndDeliveriesAndNotToChallengeDays) {
  const test::TempDir dir{"mba-generator-oracle"};
  const GeneratedScenario g = generate_scenario(office(), {.seed = 3});
  const EvalCase guards = make_case("g", load_scenario(write_scenario(g, office(), dir)), 3, office());
  EXPECT_TRUE(guards.oracle_applies);
  EXPECT_GE(guards.oracle_guards, 1);
  const PlaceDistances conference{kMaps / "conference.waypoints.yaml"};
  const ScenarioSpec day =
      load_scenario(write_challenge_day(conference, {3, MBA_SOURCE_DIR "/applications/challenge.yaml"}, dir));
  EXPECT_FALSE(make_case("c", day, 3, conference).oracle_applies);
}

TEST_F(ScenarioGenerator, ScenariosAreValidOnBothMaps) {
  const test::TempDir dir{"mba-generator-valid"};
  std::map<GuardRelation, int> relations;
  int late = 0;
  int clashing = 0;
  int all_keepable = 0;
  for (const PlaceDistances* map : {&office(), &lab()}) {
    // The lead a Guard's request must give: crossing the map at 0.8 x 0.5 m/s, and 30 s.
    const double lead = map->diameter() / (0.8 * 0.5) + 30.0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      SCOPED_TRACE(::testing::Message() << map->file() << " seed " << seed);
      const GeneratedScenario g = generate_scenario(*map, {.seed = seed});
      const ScenarioSpec spec = load_scenario(write_scenario(g, *map, dir));
      ASSERT_EQ(spec.requests.size(), g.requests.size());
      EXPECT_EQ(spec.seed, seed);
      EXPECT_NE(map->places().find(spec.start), nullptr);
      EXPECT_DOUBLE_EQ(spec.max_speed, 0.5);
      const OracleTasks tasks = oracle_tasks(spec.requests);
      EXPECT_GE(tasks.guards.size(), 1U);
      EXPECT_LE(tasks.guards.size(), 4U);
      EXPECT_GE(tasks.deliveries.size(), 2U);
      EXPECT_LE(tasks.deliveries.size(), 8U);
      double last_end = 0.0;
      for (const auto& r : spec.requests) {
        EXPECT_GE(to_seconds(r.at), 0.0);
        EXPECT_LE(to_seconds(r.at), 600.0) << r.id;
      }
      for (const auto& guard : tasks.guards) {
        EXPECT_GE(guard.start_s - guard.requested_s, lead) << guard.id;
        EXPECT_GE(guard.duration_s, 60.0);
        EXPECT_LE(guard.duration_s, 300.0);
        last_end = std::max(last_end, guard.end_s());
      }
      for (const auto& d : tasks.deliveries) EXPECT_NE(d.from, d.to);
      const TravelMetres metres = [map](const std::string& a, const std::string& b) { return map->metres(a, b); };
      const int keepable = guards_upper_bound(tasks.guards, metres, 0.5).keepable;
      EXPECT_EQ(keepable, g.keepable_guards);
      EXPECT_GE(keepable, 1);  // every Guard can be reached: one at least can be kept
      EXPECT_GT(to_seconds(spec.duration), last_end);
      EXPECT_GT(to_seconds(spec.duration), deliveries_lower_bound_s(tasks.deliveries, metres, 0.5));
      EXPECT_LE(to_seconds(spec.duration), 3600.0);
      for (const auto& about : g.guards) {
        ++relations[about.relation];
        late += about.late ? 1 : 0;
      }
      clashing += keepable < static_cast<int>(tasks.guards.size()) ? 1 : 0;
      all_keepable += tasks.guards.size() >= 2 && keepable == static_cast<int>(tasks.guards.size()) ? 1 : 0;
    }
  }
  for (const auto r : {GuardRelation::First, GuardRelation::Keepable, GuardRelation::ClashByOverlap,
                       GuardRelation::ClashByTravel, GuardRelation::SameAreaOverlap})
    EXPECT_GT(relations[r], 0) << to_string(r);
  EXPECT_GT(late, 0);
  EXPECT_GT(clashing, 0);
  EXPECT_GT(all_keepable, 0);
}

}  // namespace
}  // namespace mba::evaluation

namespace mba::evaluation {
namespace {

// Each family makes the situation it names, on the three maps, and every
// scenario reads back as a scenario file.
class GeneratorFamilies : public ::testing::Test {
 protected:
  struct Made {
    GeneratedScenario generated;
    ScenarioSpec spec;
    OracleTasks tasks;
  };
  std::vector<Made> made(Family family, std::uint64_t seeds = 8) {
    const test::TempDir dir{"mba-families-" + std::string{to_string(family)}};
    std::vector<Made> out;
    for (const PlaceDistances* map : {&office_, &lab_, &corridors_})
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        GeneratedScenario g = generate_scenario(*map, {.seed = 1000 + seed, .family = family});
        ScenarioSpec spec = load_scenario(write_scenario(g, *map, dir));
        OracleTasks tasks = oracle_tasks(spec.requests);
        out.push_back({std::move(g), std::move(spec), std::move(tasks)});
      }
    return out;
  }
  PlaceDistances office_{kMaps / "office.waypoints.yaml"};
  PlaceDistances lab_{kMaps / "lab.waypoints.yaml"};
  PlaceDistances corridors_{kMaps / "corridors.waypoints.yaml"};
};

TEST_F(GeneratorFamilies, EveryFamilyHasItsNameAndReadsBack) {
  for (const Family f : all_families()) {
    EXPECT_EQ(family_named(to_string(f)), f);
    if (f == Family::ChallengeDay) continue;  // challenge_day_generator's
    for (const Made& m : made(f, 2)) {
      EXPECT_EQ(m.generated.family, f);
      EXPECT_EQ(m.spec.requests.size(), m.generated.requests.size());
      EXPECT_GE(m.generated.keepable_guards, 1) << to_string(f);
    }
  }
  EXPECT_FALSE(family_named("no-such-family"));
}

TEST_F(GeneratorFamilies, ShortNoticeGuardsAreRequested30To100SecondsAhead) {
  int guards = 0;
  for (const Made& m : made(Family::ShortNotice))
    for (const auto& g : m.tasks.guards) {
      EXPECT_LE(g.start_s - g.requested_s, 100.0) << g.id;
      EXPECT_GE(g.start_s - g.requested_s, std::min(30.0, g.start_s)) << g.id;
      ++guards;
    }
  EXPECT_GE(guards, 24);
}

TEST_F(GeneratorFamilies, BurstsAreOneOrTwoInstants) {
  int two = 0;
  for (const Made& m : made(Family::Burst)) {
    std::set<double> instants;
    for (const auto& r : m.spec.requests) instants.insert(to_seconds(r.at));
    EXPECT_LE(instants.size(), 2U);
    two += instants.size() == 2 ? 1 : 0;
  }
  EXPECT_GT(two, 0);
}

TEST_F(GeneratorFamilies, AComeBackIsOneGuardSetAsideThatALaterRequestMakesKeepable) {
  for (const Made& m : made(Family::ComesBack)) {
    ASSERT_EQ(m.tasks.guards.size(), 3U);
    const auto& g1 = m.tasks.guards[0];
    const auto& g2 = m.tasks.guards[1];
    const auto& g3 = m.tasks.guards[2];
    // g2 and g3 overlap g1 elsewhere; g3 comes after g2 and is requested later.
    EXPECT_LT(g2.start_s, g1.end_s());
    EXPECT_LT(g3.start_s, g1.end_s());
    EXPECT_GT(g3.start_s, g2.end_s());
    EXPECT_GT(g3.requested_s, g2.requested_s);
    EXPECT_EQ(m.generated.keepable_guards, 2) << "g2 and g3";
  }
}

TEST_F(GeneratorFamilies, DeliveriesBeforeGuardComeJustBeforeOne) {
  for (const Made& m : made(Family::DeliveriesBeforeGuard))
    for (const auto& d : m.tasks.deliveries) {
      const bool just_before = std::ranges::any_of(m.tasks.guards, [&](const OracleGuard& g) {
        return d.requested_s <= g.start_s - 10.0 + 1e-9 && d.requested_s >= g.start_s - 60.0 - 1e-9;
      });
      EXPECT_TRUE(just_before || d.requested_s == 0.0) << d.id;
    }
}

TEST_F(GeneratorFamilies, ADayIsEightToTenGuardsAndFortyToSixtyDeliveriesOverAnHour) {
  for (const Made& m : made(Family::DayScale, 2)) {
    EXPECT_GE(m.tasks.guards.size(), 8U);
    EXPECT_LE(m.tasks.guards.size(), 10U);
    EXPECT_GE(m.tasks.deliveries.size(), 40U);
    EXPECT_LE(m.tasks.deliveries.size(), 60U);
    for (const auto& r : m.spec.requests) EXPECT_LE(to_seconds(r.at), 3600.0);
  }
}

TEST_F(GeneratorFamilies, SamePlaceOverlapsAndShortGapsAreThere) {
  int same_place = 0;
  for (const Made& m : made(Family::OverlapSamePlace))
    for (const auto& g : m.generated.guards) same_place += g.relation == GuardRelation::SameAreaOverlap ? 1 : 0;
  EXPECT_GT(same_place, 8);
  int tight = 0;
  for (const Made& m : made(Family::ShortGaps))
    for (const auto& g : m.generated.guards) tight += g.relation == GuardRelation::ClashByTravel ? 1 : 0;
  EXPECT_GT(tight, 8);
}

}  // namespace
}  // namespace mba::evaluation

namespace mba::evaluation {
namespace {

TEST(ChallengeDays, AreValidDaysOfTheChallengeApplicationAndTheSameForOneSeed) {
  const PlaceDistances conference{kMaps / "conference.waypoints.yaml"};
  const test::TempDir dir{"mba-challenge-days"};
  const ChallengeDayOptions first{7, MBA_SOURCE_DIR "/applications/challenge.yaml"};
  EXPECT_EQ(challenge_day_yaml(conference, first, "w", "a"), challenge_day_yaml(conference, first, "w", "a"));
  double lowest = 1.0;
  double highest = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const ScenarioSpec spec =
        load_scenario(write_challenge_day(conference, {seed, MBA_SOURCE_DIR "/applications/challenge.yaml"}, dir));
    std::map<std::string, int> types;
    for (const auto& r : spec.requests) {
      EXPECT_LE(to_seconds(r.at), 15 * 60.0);
      if (const auto* t = std::get_if<TaskRequest>(&r.what)) ++types[t->type];
    }
    EXPECT_EQ(types["Register"], 1);
    EXPECT_EQ(types["Give-Talk"], 1);
    EXPECT_GE(types["Guard"], 1);
    EXPECT_LE(types["Guard"], 2);
    EXPECT_GE(types["Deliver-Message"], 3);
    EXPECT_LE(types["Deliver-Message"], 6);
    lowest = std::min(lowest, spec.battery);
    highest = std::max(highest, spec.battery);
  }
  // From near the reserve (30 %) to full.
  EXPECT_GE(lowest, 0.33);
  EXPECT_LT(lowest, 0.5);
  EXPECT_GT(highest, 0.8);
  EXPECT_LE(highest, 1.0);
}

}  // namespace
}  // namespace mba::evaluation
