#include "server/service/world_publisher.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

#include "server/service/query_service.h"
#include "sherlock/client.h"
#include "tests/server/in_process_dds.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;

uint32_t TestDomain() { return testing::TestDomainIn(200, 25); }

using testing::NoQueries;

WorldObjectData Object(const std::string& id, double x, const std::string& color = "red") {
  WorldObjectData d;
  d.object.id = id;
  d.object.class_name = "Cup";
  d.object.confidence = 0.8;
  d.object.pose_world = std::vector<double>{x, 0.5, 0.9, 0, 0, 0, 1};
  d.object.annotations = {{"color", color, 0.9}};
  d.last_seen_ns = 1000;
  return d;
}

// A daemon's DDS side without a daemon: the query service (so that clients connect) and the
// world publisher in its participant.
struct World {
  NoQueries handler;
  std::unique_ptr<QueryService> service;
  std::unique_ptr<WorldPublisher> publisher;
  World() {
    QueryServiceOptions options;
    options.domain_id = TestDomain();
    auto s = QueryService::Create(options, &handler);
    EXPECT_TRUE(s.ok()) << s.status();
    service = std::move(s).value();
    auto p = WorldPublisher::Create(service->participant());
    EXPECT_TRUE(p.ok()) << p.status();
    publisher = std::move(p).value();
  }
};

std::unique_ptr<client::Client> Connect() {
  client::ClientOptions options;
  options.domain_id = TestDomain();
  options.discovery_timeout = 10s;
  auto c = client::Client::Connect(options);
  EXPECT_TRUE(c.ok()) << c.error().message;
  return c.ok() ? std::move(c.value()) : nullptr;
}

std::vector<std::string> Ids(const std::vector<client::WorldObject>& objects) {
  std::vector<std::string> ids;
  for (const auto& o : objects) ids.push_back(o.id);
  return ids;
}

TEST(WorldPublisherTest, ALateReaderSeesTheCurrentWorldOnly) {
  World world;
  ASSERT_TRUE(world.publisher->Publish({Object("obj-1", 0.1), Object("obj-2", 0.2)}, 1).ok());
  ASSERT_TRUE(world.publisher->Publish({Object("obj-2", 0.2)}, 2).ok());
  ASSERT_TRUE(world.publisher->Publish({Object("obj-2", 0.2), Object("obj-10", 0.3)}, 3).ok());
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  auto objects = c->ReadWorld(10s);
  ASSERT_TRUE(objects.ok()) << objects.error().message;
  EXPECT_EQ(Ids(objects.value()), (std::vector<std::string>{"obj-2", "obj-10"}));
  const client::WorldObject& o = objects.value()[1];
  EXPECT_EQ(o.class_name, "Cup");
  ASSERT_TRUE(o.pose_world.has_value());
  EXPECT_DOUBLE_EQ(o.pose_world->x, 0.3);
  EXPECT_EQ(o.Value("color").value_or("?"), "red");
  EXPECT_TRUE(o.present);
}

TEST(WorldPublisherTest, TheSlotOfAGoneObjectIsReused) {
  World world;
  ASSERT_TRUE(world.publisher->Publish({Object("obj-1", 0.1), Object("obj-2", 0.2)}, 1).ok());
  const auto first = world.publisher->slots();
  ASSERT_TRUE(world.publisher->Publish({Object("obj-2", 0.2), Object("obj-3", 0.3)}, 2).ok());
  const auto second = world.publisher->slots();
  EXPECT_EQ(second.at("obj-3"), first.at("obj-1"));
  EXPECT_EQ(second.at("obj-2"), first.at("obj-2"));
  // 100 objects coming and going one at a time never use more than two object slots.
  for (int i = 4; i < 104; ++i) {
    ASSERT_TRUE(
        world.publisher->Publish({Object("obj-2", 0.2), Object("obj-" + std::to_string(i), 0.3)}, i)
            .ok());
  }
  for (const auto& [id, slot] : world.publisher->slots()) EXPECT_LE(slot, 2u) << id;
}

TEST(WorldPublisherTest, AnUnchangedObjectIsNotRewritten) {
  World world;
  ASSERT_TRUE(world.publisher->Publish({Object("obj-1", 0.1)}, 1).ok());
  const uint64_t after_first = world.publisher->samples_written();
  EXPECT_EQ(after_first, 2u);  // the object, then the header
  auto moved_1mm = Object("obj-1", 0.101);
  moved_1mm.last_seen_ns += 100'000'000;
  ASSERT_TRUE(world.publisher->Publish({moved_1mm}, 2).ok());
  EXPECT_EQ(world.publisher->samples_written(), after_first);
  ASSERT_TRUE(world.publisher->Publish({Object("obj-1", 0.1, "green")}, 3).ok());
  EXPECT_EQ(world.publisher->samples_written(), after_first + 2);
}

TEST(WorldPublisherTest, AWatchSeesAddsUpdatesAndRemovals) {
  World world;
  ASSERT_TRUE(world.publisher->Publish({Object("obj-1", 0.1)}, 1).ok());
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::string> seen;
  auto watch = c->WatchWorld([&](const client::WorldChange& change) {
    std::lock_guard lock(mu);
    seen.push_back(std::string(client::KindName(change.kind)) + " " + change.object.id + " " +
                   change.object.Value("color").value_or("?"));
    cv.notify_all();
  });
  ASSERT_TRUE(watch.ok()) << watch.error().message;
  auto wait_for = [&](size_t n) {
    std::unique_lock lock(mu);
    return cv.wait_for(lock, 10s, [&] { return seen.size() >= n; });
  };
  ASSERT_TRUE(wait_for(1));
  ASSERT_TRUE(world.publisher->Publish({Object("obj-1", 0.1, "green")}, 2).ok());
  ASSERT_TRUE(wait_for(2));
  ASSERT_TRUE(world.publisher->Publish({Object("obj-2", 0.4)}, 3).ok());
  ASSERT_TRUE(wait_for(4));
  watch.value().reset();
  std::lock_guard lock(mu);
  EXPECT_EQ(seen, (std::vector<std::string>{"added obj-1 red", "updated obj-1 green",
                                            "removed obj-1 green", "added obj-2 red"}));
}

}  // namespace
}  // namespace sherlock
