#include "believed_objects.h"

#include <cstdlib>
#include <thread>

#include "sherlock/client.h"

namespace sherlock::testing {

using namespace std::chrono_literals;

std::set<std::string> BelievedIds(int domain) {
  client::ClientOptions options;
  options.domain_id = domain;
  options.discovery_timeout = 5s;
  auto c = client::Client::Connect(options);
  if (!c.ok()) return {};
  std::set<std::string> ids;
  for (const auto& o : c.value()->Query("(detect (an object))", 5s).objects) ids.insert(o.id);
  return ids;
}

std::set<std::string> WaitForBelievedIds(int domain, std::chrono::seconds limit) {
  const auto give_up = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < give_up) {
    auto ids = BelievedIds(domain);
    if (!ids.empty()) return ids;
    std::this_thread::sleep_for(200ms);
  }
  return {};
}

int RestoredCount(const std::string& output) {
  const size_t end = output.rfind(" objects believed");
  if (end == std::string::npos) return -1;
  const size_t start = output.rfind(' ', end - 1);
  return std::atoi(output.substr(start + 1, end - start - 1).c_str());
}

}  // namespace sherlock::testing
