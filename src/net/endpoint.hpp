#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

#include "net/entity.hpp"
#include "net/participant.hpp"
#include "net/qos.hpp"

// What Writer<T> and Reader<T> share, once, outside their templates.
namespace mba::net::detail {

[[nodiscard]] Entity create_topic(const Participant& participant, const dds_topic_descriptor_t& type,
                                  const std::string& dds_topic);
[[nodiscard]] Entity create_writer(const Participant& participant, const Entity& topic, const QosProfile& qos,
                                   std::string_view dds_topic);
[[nodiscard]] Entity create_reader(const Participant& participant, const Entity& topic, const QosProfile& qos,
                                   std::string_view dds_topic);

// False when a reliable writer's history stayed full for its blocking time.
[[nodiscard]] bool write(dds_entity_t writer, const void* sample, std::string_view dds_topic);

// Waits until every matched reliable reader has acknowledged what the
// writer sent; false when the timeout passed first.
[[nodiscard]] bool wait_for_acks(dds_entity_t writer, std::chrono::nanoseconds timeout, std::string_view dds_topic);

// How many readers a writer matches (writer side) or writers a reader does.
[[nodiscard]] std::size_t matched(dds_entity_t endpoint, bool writer_side);
// Waits until at least `count` match, or the timeout passes; true if they do.
[[nodiscard]] bool wait_matched(const Participant& participant, dds_entity_t endpoint, bool writer_side,
                                std::size_t count, std::chrono::nanoseconds timeout);

// Takes up to `count` samples into application memory (`buffers`, zeroed or
// earlier samples); returns how many, valid or not (see `infos`).
[[nodiscard]] std::size_t take(dds_entity_t reader, void** buffers, dds_sample_info_t* infos, std::size_t count);

// Wakes a reader's owner when samples are there: a waitset on a read
// condition, which stays triggered while any sample is left to take.
class DataWait {
 public:
  DataWait(const Participant& participant, const Entity& reader);
  [[nodiscard]] bool wait(std::chrono::nanoseconds timeout) const;

 private:
  Entity waitset_;  // the read condition is the reader's child and goes with it
};

}  // namespace mba::net::detail
