#pragma once

#include <dds/dds.h>

#include <utility>

namespace mba::net {

// Owns one Cyclone DDS entity (domain, participant, topic, reader, writer,
// waitset ...) and deletes it, with its children, when it goes. Move-only:
// an entity has one owner.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  ~Entity() { reset(); }

  [[nodiscard]] dds_entity_t get() const { return handle_; }
  [[nodiscard]] explicit operator bool() const { return handle_ > 0; }

 private:
  // A parent deleted first has deleted this entity already; Cyclone's
  // handles are checked, so deleting it again is a harmless error.
  void reset() noexcept {
    if (handle_ > 0) (void)dds_delete(handle_);
    handle_ = 0;
  }

  dds_entity_t handle_ = 0;
};

}  // namespace mba::net
