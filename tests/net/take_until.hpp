#pragma once

#include <chrono>
#include <cstddef>
#include <vector>

#include "net/reader.hpp"

namespace mba::net::test {

// Takes until `count` messages have come or `timeout` has passed.
template <Message T>
std::vector<Sample<T>> take_until(Reader<T>& reader, std::size_t count, std::chrono::milliseconds timeout) {
  std::vector<Sample<T>> got;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    (void)reader.wait(std::chrono::milliseconds{10});
    for (auto& s : reader.take()) got.push_back(std::move(s));
  }
  return got;
}

}  // namespace mba::net::test
