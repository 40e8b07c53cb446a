// Requests over the network into a run: the bridge reads mba/request,
// refuses what cannot be read, feeds the inbox, publishes the answers; and
// `mba request` as a user runs it. Each test on a DDS domain of its own, on
// the loopback configuration: 180-189 are these tests' (cli.request_no_mba
// in tests/cli uses 189), so that they never hear other tests nor anything
// else on the machine.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

#include "application/paper_application.hpp"
#include "bridge/request_bridge.hpp"
#include "bridge/request_messages.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/obey.hpp"
#include "net/fields.hpp"
#include "net/loopback_config.hpp"
#include "office_world.hpp"
#include "spawned_process.hpp"
#include "temp_dir.hpp"

namespace mba {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace domain {
inline constexpr std::uint32_t conversion = 180;
inline constexpr std::uint32_t refusals = 181;
inline constexpr std::uint32_t burst = 182;
inline constexpr std::uint32_t command_accepted = 183;
inline constexpr std::uint32_t command_refused = 184;
}  // namespace domain

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A request message with every string empty and every double NaN, as a
// sender that fills only what it means would send it.
net::Sample<net::msgs::UserRequest> blank(const std::string& id, const std::string& kind) {
  net::Sample<net::msgs::UserRequest> m;
  for (char** field : {&m->request_id, &m->kind, &m->target_id, &m->task_type, &m->params_json})
    net::assign(*field, "");
  net::assign(m->request_id, id);
  net::assign(m->kind, kind);
  m->priority = kNaN;
  return m;
}

// A request of kind task, as a ROS 2 node sends one.
net::Sample<net::msgs::UserRequest> task_message(const std::string& id, const std::string& type,
                                                 const std::string& params_json) {
  auto m = blank(id, "task");
  net::assign(m->task_type, type);
  net::assign(m->params_json, params_json);
  return m;
}

// Polls until `count` requests are in the inbox or answers have come, or 5 s pass.
template <class Done>
void poll_until(RequestBridge& bridge, RequestInbox& inbox, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    bridge.poll(inbox);
    std::this_thread::sleep_for(2ms);
  }
}

TEST(RequestBridge, ConvertsEachKindIntoTheInbox) {
  const net::Participant p{domain::conversion, net::loopback_config()};
  const net::TopicNames names;
  RequestBridge bridge{p, names};
  RequestInbox inbox;
  net::Writer writer{p, names, net::topics::request};
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  // The paper's two types are tasks like any other on the wire.
  auto guard = task_message("g1", "Guard", R"({"area": "p6", "start": 259, "duration": 360})");
  guard->priority = 20;
  EXPECT_TRUE(writer.write(guard));
  EXPECT_TRUE(writer.write(task_message("", "Deliver-Message", R"({"from": "p3", "to": "p8"})")));
  EXPECT_TRUE(writer.write(request_message({"c1", CancelRequest{"g1"}})));
  EXPECT_TRUE(writer.write(request_message({"s1", PlannerRequest{true}})));
  EXPECT_TRUE(writer.write(
      request_message({"k1", NamedTaskRequest{"Register", {{"desk", "desk"}, {"opens", "2:00"}}, std::nullopt}})));
  std::vector<IncomingRequest> got;
  // A typed task goes as its text, times in seconds, read back by their kinds.
  EXPECT_TRUE(writer.write(request_message({"t1", as_text(guard_request("p6", at_seconds(259.5), seconds(360)))})));
  poll_until(bridge, inbox, [&] {
    for (auto& r : inbox.take(10)) got.push_back(std::move(r));
    return got.size() >= 6;
  });
  ASSERT_EQ(got.size(), 6U);
  EXPECT_EQ(got[0].id, "g1");
  // Read by their kinds when Obey checks them against the application.
  const auto& g = std::get<NamedTaskRequest>(got[0].what);
  EXPECT_EQ(g.type, "Guard");
  const std::vector<std::pair<std::string, std::string>> g_params{
      {"area", "p6"}, {"duration", "360"}, {"start", "259"}};
  EXPECT_EQ(g.params, g_params);
  EXPECT_EQ(g.priority, std::optional{20.0});
  EXPECT_EQ(got[1].id, "");  // Obey names it
  const auto& d = std::get<NamedTaskRequest>(got[1].what);
  EXPECT_EQ(d.type, "Deliver-Message");
  const std::vector<std::pair<std::string, std::string>> d_params{{"from", "p3"}, {"to", "p8"}};
  EXPECT_EQ(d.params, d_params);
  EXPECT_FALSE(d.priority);  // NaN: the default
  EXPECT_EQ(std::get<CancelRequest>(got[2].what).id, "g1");
  EXPECT_TRUE(std::get<PlannerRequest>(got[3].what).on);
  const auto& k = std::get<NamedTaskRequest>(got[4].what);
  EXPECT_EQ(k.type, "Register");
  const std::vector<std::pair<std::string, std::string>> params{{"desk", "desk"}, {"opens", "2:00"}};
  EXPECT_EQ(k.params, params);
  const auto& t = std::get<NamedTaskRequest>(got[5].what);
  EXPECT_EQ(t.type, "Guard");
  const std::vector<std::pair<std::string, std::string>> guard_params{
      {"area", "p6"}, {"duration", "360"}, {"start", "259.5"}};
  EXPECT_EQ(t.params, guard_params);
  EXPECT_EQ(bridge.counts().received, 6U);
  EXPECT_EQ(bridge.counts().unreadable, 0U);
}

