#include "server/service/world_publisher.h"

#include <cmath>
#include <set>

#include "client/dds/dds_status.h"
#include "client/dds/topics.h"
#include "client/dds/wire_text.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock {
namespace {

constexpr uint32_t kHeaderSlot = 0;
constexpr int64_t kRefreshNs = 1'000'000'000;  // last_seen alone is republished once a second
constexpr double kMoveM = 0.005;

// What a reader sees of an object, to tell whether it must be rewritten.
bool SameForReaders(const WorldObjectData& a, const WorldObjectData& b) {
  if (a.present != b.present || a.object.class_name != b.object.class_name ||
      std::abs(a.object.confidence - b.object.confidence) > 0.01 ||
      a.object.pose_world.has_value() != b.object.pose_world.has_value() ||
      a.object.annotations.size() != b.object.annotations.size()) {
    return false;
  }
  if (a.object.pose_world) {
    const auto& p = *a.object.pose_world;
    const auto& q = *b.object.pose_world;
    if (p.size() != q.size()) return false;
    double d2 = 0;
    for (size_t i = 0; i < 3 && i < p.size(); ++i) d2 += (p[i] - q[i]) * (p[i] - q[i]);
    if (d2 > kMoveM * kMoveM) return false;
  }
  for (size_t i = 0; i < a.object.annotations.size(); ++i) {
    const auto& x = a.object.annotations[i];
    const auto& y = b.object.annotations[i];
    if (x.name != y.name || x.value != y.value) return false;
  }
  return b.last_seen_ns - a.last_seen_ns < kRefreshNs;
}

}  // namespace

struct WorldPublisher::Impl {
  dds::Entity topic;
  dds::Endpoint writer;
  std::map<std::string, uint32_t> slot_of_id;
  std::map<std::string, WorldObjectData> written;  // as last written, by id
  std::set<uint32_t> free_slots;
  uint32_t next_slot = kHeaderSlot + 1;

  uint32_t TakeSlot() {
    if (!free_slots.empty()) {
      const uint32_t s = *free_slots.begin();
      free_slots.erase(free_slots.begin());
      return s;
    }
    return next_slot++;
  }

  Status Write(uint32_t slot, const WorldObjectData* d, uint32_t world_size, uint64_t version) {
    std::vector<sherlock_wire_AnnotationValue> annotations;
    auto w = std::make_unique<sherlock_wire_WorldObject>();
    w->protocol_version = sherlock_wire_kProtocolVersion;
    w->slot = slot;
    w->world_size = world_size;
    w->world_version = version;
    if (d != nullptr) {
      const AnswerObjectData& o = d->object;
      dds::CopyText(w->id, o.id);
      w->present = d->present;
      dds::CopyText(w->class_name, o.class_name);
      w->confidence = o.confidence;
      w->has_pose = o.pose_world.has_value() && o.pose_world->size() == 7;
      if (w->has_pose) {
        const auto& p = *o.pose_world;
        w->pose_world = {p[0], p[1], p[2], p[3], p[4], p[5], p[6]};
      }
      w->last_seen_ns = static_cast<uint64_t>(d->last_seen_ns);
      const size_t n = std::min<size_t>(o.annotations.size(), 256);
      annotations.resize(n);
      for (size_t i = 0; i < n; ++i) {
        dds::CopyText(annotations[i].name, o.annotations[i].name);
        dds::CopyText(annotations[i].value, o.annotations[i].value);
        annotations[i].confidence = o.annotations[i].confidence;
      }
      w->annotations._maximum = w->annotations._length = static_cast<uint32_t>(n);
      w->annotations._buffer = annotations.data();
      w->annotations._release = false;
    }
    return dds::FromDds(dds_write(writer.get(), w.get()),
                        "write world slot " + std::to_string(slot));
  }

  Status Dispose(uint32_t slot) {
    auto w = std::make_unique<sherlock_wire_WorldObject>();
    w->slot = slot;
    // Dispose tells live readers the object is gone; unregister drops the instance from the
    // writer's history, so late joiners never see it.
    SHERLOCK_RETURN_IF_ERROR(dds::FromDds(dds_dispose(writer.get(), w.get()),
                                          "dispose world slot " + std::to_string(slot)));
    return dds::FromDds(dds_unregister_instance(writer.get(), w.get()),
                        "unregister world slot " + std::to_string(slot));
  }
};

WorldPublisher::WorldPublisher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WorldPublisher::~WorldPublisher() = default;

Result<std::unique_ptr<WorldPublisher>> WorldPublisher::Create(int participant) {
  auto impl = std::make_unique<Impl>();
  SHERLOCK_ASSIGN_OR_RETURN(
      impl->topic,
      dds::CreateTopic(participant, &sherlock_wire_WorldObject_desc, dds::kWorldTopic));
  SHERLOCK_ASSIGN_OR_RETURN(
      impl->writer, dds::CreateWriter(participant, impl->topic.get(), dds::TopicKind::kWorld));
  auto publisher = std::unique_ptr<WorldPublisher>(new WorldPublisher(std::move(impl)));
  // The empty world's header, so that a reader can tell "nothing believed" from "not yet read".
  SHERLOCK_RETURN_IF_ERROR(publisher->impl_->Write(kHeaderSlot, nullptr, 0, 0));
  return publisher;
}

Status WorldPublisher::Publish(const std::vector<WorldObjectData>& objects, uint64_t version) {
  Impl& d = *impl_;
  bool changed = false;
  std::set<std::string> now;
  for (const auto& o : objects) now.insert(o.object.id);
  for (auto it = d.slot_of_id.begin(); it != d.slot_of_id.end();) {
    if (now.count(it->first) != 0) {
      ++it;
      continue;
    }
    SHERLOCK_RETURN_IF_ERROR(d.Dispose(it->second));
    ++samples_written_;
    d.free_slots.insert(it->second);
    d.written.erase(it->first);
    it = d.slot_of_id.erase(it);
    changed = true;
  }
  const auto size = static_cast<uint32_t>(objects.size());
  for (const auto& o : objects) {
    auto [it, added] = d.slot_of_id.try_emplace(o.object.id, 0);
    if (added) it->second = d.TakeSlot();
    auto last = d.written.find(o.object.id);
    if (!added && last != d.written.end() && SameForReaders(last->second, o)) continue;
    SHERLOCK_RETURN_IF_ERROR(d.Write(it->second, &o, size, version));
    ++samples_written_;
    d.written[o.object.id] = o;
    changed = true;
  }
  if (!changed) return Status::Ok();
  ++samples_written_;
  return d.Write(kHeaderSlot, nullptr, size, version);
}

std::map<std::string, uint32_t> WorldPublisher::slots() const { return impl_->slot_of_id; }

}  // namespace sherlock
