#pragma once

#include <cstdint>

// Every test that opens a participant has a DDS domain id of its own, on the
// loopback configuration (multicast off, 127.0.0.1 the only peer): tests
// running in parallel, and anything else on the machine, never hear each
// other. They are all listed here so that none is used twice; the net tests
// use 120-160 and nothing else does.
namespace mba::net::test_domain {

// 120-139: the type layout tests, one per message type (type_layout_test.cpp).
inline constexpr std::uint32_t layout_first = 120;

// Publish/subscribe in one process (loopback_test.cpp).
inline constexpr std::uint32_t sensor_data = 140;
inline constexpr std::uint32_t reliable = 141;
inline constexpr std::uint32_t clock = 142;
inline constexpr std::uint32_t latched = 143;
inline constexpr std::uint32_t monitor = 144;
inline constexpr std::uint32_t incompatible = 145;
inline constexpr std::uint32_t history_depth = 146;
inline constexpr std::uint32_t mba_messages = 147;
inline constexpr std::uint32_t remapped = 148;
inline constexpr std::uint32_t participant_twice = 149;

// Across processes, over UDP on 127.0.0.1 (cross_process_test.cpp).
inline constexpr std::uint32_t across_best_effort = 150;
inline constexpr std::uint32_t across_reliable = 151;

// `mba echo` as a user runs it (echo_command_test.cpp).
inline constexpr std::uint32_t echo_twist = 155;
inline constexpr std::uint32_t echo_environment = 156;
inline constexpr std::uint32_t echo_timeout = 157;

}  // namespace mba::net::test_domain
