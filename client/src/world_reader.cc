// Client::ReadWorld and Client::WatchWorld: readers of the transient-local world topic.

#include <atomic>
#include <thread>

#include "client/dds/topics.h"
#include "client/src/client_impl.h"
#include "client/src/world_cache.h"

namespace sherlock::client {
namespace {

Error ToError(const Status& s) { return Error{static_cast<int>(s.code()), s.message()}; }

// A world reader with a waitset that wakes on data or on `guard`.
struct WorldEndpoint {
  dds::Entity topic;
  dds::Endpoint reader;
  dds::Entity waitset, condition, guard;
};

Expected<std::unique_ptr<WorldEndpoint>> OpenWorld(dds_entity_t participant) {
  auto e = std::make_unique<WorldEndpoint>();
  auto topic = dds::CreateTopic(participant, &sherlock_wire_WorldObject_desc, dds::kWorldTopic);
  if (!topic.ok()) return ToError(topic.status());
  e->topic = std::move(topic).value();
  auto reader = dds::CreateReader(participant, e->topic.get(), dds::TopicKind::kWorld);
  if (!reader.ok()) return ToError(reader.status());
  e->reader = std::move(reader).value();
  e->waitset = dds::Entity(dds_create_waitset(participant));
  e->condition = dds::Entity(dds_create_readcondition(e->reader.get(), DDS_ANY_STATE));
  e->guard = dds::Entity(dds_create_guardcondition(participant));
  dds_waitset_attach(e->waitset.get(), e->condition.get(), 0);
  dds_waitset_attach(e->waitset.get(), e->guard.get(), 1);
  return e;
}

}  // namespace

struct WorldWatch::Impl {
  std::unique_ptr<WorldEndpoint> endpoint;
  std::atomic<bool> stopping{false};
  std::thread thread;
};

WorldWatch::WorldWatch(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

WorldWatch::~WorldWatch() {
  impl_->stopping = true;
  dds_set_guardcondition(impl_->endpoint->guard.get(), true);
  if (impl_->thread.joinable()) impl_->thread.join();
}

Expected<std::vector<WorldObject>> Client::ReadWorld(std::chrono::milliseconds timeout) {
  auto opened = OpenWorld(impl_->participant.get());
  if (!opened.ok()) return opened.error();
  WorldEndpoint& e = *opened.value();
  internal::WorldCache cache;
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (true) {
    if (!cache.Drain(e.reader.get(), nullptr)) {
      return Error{static_cast<int>(StatusCode::kInternal), "the world reader was deleted"};
    }
    if (cache.complete()) return cache.Objects();
    const auto left = give_up - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) {
      return Error{static_cast<int>(StatusCode::kDeadlineExceeded),
                   "the world state did not arrive in full within " +
                       std::to_string(timeout.count()) + " ms"};
    }
    dds_waitset_wait(e.waitset.get(), nullptr, 0,
                     std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
  }
}

Expected<std::unique_ptr<WorldWatch>> Client::WatchWorld(
    std::function<void(const WorldChange&)> on_change) {
  auto opened = OpenWorld(impl_->participant.get());
  if (!opened.ok()) return opened.error();
  auto impl = std::make_unique<WorldWatch::Impl>();
  impl->endpoint = std::move(opened.value());
  WorldWatch::Impl* raw = impl.get();
  impl->thread = std::thread([raw, on_change = std::move(on_change)] {
    internal::WorldCache cache;
    while (!raw->stopping) {
      if (!cache.Drain(raw->endpoint->reader.get(), on_change)) return;
      dds_waitset_wait(raw->endpoint->waitset.get(), nullptr, 0, DDS_MSECS(200));
    }
  });
  return std::make_unique<WorldWatch>(std::move(impl));
}

}  // namespace sherlock::client
