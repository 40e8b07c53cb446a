#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "net/endpoint.hpp"
#include "net/participant.hpp"
#include "net/sample.hpp"
#include "net/topic_names.hpp"
#include "net/topics.hpp"

namespace mba::net {

// Receives messages of type T from one DDS topic. It keeps what arrives, up
// to its QoS history depth (the oldest go first), until taken.
template <Message T>
class Reader {
 public:
  // On a DDS topic by its name on the wire ("rt/scan").
  Reader(const Participant& participant, std::string dds_topic, const QosProfile& qos)
      : name_(std::move(dds_topic)),
        topic_(detail::create_topic(participant, *descriptor<T>, name_)),
        reader_(detail::create_reader(participant, topic_, qos, name_)),
        data_(participant, reader_),
        participant_(&participant) {}
  // On one of MBA's topics, where `names` puts it, with the topic's QoS or another.
  Reader(const Participant& participant, const TopicNames& names, const Topic<T>& topic)
      : Reader(participant, names.dds_name(topic.name), topic.qos) {}
  Reader(const Participant& participant, const TopicNames& names, const Topic<T>& topic, const QosProfile& qos)
      : Reader(participant, names.dds_name(topic.name), qos) {}

  // Every message received and not taken yet, oldest first. Notices without
  // data (a writer gone) are dropped.
  [[nodiscard]] std::vector<Sample<T>> take() {
    std::vector<Sample<T>> out;
    constexpr std::size_t batch_size = 32;
    for (;;) {
      std::array<Sample<T>, batch_size> batch;
      std::array<void*, batch_size> buffers;
      std::array<dds_sample_info_t, batch_size> infos;
      for (std::size_t i = 0; i < batch_size; ++i) buffers[i] = batch[i].get();
      const std::size_t n = detail::take(reader_.get(), buffers.data(), infos.data(), batch_size);
      for (std::size_t i = 0; i < n; ++i)
        if (infos[i].valid_data) out.push_back(std::move(batch[i]));
      if (n < batch_size) return out;
    }
  }

  // Waits until there is something to take, or the timeout passes. True
  // when there is; take() may still return nothing if it was only a notice.
  [[nodiscard]] bool wait(std::chrono::nanoseconds timeout) const { return data_.wait(timeout); }

  [[nodiscard]] std::size_t matched_writers() const { return detail::matched(reader_.get(), false); }
  [[nodiscard]] bool wait_for_writers(std::size_t count, std::chrono::nanoseconds timeout) {
    return detail::wait_matched(*participant_, reader_.get(), false, count, timeout);
  }
  [[nodiscard]] const std::string& topic_name() const { return name_; }

 private:
  std::string name_;
  Entity topic_;
  Entity reader_;
  detail::DataWait data_;
  const Participant* participant_;
};

template <Message T>
Reader(const Participant&, const TopicNames&, const Topic<T>&) -> Reader<T>;
template <Message T>
Reader(const Participant&, const TopicNames&, const Topic<T>&, const QosProfile&) -> Reader<T>;

}  // namespace mba::net
