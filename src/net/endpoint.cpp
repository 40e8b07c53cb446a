#include "net/endpoint.hpp"

#include <fmt/format.h>

#include "net/dds_error.hpp"

namespace mba::net::detail {
namespace {

dds_duration_t to_dds(std::chrono::nanoseconds timeout) { return timeout.count() > 0 ? timeout.count() : 0; }

}  // namespace

Entity create_topic(const Participant& participant, const dds_topic_descriptor_t& type, const std::string& dds_topic) {
  return Entity{check(dds_create_topic(participant.handle(), &type, dds_topic.c_str(), nullptr, nullptr),
                      fmt::format("creating DDS topic {} of type {}", dds_topic, type.m_typename))};
}

Entity create_writer(const Participant& participant, const Entity& topic, const QosProfile& qos,
                     std::string_view dds_topic) {
  const Qos q{qos};
  return Entity{check(dds_create_writer(participant.handle(), topic.get(), q.get(), nullptr),
                      fmt::format("creating a writer on {} ({})", dds_topic, describe(qos)))};
}

Entity create_reader(const Participant& participant, const Entity& topic, const QosProfile& qos,
                     std::string_view dds_topic) {
  const Qos q{qos};
  return Entity{check(dds_create_reader(participant.handle(), topic.get(), q.get(), nullptr),
                      fmt::format("creating a reader on {} ({})", dds_topic, describe(qos)))};
}

bool write(dds_entity_t writer, const void* sample, std::string_view dds_topic) {
  const dds_return_t rc = dds_write(writer, sample);
  if (rc == DDS_RETCODE_TIMEOUT) return false;
  check(rc, fmt::format("writing on {}", dds_topic));
  return true;
}

bool wait_for_acks(dds_entity_t writer, std::chrono::nanoseconds timeout, std::string_view dds_topic) {
  const dds_return_t rc = dds_wait_for_acks(writer, to_dds(timeout));
  if (rc == DDS_RETCODE_TIMEOUT) return false;
  check(rc, fmt::format("waiting for acknowledgements on {}", dds_topic));
  return true;
}

std::size_t matched(dds_entity_t endpoint, bool writer_side) {
  if (writer_side) {
    dds_publication_matched_status_t status;
    check(dds_get_publication_matched_status(endpoint, &status), "reading a writer's matches");
    return status.current_count;
  }
  dds_subscription_matched_status_t status;
  check(dds_get_subscription_matched_status(endpoint, &status), "reading a reader's matches");
  return status.current_count;
}

bool wait_matched(const Participant& participant, dds_entity_t endpoint, bool writer_side, std::size_t count,
                  std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // The endpoint's status condition triggers on each change of its matches;
  // reading the status (matched()) resets it, so each wait sleeps until the next.
  const Entity waitset{check(dds_create_waitset(participant.handle()), "creating a waitset")};
  check(dds_set_status_mask(endpoint, writer_side ? DDS_PUBLICATION_MATCHED_STATUS : DDS_SUBSCRIPTION_MATCHED_STATUS),
        "watching an endpoint's matches");
  check(dds_waitset_attach(waitset.get(), endpoint, endpoint), "watching an endpoint's matches");
  while (matched(endpoint, writer_side) < count) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return false;
    check(dds_waitset_wait(waitset.get(), nullptr, 0, to_dds(left)), "waiting for matches");
  }
  return true;
}

std::size_t take(dds_entity_t reader, void** buffers, dds_sample_info_t* infos, std::size_t count) {
  return static_cast<std::size_t>(
      check(dds_take(reader, buffers, infos, count, static_cast<std::uint32_t>(count)), "taking samples"));
}

DataWait::DataWait(const Participant& participant, const Entity& reader)
    : waitset_(check(dds_create_waitset(participant.handle()), "creating a waitset")) {
  const dds_entity_t condition =
      check(dds_create_readcondition(reader.get(), DDS_ANY_STATE), "creating a read condition");
  check(dds_waitset_attach(waitset_.get(), condition, condition), "watching a reader");
}

bool DataWait::wait(std::chrono::nanoseconds timeout) const {
  return check(dds_waitset_wait(waitset_.get(), nullptr, 0, to_dds(timeout)), "waiting for samples") > 0;
}

}  // namespace mba::net::detail
