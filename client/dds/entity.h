#pragma once

#include <dds/dds.h>

#include <utility>

namespace sherlock::dds {

/// Owns one DDS entity (participant, topic, reader, writer, waitset, condition). Move-only; the
/// destructor deletes the entity (and so its children) and never throws.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { Reset(); }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      Reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }
  void Reset() {
    if (handle_ > 0) dds_delete(handle_);  // the return code is of no use to a destructor
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

}  // namespace sherlock::dds
