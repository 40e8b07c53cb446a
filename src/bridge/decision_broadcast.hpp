#pragma once

#include <cstddef>

#include "core/behavior_layer.hpp"
#include "core/task_workspace.hpp"
#include "net/mba_messages.hpp"
#include "net/participant.hpp"
#include "net/topic_names.hpp"
#include "net/writer.hpp"

namespace mba {

// The decision layer on the network, for whoever listens (`mba echo`,
// `ros2 bag`, a dashboard): every DTW event on mba/task_events, as the event
// log writes it, and what each decision cycle decided on mba/decision.
class DecisionBroadcast {
 public:
  struct Counts {
    std::size_t events = 0;
    std::size_t decisions = 0;
    // Not sent: a listener that did not take up the earlier messages in
    // the writer's 100 ms. A gap in a TaskEvent's seq shows it too.
    std::size_t unsent = 0;
  };

  DecisionBroadcast(TaskWorkspace& workspace, const net::Participant& participant, const net::TopicNames& names);

  // The cycle's selected tasks (in the trace's notation), active behaviors
  // and exploited ones, after BehaviorLayer::cycle.
  void publish_decision(TimePoint now, const BehaviorLayer& layer);
  [[nodiscard]] const Counts& counts() const { return counts_; }

 private:
  void on_task_event(const TaskEvent& event);

  const TaskWorkspace& workspace_;
  net::Writer<net::msgs::TaskEvent> events_;
  net::Writer<net::msgs::Decision> decisions_;
  Counts counts_;
  Subscription subscription_;  // last: unsubscribed before the writers go
};

}  // namespace mba