TEST(RequestBridge, RefusesMissingFieldsAndBadValuesWithTheReasonAndForwardsNothing) {
  const net::Participant p{domain::refusals, net::loopback_config()};
  const net::TopicNames names;
  RequestBridge bridge{p, names};
  RequestInbox inbox;
  net::Writer writer{p, names, net::topics::request};
  net::Reader answers{p, names, net::topics::request_answer};
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(answers.wait_for_writers(1, 5s));

  std::vector<std::pair<net::Sample<net::msgs::UserRequest>, std::string>> cases;
  const auto add = [&](net::Sample<net::msgs::UserRequest> m, std::string reason) {
    cases.emplace_back(std::move(m), std::move(reason));
  };
  add(blank("r0", ""), "missing field 'kind' (task, cancel or planner)");
  add(blank("r1", "patrol"),
      "unknown kind 'patrol' (expected task, cancel or planner; a Guard or a delivery is a task of its type)");
  add(blank("r2", "guard"),
      "unknown kind 'guard' (expected task, cancel or planner; a Guard or a delivery is a task of its type)");
  add(blank("r11", "task"), "task: missing field 'task_type' (a task type of the application)");
  auto task = blank("r12", "task");
  net::assign(task->task_type, "Register");
  net::assign(task->params_json, "[1, 2]");
  add(std::move(task), "params_json: expected a JSON object of the task's parameters");
  auto nested = blank("r13", "task");
  net::assign(nested->task_type, "Register");
  net::assign(nested->params_json, R"({"desk": {"x": 1}})");
  add(std::move(nested), "params_json desk: expected a text or a number");
  auto priced = task_message("r8", "Guard", R"({"area": "p6", "start": 259, "duration": 360})");
  priced->priority = -std::numeric_limits<double>::infinity();
  add(std::move(priced), "priority: expected a number, or NaN for the default, got -inf");
  add(blank("r10", "cancel"), "cancel: missing field 'target_id' (the request_id to cancel)");
  add(blank(std::string(300, 'x'), "planner"), "request_id: longer than 256 characters");
  add(blank("two\nlines", "planner"), "request_id: expected no spaces and no control characters (a newline, a tab)");

  for (const auto& [m, reason] : cases) EXPECT_TRUE(writer.write(m));
  std::map<std::string, net::Sample<net::msgs::RequestAnswer>> got;
  poll_until(bridge, inbox, [&] {
    for (auto& a : answers.take()) got.emplace(std::string{net::text(a->request_id)}, std::move(a));
    return got.size() >= cases.size();
  });
  ASSERT_EQ(got.size(), cases.size());
  for (const auto& [m, reason] : cases) {
    const auto& a = got.at(std::string{net::text(m->request_id)});
    EXPECT_FALSE(a->accepted);
    EXPECT_EQ(a->task_id, 0U);
    EXPECT_EQ(net::text(a->reason), reason);
  }
  EXPECT_EQ(inbox.size(), 0U);
  EXPECT_EQ(bridge.counts().unreadable, cases.size());
}

