#pragma once

// The client side of the integration tests: a connected client on a test's own DDS domain.

#include <memory>

#include "sherlock/client.h"

namespace sherlock::testing {

/// A client on `domain` that waits up to Scaled(20 s) for the daemon; null (with a test failure
/// naming the error) when it cannot connect.
std::unique_ptr<client::Client> Connect(int domain);

}  // namespace sherlock::testing
