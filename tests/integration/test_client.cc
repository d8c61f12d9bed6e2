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

}  // namespace sherlock::testing
