#pragma once

// What a running sherlockd believes, as the hardening tests read it before and after a fault.

#include <chrono>
#include <set>
#include <string>

namespace sherlock::testing {

/// Ids of the objects the daemon on `domain` answers "(detect (an object))" with; empty if it
/// does not answer (yet).
std::set<std::string> BelievedIds(int domain);

/// BelievedIds, asked again until it is not empty or `limit` has passed.
std::set<std::string> WaitForBelievedIds(int domain, std::chrono::seconds limit);

/// The object count of the newest "sherlockd: serving on ...; N objects believed" line: what the
/// daemon restored from disk before its first frame. -1 when there is no such line.
int RestoredCount(const std::string& output);

}  // namespace sherlock::testing
