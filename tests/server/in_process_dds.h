#pragma once

// What the in-process DDS tests of server/service share: a domain per test, and a handler for
// tests that serve no queries.

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <string>

#include "server/service/query_service.h"

namespace sherlock::testing {

/// A DDS domain for the running test, one of [first, first + count), from its name: tests that
/// ctest runs in parallel, in one binary or in several with ranges apart, never see each other.
/// Ranges: query_service_test 100..199, world_publisher_test 200..224, health_publisher_test
/// 225..229; the integration tests 1..90 (tests/integration/daemon_process.h).
inline uint32_t TestDomainIn(uint32_t first, uint32_t count) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return first + static_cast<uint32_t>(std::hash<std::string>{}(info->name()) % count);
}

/// Finishes every query at once with ok: for a service whose test is about something else.
class NoQueries final : public QueryHandler {
 public:
  void Handle(const IncomingQuery&, AnswerSink& sink) override { sink.Finish(Status::Ok()); }
};

}  // namespace sherlock::testing
