#pragma once

#include <optional>
#include <string>

#include "motivations/request_inbox.hpp"
#include "net/mba_messages.hpp"
#include "net/sample.hpp"

namespace mba {

// What a msgs::UserRequest asks, or why it cannot be read: a missing field
// or a bad value. What is checked here needs nothing but the message; the
// world (waypoints, the time now, earlier ids) is Obey's to check.
struct ReadRequest {
  std::optional<IncomingRequest> request;
  std::string refusal;  // when there is no request
};

// Longest text a field may hold: a refusal quotes what it was sent, and a
// name longer than this is no waypoint or request id anyone types.
inline constexpr std::size_t kMaxRequestText = 256;
// Times and durations beyond this (about 31 years) are refused rather than
// converted, where microseconds of mission time could overflow.
inline constexpr double kMaxRequestSeconds = 1e9;

[[nodiscard]] ReadRequest read_request(const net::msgs::UserRequest& message);
// The message of a request, as `mba request` sends it: the fields that do
// not apply to its kind empty, or NaN for doubles.
[[nodiscard]] net::Sample<net::msgs::UserRequest> request_message(const IncomingRequest& request);

[[nodiscard]] net::Sample<net::msgs::RequestAnswer> answer_message(const RequestAnswer& answer);
[[nodiscard]] RequestAnswer read_answer(const net::msgs::RequestAnswer& message);

}  // namespace mba
