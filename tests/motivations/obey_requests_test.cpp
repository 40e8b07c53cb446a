// Obey with an inbox: requests that arrive while it runs, checked against the
// world and the time now, answered, and made into tasks only when accepted.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "application/paper_application.hpp"
#include "hand_ticked_world.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/obey.hpp"
#include "motivations/task_queries.hpp"

namespace mba {
namespace {

using ::testing::HasSubstr;

class ObeyRequests : public ::testing::Test, protected test::HandTickedWorld {
 protected:
  ObeyRequests() { clock.set(at_seconds(60)); }
  // One tick at `now`; the answers it gave.
  std::vector<RequestAnswer> tick(Obey& motivation, TimePoint now) {
    clock.set(now);
    auto c = context(obey);
    motivation.tick(c);
    return inbox.take_answers(1000);
  }
  std::vector<RequestAnswer> tick(Obey& motivation) { return tick(motivation, clock.now()); }
  RequestAnswer only_answer(Obey& motivation) {
    auto answers = tick(motivation);
    EXPECT_EQ(answers.size(), 1U);
    return answers.empty() ? RequestAnswer{} : answers.front();
  }

  RequestInbox inbox;
};

IncomingRequest guard(std::string id, std::string area, double start, double duration) {
  return {std::move(id), as_text(guard_request(std::move(area), at_seconds(start), seconds(duration)))};
}

TEST_F(ObeyRequests, AGuardAndADeliveryBecomeRecommendedTasksWithTheirIds) {
  Obey motivation{{}, world, &inbox};
  inbox.push(guard("g1", "p6", 259, 360));
  inbox.push({"m1", as_text(delivery_request("p3", "p8", 20.0))});
  const auto answers = tick(motivation);
  ASSERT_EQ(answers.size(), 2U);
  EXPECT_TRUE(answers[0].accepted);
  EXPECT_EQ(answers[0].request_id, "g1");
  EXPECT_EQ(answers[0].task, motivation.tasks_by_request().at("g1"));
  EXPECT_TRUE(answers[1].accepted);
  EXPECT_TRUE(answers[1].reason.empty());
  const Task g = *dtw.find(answers[0].task);
  EXPECT_EQ(g.type, "Guard");
  EXPECT_EQ(g.params.get<WaypointRef>("area")->name, "p6");
  EXPECT_EQ(*g.params.get<TimePoint>("start"), at_seconds(259));
  EXPECT_EQ(*g.params.get<Duration>("duration"), seconds(360));
  EXPECT_EQ(*g.params.get<std::string>("request"), "g1");
  EXPECT_TRUE(is_desired(dtw, g.id));
  const Task d = *dtw.find(answers[1].task);
  EXPECT_EQ(d.type, "Deliver-Message");
  EXPECT_EQ(*d.params.get<double>("priority"), 20.0);
  EXPECT_TRUE(is_desired(dtw, d.id));
}

TEST_F(ObeyRequests, AnUnknownWaypointIsRefusedWithTheKnownOnesAndChangesNothing) {
  Obey motivation{{}, world, &inbox};
  inbox.push(guard("g1", "p42", 259, 360));
  inbox.push({"m1", as_text(delivery_request("p3", "p99"))});
  const auto answers = tick(motivation);
  ASSERT_EQ(answers.size(), 2U);
  EXPECT_FALSE(answers[0].accepted);
  EXPECT_FALSE(answers[0].task);
  EXPECT_EQ(answers[0].reason, "unknown waypoint 'p42' (known: p1, p2, p3, p4, p5, p6, p7, p8, dock)");
  EXPECT_THAT(answers[1].reason, HasSubstr("unknown waypoint 'p99'"));
  EXPECT_TRUE(dtw.query().empty());
  EXPECT_TRUE(motivation.tasks_by_request().empty());
}

// A task of any declared type, as the network carries it: each parameter
// as text, read by the kind its type declares.
TEST_F(ObeyRequests, ATaskTypedAsTextIsReadByItsDeclaredKinds) {
  Obey motivation{{}, world, &inbox};
  inbox.push({"g1", NamedTaskRequest{"Guard", {{"area", "p6"}, {"start", "4:19"}, {"duration", "360"}}, 3.0}});
  const RequestAnswer a = only_answer(motivation);
  ASSERT_TRUE(a.accepted) << a.reason;
  const Task g = *dtw.find(a.task);
  EXPECT_EQ(g.type, "Guard");
  EXPECT_EQ(g.params.get<WaypointRef>("area")->name, "p6");
  EXPECT_EQ(*g.params.get<TimePoint>("start"), at_seconds(259));
  EXPECT_EQ(*g.params.get<Duration>("duration"), seconds(360));
  EXPECT_EQ(*g.params.get<double>("priority"), 3.0);
}

TEST_F(ObeyRequests, ATaskTypedAsTextIsRefusedForEachMistakeWithItsReason) {
  Obey motivation{{}, world, &inbox};
  const std::vector<std::pair<NamedTaskRequest, std::string>> cases{
      {{"Guard", {{"area", "p6"}, {"start", "soon"}, {"duration", "360"}}, std::nullopt},
       "Guard start: expected mm:ss or seconds of mission time, got 'soon'"},
      {{"Guard", {{"area", "p6"}, {"start", "4:19"}, {"duration", "360"}, {"colour", "red"}}, std::nullopt},
       "Guard: no parameter 'colour' (its parameters: area, start, duration)"},
      {{"Guard", {{"area", "p6"}, {"start", "4:19"}}, std::nullopt}, "duration"},
      {{"Guard", {{"area", "p42"}, {"start", "4:19"}, {"duration", "360"}}, std::nullopt}, "unknown waypoint 'p42'"},
      {{"Dance", {}, std::nullopt}, "unknown task type 'Dance'"},
      // As the wire's params_json carries numbers (the wire checks no field of a task).
      {{"Guard", {{"area", "p6"}, {"start", "-5"}, {"duration", "360"}}, std::nullopt}, "Guard start"},
      {{"Guard", {{"area", "p6"}, {"start", "inf"}, {"duration", "360"}}, std::nullopt}, "Guard start"},
      {{"Guard", {{"area", "p6"}, {"start", "1e+400"}, {"duration", "360"}}, std::nullopt}, "Guard start"},
      {{"Guard", {{"area", "p6"}, {"start", "4:19"}, {"duration", "0"}}, std::nullopt}, "duration"},
      {{"Guard", {{"area", "p6"}, {"start", "4:19"}, {"duration", "nan"}}, std::nullopt}, "Guard duration"},
  };
  for (const auto& [request, reason] : cases) {
    inbox.push({"", request});
    const RequestAnswer a = only_answer(motivation);
    EXPECT_FALSE(a.accepted);
    EXPECT_THAT(a.reason, HasSubstr(reason));
  }
  EXPECT_TRUE(dtw.query().empty());
}

TEST_F(ObeyRequests, AGuardMustStartNoEarlierThanNowAndLast) {
  Obey motivation{{}, world, &inbox};
  inbox.push(guard("early", "p6", 59.5, 360));
  inbox.push(guard("zero", "p6", 100, 0));
  inbox.push(guard("now", "p6", 60, 10));
  const auto answers = tick(motivation);
  ASSERT_EQ(answers.size(), 3U);
  EXPECT_EQ(answers[0].reason, "guard start 00:59 is before now (01:00)");
  EXPECT_EQ(answers[1].reason, "guard duration: expected a positive number of seconds");
  EXPECT_TRUE(answers[2].accepted);
  EXPECT_EQ(dtw.query().size(), 1U);
}

TEST_F(ObeyRequests, AnIdIsUsedOnceIncludingThoseOfScriptedRequestsStillToCome) {
  Obey motivation{{{at_seconds(500), "later", delivery_request("p1", "p2")}}, world, &inbox};
  inbox.push(guard("g1", "p6", 100, 10));
  inbox.push(guard("g1", "p7", 100, 10));
  inbox.push(guard("later", "p6", 100, 10));
  const auto answers = tick(motivation);
  ASSERT_EQ(answers.size(), 3U);
  EXPECT_TRUE(answers[0].accepted);
  EXPECT_EQ(answers[1].reason, "request id 'g1' is used already");
  EXPECT_EQ(answers[2].reason, "request id 'later' is used already");
  EXPECT_EQ(dtw.query().size(), 1U);
}

TEST_F(ObeyRequests, ARefusedRequestLeavesItsIdFree) {
  Obey motivation{{}, world, &inbox};
  inbox.push(guard("g1", "p42", 100, 10));
  EXPECT_FALSE(only_answer(motivation).accepted);
  inbox.push(guard("g1", "p6", 100, 10));
  EXPECT_TRUE(only_answer(motivation).accepted);
}

TEST_F(ObeyRequests, RequestsWithoutAnIdAreNamedNetOneTwoAndSoOn) {
  Obey motivation{{}, world, &inbox};
  inbox.push(guard("", "p6", 100, 10));
  inbox.push(guard("net-2", "p6", 100, 10));  // a sender's own, taken first
  inbox.push(guard("", "p6", 100, 10));
  const auto answers = tick(motivation);
  ASSERT_EQ(answers.size(), 3U);
  EXPECT_EQ(answers[0].request_id, "net-1");
  EXPECT_EQ(answers[1].request_id, "net-2");
  EXPECT_EQ(answers[2].request_id, "net-3");
  EXPECT_TRUE(answers[2].accepted);
  EXPECT_EQ(motivation.tasks_by_request().size(), 3U);
}

TEST_F(ObeyRequests, ACancellationNamesAKnownRequestThatIsStillOpen) {
  Obey motivation{{{at_seconds(10), "scripted", delivery_request("p1", "p2")}}, world, &inbox};
  inbox.push({"m1", as_text(delivery_request("p3", "p8"))});
  ASSERT_TRUE(only_answer(motivation).accepted);
  inbox.push({"c1", CancelRequest{"nobody"}});
  EXPECT_EQ(only_answer(motivation).reason, "cancel: no request has the id 'nobody'");
  inbox.push({"c2", CancelRequest{"m1"}});
  const RequestAnswer cancelled = only_answer(motivation);
  EXPECT_TRUE(cancelled.accepted);
  EXPECT_FALSE(cancelled.task);  // a cancellation makes no task
  EXPECT_EQ(dtw.find(motivation.tasks_by_request().at("m1"))->status, TaskStatus::Cancelled);
  inbox.push({"c3", CancelRequest{"m1"}});
  EXPECT_EQ(only_answer(motivation).reason, "cancel: request 'm1' is done with (cancelled)");
  // A scripted request can be cancelled from the network too.
  inbox.push({"c4", CancelRequest{"scripted"}});
  EXPECT_TRUE(only_answer(motivation).accepted);
  EXPECT_EQ(dtw.find(motivation.tasks_by_request().at("scripted"))->status, TaskStatus::Cancelled);
}

TEST_F(ObeyRequests, APlannerSwitchIsAcceptedAndLeftForTheCompositionRoot) {
  Obey motivation{{}, world, &inbox};
  inbox.push({"p", PlannerRequest{true}});
  const RequestAnswer a = only_answer(motivation);
  EXPECT_TRUE(a.accepted);
  EXPECT_FALSE(a.task);
  EXPECT_EQ(inbox.take_planner_switch(), std::optional{true});
  EXPECT_TRUE(dtw.query().empty());
}

TEST_F(ObeyRequests, ABurstIsTakenAFewRequestsATick) {
  Obey motivation{{}, world, &inbox};
  for (int i = 0; i < 40; ++i) inbox.push({fmt::format("m{}", i), as_text(delivery_request("p3", "p8"))});
  EXPECT_EQ(tick(motivation).size(), Obey::kTakenPerTick);
  EXPECT_EQ(inbox.size(), 40U - Obey::kTakenPerTick);
  EXPECT_EQ(dtw.query().size(), Obey::kTakenPerTick);
}

TEST_F(ObeyRequests, ScriptedRequestsStillComeAtTheirTimes) {
  Obey motivation{{{at_seconds(100), "g", guard_request("p6", at_seconds(200), seconds(50))}}, world, &inbox};
  EXPECT_TRUE(tick(motivation).empty());
  EXPECT_TRUE(dtw.query().empty());
  EXPECT_TRUE(tick(motivation, at_seconds(100)).empty());  // no answer: nobody asked on the network
  EXPECT_EQ(dtw.query().size(), 1U);
}

// The same Obey on another application and map: what it accepts is what
// the application declares, where the map has places.
class ObeyChallengeRequests : public ::testing::Test, protected test::HandTickedWorld {
 protected:
  ObeyChallengeRequests() : HandTickedWorld(test::challenge_files()) { clock.set(at_seconds(60)); }
  RequestAnswer answer_to(Obey& motivation, IncomingRequest request) {
    inbox.push(std::move(request));
    auto c = context(obey);
    motivation.tick(c);
    auto answers = inbox.take_answers(10);
    EXPECT_EQ(answers.size(), 1U);
    return answers.empty() ? RequestAnswer{} : answers.front();
  }
  RequestInbox inbox;
};

TEST_F(ObeyChallengeRequests, ARegistrationBecomesATaskAtItsDeskWithItsHours) {
  Obey motivation{{}, world, &inbox};
  const RequestAnswer a = answer_to(
      motivation, {"k1", NamedTaskRequest{"Register", {{"desk", "desk"}, {"opens", "2:00"}, {"closes", "20:00"}}, {}}});
  ASSERT_TRUE(a.accepted) << a.reason;
  const Task k = *dtw.find(a.task);
  EXPECT_EQ(k.type, "Register");
  // Its parameters read by their kinds, and the request's id (a recipe of one stage has none).
  const Parameters expected{{"desk", WaypointRef{"desk"}},
                            {"opens", at_seconds(120)},
                            {"closes", at_seconds(1200)},
                            {"request", std::string{"k1"}}};
  EXPECT_EQ(k.params, expected);
  EXPECT_TRUE(is_desired(dtw, k.id));
}

TEST_F(ObeyChallengeRequests, WhatTheApplicationOrTheFloorLacksIsRefusedByName) {
  Obey motivation{{}, world, &inbox};
  const RequestAnswer patrol = answer_to(motivation, {"x1", NamedTaskRequest{"Patrol", {{"area", "hall"}}, {}}});
  EXPECT_FALSE(patrol.accepted);
  EXPECT_THAT(patrol.reason, HasSubstr("unknown task type 'Patrol'"));
  EXPECT_THAT(patrol.reason, HasSubstr("Register, Give-Talk, Guard, Deliver-Message"));
  // An office waypoint is no place on the conference floor.
  const RequestAnswer office = answer_to(
      motivation, {"t1", NamedTaskRequest{"Give-Talk", {{"room", "p6"}, {"start", "5:00"}, {"duration", "600"}}, {}}});
  EXPECT_FALSE(office.accepted);
  EXPECT_THAT(office.reason, HasSubstr("unknown waypoint 'p6' (known: desk, hall, room_a"));
  const RequestAnswer talk = answer_to(
      motivation,
      {"t2", NamedTaskRequest{"Give-Talk", {{"room", "room_a"}, {"start", "5:00"}, {"duration", "600"}}, {}}});
  EXPECT_TRUE(talk.accepted) << talk.reason;
  EXPECT_EQ(dtw.query().size(), 1U);
}

}  // namespace
}  // namespace mba
