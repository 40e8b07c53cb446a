#pragma once

#include <dds/dds.h>

#include "net/message.hpp"

namespace mba::net {

// One message that owns what its strings and sequences point to, and frees
// it as Cyclone allocated it (dds_free), whoever filled it: the conversions
// and net/fields.hpp, or a Reader taking it off the network. Move-only,
// like the memory it owns.
template <Message T>
class Sample {
 public:
  Sample() noexcept : value_{} {}
  Sample(Sample&& other) noexcept : value_(other.value_) { other.value_ = T{}; }
  Sample& operator=(Sample&& other) noexcept {
    if (this != &other) {
      release();
      value_ = other.value_;
      other.value_ = T{};
    }
    return *this;
  }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  ~Sample() { release(); }

  [[nodiscard]] T& operator*() noexcept { return value_; }
  [[nodiscard]] const T& operator*() const noexcept { return value_; }
  [[nodiscard]] T* operator->() noexcept { return &value_; }
  [[nodiscard]] const T* operator->() const noexcept { return &value_; }
  [[nodiscard]] T* get() noexcept { return &value_; }
  [[nodiscard]] const T* get() const noexcept { return &value_; }

 private:
  // The generated types are plain C structs: a bitwise copy moves one, and
  // the descriptor's program knows which members to free.
  void release() noexcept {
    dds_sample_free(&value_, descriptor<T>, DDS_FREE_CONTENTS);
    value_ = T{};
  }

  T value_;
};

}  // namespace mba::net
