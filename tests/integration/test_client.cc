#include "test_client.h"

#include <gtest/gtest.h>

#include "daemon_process.h"

namespace sherlock::testing {

std::unique_ptr<client::Client> Connect(int domain) {
  using namespace std::chrono_literals;
  client::ClientOptions options;
  options.domain_id = domain;
  options.discovery_timeout = Scaled(20s);  // a sanitized daemon starts slower
  auto c = client::Client::Connect(options);
  EXPECT_TRUE(c.ok()) << c.error().message;
  return c.ok() ? std::move(c.value()) : nullptr;
}

std::string Describe(const client::QueryResult& r) {
  std::string out = r.status_message;
  for (const auto& o : r.objects) {
    out += "\n  #" + o.id + " (" + o.class_name + ")";
    if (o.pose_world) {
      out += " at " + std::to_string(o.pose_world->x) + " " + std::to_string(o.pose_world->y) +
             " " + std::to_string(o.pose_world->z);
    }
  }
  return out;
}

}  // namespace sherlock::testing
