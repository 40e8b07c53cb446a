// The inbox between the network and Obey: bounded, counted, thread-safe.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "motivations/request_inbox.hpp"

namespace mba {
namespace {

IncomingRequest deliver(int i) { return {fmt::format("m{}", i), as_text(delivery_request("p3", "p8"))}; }

TEST(RequestInbox, HoldsItsBoundAndCountsWhatItDrops) {
  RequestInbox inbox{4};
  for (int i = 0; i < 10; ++i) EXPECT_EQ(inbox.push(deliver(i)), i < 4);
  EXPECT_EQ(inbox.size(), 4U);
  EXPECT_EQ(inbox.dropped(), 6U);
  // Oldest first, as many as asked.
  const auto first = inbox.take(3);
  ASSERT_EQ(first.size(), 3U);
  EXPECT_EQ(first[0].id, "m0");
  EXPECT_EQ(first[2].id, "m2");
  EXPECT_EQ(inbox.take(10).size(), 1U);
  EXPECT_TRUE(inbox.take(10).empty());
  // Room again once taken.
  EXPECT_TRUE(inbox.push(deliver(11)));
}

TEST(RequestInbox, ABurstOfTenThousandCostsItsBoundOnly) {
  RequestInbox inbox;
  for (int i = 0; i < 10'000; ++i) (void)inbox.push(deliver(i));
  EXPECT_EQ(inbox.size(), inbox.capacity());
  EXPECT_EQ(inbox.dropped(), 10'000U - inbox.capacity());
}

TEST(RequestInbox, AnswersAreBoundedAndCountedToo) {
  RequestInbox inbox{4, 2};
  EXPECT_TRUE(inbox.answer({"a", true, TaskId{1}, {}}));
  EXPECT_TRUE(inbox.answer({"b", false, {}, "why"}));
  EXPECT_FALSE(inbox.answer({"c", false, {}, "why"}));
  EXPECT_EQ(inbox.answers_dropped(), 1U);
  const auto answers = inbox.take_answers(5);
  ASSERT_EQ(answers.size(), 2U);
  EXPECT_EQ(answers[0].request_id, "a");
  EXPECT_EQ(answers[1].reason, "why");
}

TEST(RequestInbox, ThePlannerSwitchToApplyIsTheLastOneAndIsTakenOnce) {
  RequestInbox inbox;
  EXPECT_FALSE(inbox.take_planner_switch());
  inbox.switch_planner(true);
  inbox.switch_planner(false);
  EXPECT_EQ(inbox.take_planner_switch(), std::optional{false});
  EXPECT_FALSE(inbox.take_planner_switch());
}

TEST(RequestInbox, OneThreadPushesWhileAnotherTakes) {
  RequestInbox inbox{16};
  std::atomic<bool> done{false};
  std::size_t taken = 0;
  std::thread consumer{[&] {
    while (!done) taken += inbox.take(5).size();
    taken += inbox.take(100).size();
  }};
  std::size_t pushed = 0;
  for (int i = 0; i < 10'000; ++i) pushed += inbox.push(deliver(i)) ? 1 : 0;
  done = true;
  consumer.join();
  EXPECT_EQ(taken, pushed);
  EXPECT_EQ(pushed + inbox.dropped(), 10'000U);
}

}  // namespace
}  // namespace mba
