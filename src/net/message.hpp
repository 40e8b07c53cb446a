#pragma once

#include <dds/dds.h>

#include <concepts>
#include <string>
#include <string_view>

namespace mba::net {

// The topic descriptor idlc generated for a message type: its DDS type name
// and the program Cyclone's serialiser runs over it. Specialised, with a
// `value`, beside each type's alias (ros_messages.hpp, mba_messages.hpp).
template <class T>
struct MessageDescriptor {};

// A type generated from MBA's IDL files, which readers and writers carry.
template <class T>
concept Message = requires {
  { MessageDescriptor<T>::value } -> std::convertible_to<const dds_topic_descriptor_t*>;
};

template <Message T>
inline constexpr const dds_topic_descriptor_t* descriptor = MessageDescriptor<T>::value;

// The type's name on the wire, e.g. "geometry_msgs::msg::dds_::Twist_".
template <Message T>
[[nodiscard]] std::string_view type_name() {
  return descriptor<T>->m_typename;
}

// The name ROS 2 users know a type by: "geometry_msgs::msg::dds_::Twist_"
// is "geometry_msgs/msg/Twist". Other names come back unchanged.
[[nodiscard]] std::string ros_type_name(std::string_view dds_type_name);

}  // namespace mba::net
