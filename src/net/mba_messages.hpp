#pragma once

// MBA's own message types (src/net/idl/mba_msgs.idl) under short C++ names.
#include "net/idl/mba_msgs.h"
#include "net/message.hpp"

namespace mba::net::msgs {

using UserRequest = mba_msgs_msg_dds__UserRequest_;
using RequestAnswer = mba_msgs_msg_dds__RequestAnswer_;
using TaskEvent = mba_msgs_msg_dds__TaskEvent_;
using Decision = mba_msgs_msg_dds__Decision_;
using PlanningRequest = mba_msgs_msg_dds__PlanningRequest_;
using PlanningResult = mba_msgs_msg_dds__PlanningResult_;

}  // namespace mba::net::msgs

namespace mba::net {

template <>
struct MessageDescriptor<msgs::UserRequest> {
  static constexpr const dds_topic_descriptor_t* value = &mba_msgs_msg_dds__UserRequest__desc;
};
template <>
struct MessageDescriptor<msgs::RequestAnswer> {
  static constexpr const dds_topic_descriptor_t* value = &mba_msgs_msg_dds__RequestAnswer__desc;
};
template <>
struct MessageDescriptor<msgs::TaskEvent> {
  static constexpr const dds_topic_descriptor_t* value = &mba_msgs_msg_dds__TaskEvent__desc;
};
template <>
struct MessageDescriptor<msgs::Decision> {
  static constexpr const dds_topic_descriptor_t* value = &mba_msgs_msg_dds__Decision__desc;
};
template <>
struct MessageDescriptor<msgs::PlanningRequest> {
  static constexpr const dds_topic_descriptor_t* value = &mba_msgs_msg_dds__PlanningRequest__desc;
};
template <>
struct MessageDescriptor<msgs::PlanningResult> {
  static constexpr const dds_topic_descriptor_t* value = &mba_msgs_msg_dds__PlanningResult__desc;
};

}  // namespace mba::net
