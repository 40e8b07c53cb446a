#pragma once

#include <cstddef>
#include <cstdint>

#include "motivations/request_inbox.hpp"
#include "net/participant.hpp"
#include "net/reader.hpp"
#include "net/topic_names.hpp"
#include "net/writer.hpp"

namespace mba {

// Requests from the network into a run (`mba request`, or any ROS 2 node
// publishing mba_msgs/UserRequest): reads mba/request, refuses right there
// what cannot be read (a missing field, a bad value), puts the rest in the
// run's inbox for Obey, and publishes every answer on mba/request_answer.
//
// A poll does a bounded amount of work whatever arrives, so that it can sit
// in the decision loop: it takes at most what the reader's history holds
// (the topic's depth, 100; beyond that DDS keeps the newest), answers a
// request that finds the inbox full as refused, and publishes at most
// kAnswersPerPoll answers, the rest waiting in the inbox for the next poll.
// It never waits for the network.
class RequestBridge {
 public:
  static constexpr std::size_t kAnswersPerPoll = 100;

  struct Counts {
    std::uint64_t received = 0;     // requests taken off the network
    std::uint64_t unreadable = 0;   // refused here: a missing field or a bad value
    std::uint64_t busy = 0;         // refused here: the inbox was full
    std::uint64_t answered = 0;     // answers published
    std::uint64_t unpublished = 0;  // answers that no reader took up in time, lost
  };

  RequestBridge(const net::Participant& participant, const net::TopicNames& names);

  void poll(RequestInbox& inbox);
  [[nodiscard]] const Counts& counts() const { return counts_; }

 private:
  void publish(RequestInbox& inbox);

  net::Reader<net::msgs::UserRequest> requests_;
  net::Writer<net::msgs::RequestAnswer> answers_;
  Counts counts_;
};

}  // namespace mba