TEST(RequestBridge, ABurstOfTenThousandKeepsTheInboxBoundedCountsDropsAndNeverStallsAPoll) {
  const net::Participant p{domain::burst, net::loopback_config()};
  const net::TopicNames names;
  RequestBridge bridge{p, names};
  RequestInbox inbox{64};
  net::Writer writer{p, names, net::topics::request};
  net::Reader answers{p, names, net::topics::request_answer};
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(answers.wait_for_writers(1, 5s));

  std::atomic<bool> sent{false};
  std::thread sender{[&] {
    for (int i = 0; i < 10'000; ++i)
      (void)writer.write(request_message({fmt::format("b{}", i), as_text(delivery_request("p3", "p8"))}));
    sent = true;
  }};
  // Polls as a decision loop would, while the burst comes and a little after;
  // nobody drains the inbox, as if Obey had stopped.
  auto slowest = std::chrono::steady_clock::duration::zero();
  int polls_after = 0;
  while (!sent || polls_after++ < 20) {
    const auto t0 = std::chrono::steady_clock::now();
    bridge.poll(inbox);
    slowest = std::max(slowest, std::chrono::steady_clock::now() - t0);
    EXPECT_LE(inbox.size(), inbox.capacity());
    (void)answers.take();
    std::this_thread::sleep_for(1ms);
  }
  sender.join();

  const auto& counts = bridge.counts();
  EXPECT_EQ(inbox.size(), inbox.capacity());
  EXPECT_GT(counts.busy, 0U);
  EXPECT_EQ(inbox.dropped(), counts.busy);
  EXPECT_EQ(counts.received, inbox.capacity() + counts.busy);
  EXPECT_LE(counts.received, 10'000U);  // beyond the reader's history DDS kept the newest
  EXPECT_EQ(counts.answered + counts.unpublished + inbox.answers_dropped() + inbox.take_answers(100'000).size(),
            counts.busy);
  // A decision cycle is 100 ms; a poll must be a small part of it.
  EXPECT_LT(slowest, 50ms) << std::chrono::duration<double, std::milli>(slowest).count() << " ms";

  // Still listening: once the inbox is drained, the next request gets in.
  (void)inbox.take(inbox.capacity());
  EXPECT_TRUE(writer.write(request_message({"after", as_text(delivery_request("p3", "p8"))})));
  std::vector<IncomingRequest> after;
  poll_until(bridge, inbox, [&] {
    for (auto& r : inbox.take(10)) after.push_back(std::move(r));
    return !after.empty() && after.back().id == "after";
  });
  ASSERT_FALSE(after.empty());
  EXPECT_EQ(after.back().id, "after");
}

// A run's side of `mba request`: the bridge and Obey on a workspace, the
// time now fixed.
class RequestBridgeCli : public ::testing::Test, protected test::OfficeWorld {
 protected:
  RequestBridgeCli() {
    tasks::register_tasks(types, application);
    clock.set(at_seconds(120));
  }

  // Runs `mba ARGS` while polling the bridge and ticking Obey as a run
  // would; its exit status and what it printed.
  std::pair<int, std::string> mba_request(const net::Participant& p, const std::string& args) {
    std::vector<std::string> words;
    std::istringstream line(
        fmt::format("{} request {} --loopback --domain {} --timeout 30", MBA_CLI, args, p.domain()));
    for (std::string w; line >> w;) words.push_back(w);
    const test::TempDir folder{"mba-request"};
    test::SpawnedProcess process{words, folder / "output.txt"};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (process.running() && std::chrono::steady_clock::now() < deadline) {
      bridge->poll(inbox);
      MotivationContext c{dtw, self, percepts, clock.now()};
      obey.tick(c);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const int status = process.running() ? process.stop(SIGKILL) : *process.wait_exit(std::chrono::seconds(0));
    return {status, process.output()};
  }
  void listen(const net::Participant& p) { bridge.emplace(p, net::TopicNames{}); }

  TaskTypeRegistry types;
  SourceRegistry sources;
  SourceId self = sources.add({"Obey", "O", SourceKind::Instinctual});
  ManualClock clock;
  TaskWorkspace dtw{types, sources, clock};
  Percepts percepts;
  RequestInbox inbox;
  Obey obey{{}, world, &inbox};
  std::optional<RequestBridge> bridge;
};

TEST_F(RequestBridgeCli, AGuardAndADeliveryAreAcceptedWithTheirTasks) {
  const net::Participant p{domain::command_accepted, net::loopback_config()};
  listen(p);
  const auto [status, out] = mba_request(p, "guard --area p6 --start 4:19 --duration 360 --id guard1");
  EXPECT_EQ(status, 0) << out;
  const TaskId guard = obey.tasks_by_request().at("guard1");
  EXPECT_EQ(out, fmt::format("accepted: task {} (guard1)\n", guard.value));
  EXPECT_EQ(*dtw.find(guard)->params.get<TimePoint>("start"), at_seconds(259));

  const auto [status2, out2] = mba_request(p, "deliver --from p3 --to p8 --priority 5");
  EXPECT_EQ(status2, 0) << out2;
  EXPECT_THAT(out2, StartsWith("accepted: task "));
  EXPECT_THAT(out2, HasSubstr("(deliver-"));  // the id it made
  ASSERT_EQ(obey.tasks_by_request().size(), 2U);
  EXPECT_EQ(dtw.query({.type = std::string{"Deliver-Message"}}).size(), 1U);

  const auto [status3, out3] = mba_request(p, "cancel --id guard1");
  EXPECT_EQ(status3, 0) << out3;
  EXPECT_THAT(out3, StartsWith("accepted: guard1 cancelled (cancel-"));
  EXPECT_EQ(dtw.find(guard)->status, TaskStatus::Cancelled);

  // Any declared type, its parameters as text.
  const auto [status5, out5] =
      mba_request(p, "task --type Guard --param area=p7 --param start=9:00 --param duration=120 --id guard2");
  EXPECT_EQ(status5, 0) << out5;
  const TaskId typed = obey.tasks_by_request().at("guard2");
  EXPECT_EQ(dtw.find(typed)->params.get<WaypointRef>("area")->name, "p7");
  EXPECT_EQ(*dtw.find(typed)->params.get<TimePoint>("start"), at_seconds(540));
  const auto [status6, out6] =
      mba_request(p, "task --type Guard --param area=p7 --param start=later --param duration=1");
  EXPECT_EQ(status6, 1) << out6;
  EXPECT_EQ(out6, "refused: Guard start: expected mm:ss or seconds of mission time, got 'later'\n");

  const auto [status4, out4] = mba_request(p, "planner on");
  EXPECT_EQ(status4, 0) << out4;
  EXPECT_THAT(out4, StartsWith("accepted: planner on (planner-"));
  EXPECT_EQ(inbox.take_planner_switch(), std::optional{true});
}

TEST_F(RequestBridgeCli, AnUnknownWaypointOrABadTimeIsRefusedWithItsReasonAndChangesNothing) {
  const net::Participant p{domain::command_refused, net::loopback_config()};
  listen(p);
  const auto [status, out] = mba_request(p, "guard --area p42 --start 4:19 --duration 360");
  EXPECT_EQ(status, 1) << out;
  EXPECT_EQ(out, "refused: unknown waypoint 'p42' (known: p1, p2, p3, p4, p5, p6, p7, p8, dock)\n");
  // Now is 02:00: a Guard from 01:30 is in the past.
  const auto [status2, out2] = mba_request(p, "guard --area p6 --start 1:30 --duration 360");
  EXPECT_EQ(status2, 1) << out2;
  EXPECT_EQ(out2, "refused: guard start 01:30 is before now (02:00)\n");
  const auto [status3, out3] = mba_request(p, "cancel --id nobody");
  EXPECT_EQ(status3, 1) << out3;
  EXPECT_EQ(out3, "refused: cancel: no request has the id 'nobody'\n");
  EXPECT_TRUE(dtw.query().empty());
  EXPECT_TRUE(obey.tasks_by_request().empty());
}

}  // namespace
}  // namespace mba
