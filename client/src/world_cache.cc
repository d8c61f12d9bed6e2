#include "client/src/world_cache.h"

#include <algorithm>

#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock::client {

std::optional<std::string> WorldObject::Value(const std::string& name) const {
  for (const auto& a : annotations) {
    if (a.name == name) return a.value;
  }
  return std::nullopt;
}

const char* KindName(WorldChange::Kind kind) {
  switch (kind) {
    case WorldChange::Kind::kAdded:
      return "added";
    case WorldChange::Kind::kUpdated:
      return "updated";
    case WorldChange::Kind::kRemoved:
      return "removed";
  }
  return "?";
}

namespace internal {
namespace {

WorldObject FromWire(const sherlock_wire_WorldObject& w) {
  WorldObject o;
  o.id = w.id;
  o.slot = w.slot;
  o.present = w.present;
  o.class_name = w.class_name;
  o.confidence = w.confidence;
  if (w.has_pose) {
    const auto& p = w.pose_world;
    o.pose_world = Pose{p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw};
  }
  o.last_seen_ns = w.last_seen_ns;
  for (uint32_t i = 0; i < w.annotations._length; ++i) {
    const auto& a = w.annotations._buffer[i];
    o.annotations.push_back({a.name, a.value, a.confidence});
  }
  return o;
}

}  // namespace

bool WorldCache::Drain(dds_entity_t reader,
                       const std::function<void(const WorldChange&)>& on_change) {
  constexpr int kBatch = 64;
  while (true) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n < 0) return false;
    if (n == 0) return true;
    std::vector<WorldChange> changes;
    for (int i = 0; i < n; ++i) {
      const dds_sample_info_t& info = infos[i];
      if (!info.valid_data) {  // disposed or unregistered: the object in that slot is gone
        auto s = slot_of_instance_.find(info.instance_handle);
        if (s == slot_of_instance_.end()) continue;
        auto it = by_slot_.find(s->second);
        if (it != by_slot_.end()) {
          changes.push_back({WorldChange::Kind::kRemoved, std::move(it->second)});
          by_slot_.erase(it);
        }
        slot_of_instance_.erase(s);
        continue;
      }
      const auto& w = *static_cast<const sherlock_wire_WorldObject*>(samples[i]);
      slot_of_instance_[info.instance_handle] = w.slot;
      if (w.slot == 0) {  // the header
        have_header_ = true;
        world_size_ = w.world_size;
        continue;
      }
      WorldObject o = FromWire(w);
      auto it = by_slot_.find(w.slot);
      if (it == by_slot_.end()) {
        changes.push_back({WorldChange::Kind::kAdded, o});
        by_slot_.emplace(w.slot, std::move(o));
      } else if (it->second.id != o.id) {  // a reused slot whose disposal we did not see
        changes.push_back({WorldChange::Kind::kRemoved, std::move(it->second)});
        changes.push_back({WorldChange::Kind::kAdded, o});
        it->second = std::move(o);
      } else {
        changes.push_back({WorldChange::Kind::kUpdated, o});
        it->second = std::move(o);
      }
    }
    dds_return_loan(reader, samples, n);
    if (on_change) {
      for (const auto& c : changes) on_change(c);
    }
  }
}

bool WorldCache::complete() const { return have_header_ && by_slot_.size() == world_size_; }

std::vector<WorldObject> WorldCache::Objects() const {
  std::vector<WorldObject> out;
  for (const auto& [slot, o] : by_slot_) out.push_back(o);
  std::sort(out.begin(), out.end(), [](const WorldObject& a, const WorldObject& b) {
    return a.id.size() != b.id.size() ? a.id.size() < b.id.size() : a.id < b.id;
  });
  return out;
}

}  // namespace internal
}  // namespace sherlock::client
