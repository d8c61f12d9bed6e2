#pragma once

// The client side of the integration tests: a connected client on a test's own DDS domain.

#include <memory>
#include <string>

#include "sherlock/client.h"

namespace sherlock::testing {

/// A client on `domain` that waits up to Scaled(20 s) for the daemon; null (with a test failure
/// naming the error) when it cannot connect.
std::unique_ptr<client::Client> Connect(int domain);

/// The status message and "#id (class) at x y z" of every answer, for failure messages.
std::string Describe(const client::QueryResult& r);

}  // namespace sherlock::testing
