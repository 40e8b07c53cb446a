#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/behavior.hpp"
#include "core/motivation_host.hpp"
#include "fixture.hpp"

namespace mba {
namespace {

// The smallest user behavior: one class, registered by name.
class Spin final : public Behavior {
 public:
  explicit Spin(Settings& settings) : rate_(settings.number("rate", 1.0, "rad/s it turns at")) {}
  BehaviorOutput compute(const Percepts&, TimePoint) override { return {MotorCommand{0.0, rate_}, {}, {}}; }

 private:
  double rate_;
};

class Still final : public Behavior {
 public:
  BehaviorOutput compute(const Percepts&, TimePoint) override { return {}; }
};

TEST(PluginRegistry, CreatesRegisteredPluginsByNameWithTheirSettings) {
  BehaviorRegistry registry;
  registry.add<Spin>("Spin", {}, "turns on the spot");
  registry.add<Still>("Still");
  const auto spin = registry.create("Spin", {{"rate", 0.5}});
  EXPECT_EQ(spin->compute({}, {}).command, (MotorCommand{0.0, 0.5}));
  EXPECT_EQ(registry.create("Spin")->compute({}, {}).command, (MotorCommand{0.0, 1.0}));
  EXPECT_FALSE(registry.create("Still")->compute({}, {}).command);
  EXPECT_EQ(registry.at("Spin").description, "turns on the spot");
}

TEST(PluginRegistry, RefusesAMisspeltSettingNamingTheNearestDeclaredOne) {
  BehaviorRegistry registry;
  registry.add<Spin>("Spin");
  try {
    (void)registry.create("Spin", {{"rat", 0.5}});
    FAIL() << "a misspelt setting was accepted";
  } catch (const SettingError& e) {
    EXPECT_EQ(e.part(), "Spin");
    EXPECT_EQ(e.key(), "rat");
    EXPECT_STREQ(e.what(), "Spin: unknown setting 'rat', did you mean 'rate'? (its settings: rate)");
  }
}

TEST(PluginRegistry, RefusesASettingOfTheWrongKindAndAnyForAPluginWithoutSettings) {
  BehaviorRegistry registry;
  registry.add<Spin>("Spin");
  registry.add<Still>("Still");
  try {
    (void)registry.create("Spin", {{"rate", "fast"}});
    FAIL();
  } catch (const SettingError& e) {
    EXPECT_STREQ(e.what(), "Spin: setting 'rate': expected a number, got \"fast\"");
  }
  try {
    (void)registry.create("Still", {{"rate", 1.0}});
    FAIL();
  } catch (const SettingError& e) {
    EXPECT_STREQ(e.what(), "Still: unknown setting 'rate' (its settings: none)");
  }
  EXPECT_THROW((void)registry.create("Spin", nlohmann::json::array({1, 2})), SettingError) << "not a map";
}

TEST(Settings, ANumberWithBoundsRefusesWhatLiesOutsideAndDeclaresThem) {
  const auto read = [](nlohmann::json given) {
    Settings s{"Survive", std::move(given)};
    return s.number("low_battery", 0.25, {0, 1}, "a Recharge below this battery");
  };
  EXPECT_DOUBLE_EQ(read(nlohmann::json::object()), 0.25);
  EXPECT_DOUBLE_EQ(read({{"low_battery", 1}}), 1.0) << "the bounds are in";
  for (const nlohmann::json& bad : {nlohmann::json(-5), nlohmann::json(1.5), nlohmann::json(1e308)}) {
    try {
      (void)read({{"low_battery", bad}});
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const SettingError& e) {
      EXPECT_EQ(e.key(), "low_battery");
      EXPECT_THAT(e.what(), ::testing::HasSubstr("expected a number from 0 to 1, got"));
    }
  }
  Settings s{"Survive", nlohmann::json::object()};
  (void)s.number("low_battery", 0.25, {0, 1}, "help");
  EXPECT_EQ(s.declared().front().kind, "number from 0 to 1");
}

TEST(PluginRegistry, WhatTheRunOffersIsTakenOrLeftAndWhatTheFileGivesWins) {
  BehaviorRegistry registry;
  registry.add<Spin>("Spin");
  registry.add<Still>("Still");
  EXPECT_EQ(registry.create("Spin", {}, {{"rate", 0.25}})->compute({}, {}).command, (MotorCommand{0.0, 0.25}));
  EXPECT_EQ(registry.create("Spin", {{"rate", 0.5}}, {{"rate", 0.25}})->compute({}, {}).command,
            (MotorCommand{0.0, 0.5}));
  EXPECT_NO_THROW((void)registry.create("Still", {}, {{"seed", 7}})) << "an offer is no setting of its own";
}

TEST(PluginRegistry, ListsWhatAPluginDeclares) {
  BehaviorRegistry registry;
  registry.add<Spin>("Spin");
  const auto declared = registry.settings_of("Spin");
  ASSERT_EQ(declared.size(), 1U);
  EXPECT_EQ(declared[0].name, "rate");
  EXPECT_EQ(declared[0].kind, "number");
  EXPECT_EQ(declared[0].fallback, 1.0);
  EXPECT_EQ(declared[0].help, "rad/s it turns at");
}

TEST(PluginRegistry, NamesTheKnownPluginsWhenAskedForAnUnknownOne) {
  BehaviorRegistry registry;
  registry.add<Spin>("Spin");
  registry.add<Still>("Still");
  try {
    (void)registry.create("Dance");
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "unknown plug-in 'Dance' (known: Spin, Still)");
  }
  EXPECT_THROW(registry.add<Still>("Still"), std::invalid_argument);
}

// A user motivation: recommends every Goto it sees, once per tick.
class Eager final : public Motivation {
 public:
  SourceKind kind() const override { return SourceKind::Rational; }
  Duration period() const override { return seconds(0.5); }
  void start(MotivationContext& c) override {
    ++starts;
    c.submit("Goto", {{"target", Vec2{1, 1}}});
  }
  void tick(MotivationContext& c) override {
    ++ticks;
    battery_seen = c.percepts().battery;
    for (const Task& t : c.workspace().query({.type = "Goto", .open_only = true})) {
      c.recommend(t.id, Recommendation::Recommend);
    }
  }
  int starts = 0;
  int ticks = 0;
  double battery_seen = -1.0;
};

TEST(MotivationHost, StartsOnceThenTicksWithItsOwnSourceAndTheLatestPercepts) {
  testing::Workspace w;
  PerceptBuffer percepts;
  Percepts p;
  p.battery = 0.4;
  percepts.publish(p);
  auto eager = std::make_unique<Eager>();
  Eager& ref = *eager;
  MotivationHost host{"Navigate", std::move(eager), w.sources.navigate, w.dtw, percepts};
  const PeriodicModule module = host.module();
  EXPECT_EQ(module.period, seconds(0.5));
  module.tick(at_seconds(0));
  module.tick(at_seconds(0.5));
  EXPECT_EQ(ref.starts, 1);
  EXPECT_EQ(ref.ticks, 2);
  EXPECT_DOUBLE_EQ(ref.battery_seen, 0.4);
  const Task g = w.dtw.query({.type = "Goto"}).front();
  EXPECT_EQ(g.source, w.sources.navigate);
  EXPECT_EQ(w.dtw.recommendation(w.sources.navigate, g.id), Recommendation::Recommend);
}

TEST(MotivationHost, RefusesAMotivationWhoseKindDiffersFromItsSource) {
  testing::Workspace w;
  PerceptBuffer percepts;
  EXPECT_THROW(MotivationHost("Obey", std::make_unique<Eager>(), w.sources.obey, w.dtw, percepts),
               std::invalid_argument);
  EXPECT_THROW(MotivationHost("None", nullptr, w.sources.obey, w.dtw, percepts), std::invalid_argument);
}

}  // namespace
}  // namespace mba
