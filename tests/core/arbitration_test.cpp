#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/arbitration.hpp"

namespace mba {
namespace {

using ::testing::ElementsAre;

const std::vector<std::string> kOrder{"Avoid", "Goto", "Wander", "Move"};

TEST(Subsumption, TheHighestPriorityCommandWinsAlone) {
  const SubsumptionArbiter arbiter{kOrder};
  const std::vector<BehaviorProposal> proposals{
      {"Wander", MotorCommand{0.3, 0.1}}, {"Avoid", MotorCommand{0.0, 1.0}}, {"Goto", MotorCommand{0.5, 0.0}}};
  const auto r = arbiter.arbitrate(proposals);
  EXPECT_EQ(r.command, (MotorCommand{0.0, 1.0}));
  EXPECT_THAT(r.exploited, ElementsAre(1));
}

TEST(Subsumption, ABehaviorWithoutACommandDoesNotSubsume) {
  const SubsumptionArbiter arbiter{kOrder};
  const std::vector<BehaviorProposal> proposals{
      {"Avoid", std::nullopt}, {"Goto", MotorCommand{0.5, 0.2}}, {"Wander", MotorCommand{0.3, 0.1}}};
  const auto r = arbiter.arbitrate(proposals);
  EXPECT_EQ(r.command, (MotorCommand{0.5, 0.2}));
  EXPECT_THAT(r.exploited, ElementsAre(1));
}

TEST(Subsumption, UnlistedBehaviorsRankLastInProposalOrder) {
  const SubsumptionArbiter arbiter{{"Avoid"}};
  const std::vector<BehaviorProposal> proposals{{"Dance", MotorCommand{0.1, 0.0}}, {"Sing", MotorCommand{0.2, 0.0}}};
  EXPECT_THAT(arbiter.arbitrate(proposals).exploited, ElementsAre(0));
  const std::vector<BehaviorProposal> with_avoid{{"Dance", MotorCommand{0.1, 0.0}}, {"Avoid", MotorCommand{0.0, 0.5}}};
  EXPECT_THAT(arbiter.arbitrate(with_avoid).exploited, ElementsAre(1));
}

TEST(Subsumption, NoCommandMeansStopAndNobodyExploited) {
  const SubsumptionArbiter arbiter{kOrder};
  const std::vector<BehaviorProposal> proposals{{"Avoid", std::nullopt}};
  const auto r = arbiter.arbitrate(proposals);
  EXPECT_EQ(r.command, MotorCommand{});
  EXPECT_TRUE(r.exploited.empty());
  EXPECT_TRUE(arbiter.arbitrate({}).exploited.empty());
}

TEST(Fusion, WeightedMeanOfTheCommandsOffered) {
  const FusionArbiter arbiter{{{"Avoid", 3.0}, {"Goto", 1.0}}};
  const std::vector<BehaviorProposal> proposals{
      {"Avoid", MotorCommand{0.0, 1.0}}, {"Goto", MotorCommand{0.4, -1.0}}, {"Wander", std::nullopt}};
  const auto r = arbiter.arbitrate(proposals);
  EXPECT_DOUBLE_EQ(r.command.linear, 0.1);
  EXPECT_DOUBLE_EQ(r.command.angular, 0.5);
  EXPECT_THAT(r.exploited, ElementsAre(0, 1));
}

TEST(Fusion, ZeroWeightIsNotExploitedAndDefaultsApply) {
  const FusionArbiter arbiter{{{"Wander", 0.0}}, 2.0};
  const std::vector<BehaviorProposal> proposals{{"Wander", MotorCommand{1.0, 1.0}}, {"Goto", MotorCommand{0.5, 0.0}}};
  const auto r = arbiter.arbitrate(proposals);
  EXPECT_EQ(r.command, (MotorCommand{0.5, 0.0}));
  EXPECT_THAT(r.exploited, ElementsAre(1));
}

TEST(Fusion, RefusesNegativeWeights) {
  EXPECT_THROW(FusionArbiter({{"Avoid", -1.0}}), std::invalid_argument);
  EXPECT_THROW(FusionArbiter({}, -0.5), std::invalid_argument);
}

}  // namespace
}  // namespace mba
