#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "net/endpoint.hpp"
#include "net/participant.hpp"
#include "net/sample.hpp"
#include "net/topic_names.hpp"
#include "net/topics.hpp"

namespace mba::net {

// Publishes messages of type T on one DDS topic.
template <Message T>
class Writer {
 public:
  // On a DDS topic by its name on the wire ("rt/cmd_vel").
  Writer(const Participant& participant, std::string dds_topic, const QosProfile& qos)
      : name_(std::move(dds_topic)),
        topic_(detail::create_topic(participant, *descriptor<T>, name_)),
        writer_(detail::create_writer(participant, topic_, qos, name_)),
        participant_(&participant) {}
  // On one of MBA's topics, where `names` puts it, with the topic's QoS.
  Writer(const Participant& participant, const TopicNames& names, const Topic<T>& topic)
      : Writer(participant, names.dds_name(topic.name), topic.qos) {}
  Writer(const Participant& participant, const TopicNames& names, const Topic<T>& topic, const QosProfile& qos)
      : Writer(participant, names.dds_name(topic.name), qos) {}

  // Sends one message. False when the matched reliable readers have not
  // taken up the earlier ones for 100 ms (the message is not sent); throws
  // DdsError on other failures.
  bool write(const T& message) { return detail::write(writer_.get(), &message, name_); }
  bool write(const Sample<T>& message) { return write(*message); }

  // Waits until the matched reliable readers have acknowledged every message
  // sent: what a process does before it exits when its last messages matter.
  [[nodiscard]] bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
    return detail::wait_for_acks(writer_.get(), timeout, name_);
  }

  [[nodiscard]] std::size_t matched_readers() const { return detail::matched(writer_.get(), true); }
  // Waits until `count` readers match, or the timeout passes: messages sent
  // before a reader matches do not reach it (unless the topic is latched).
  [[nodiscard]] bool wait_for_readers(std::size_t count, std::chrono::nanoseconds timeout) {
    return detail::wait_matched(*participant_, writer_.get(), true, count, timeout);
  }
  [[nodiscard]] const std::string& topic_name() const { return name_; }

 private:
  std::string name_;
  Entity topic_;
  Entity writer_;
  const Participant* participant_;
};

template <Message T>
Writer(const Participant&, const TopicNames&, const Topic<T>&) -> Writer<T>;
template <Message T>
Writer(const Participant&, const TopicNames&, const Topic<T>&, const QosProfile&) -> Writer<T>;

}  // namespace mba::net
