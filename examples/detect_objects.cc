// Asks a running sherlockd for the yellow objects it sees and prints them: a starting point to
// copy. Errors come back as values (no exceptions); the exit code says what happened:
//   0 objects found, 1 nothing matched (the daemon says why), 2 the query failed, 3 unreachable.
//
//   detect_objects                          # (an object (color yellow))
//   detect_objects '(an object (shape box))'
// DDS domain: $SHERLOCK_DDS_DOMAIN, else 0 (loopback only).

#include <chrono>
#include <cstdio>
#include <string>

#include "sherlock/client.h"

int main(int argc, char** argv) {
  using namespace std::chrono_literals;
  const std::string description = argc > 1 ? argv[1] : "(an object (color yellow))";

  sherlock::client::ClientOptions options;
  options.discovery_timeout = 2s;
  auto connected = sherlock::client::Client::Connect(options);
  if (!connected.ok()) {
    std::printf("sherlockd unreachable: %s\n", connected.error().message.c_str());
    return 3;
  }
  sherlock::client::Client& client = *connected.value();

  const sherlock::client::QueryResult answer = client.Detect(description, 2s);
  if (!answer.ok()) {
    std::printf("query failed (code %d): %s\n", answer.status_code, answer.status_message.c_str());
    return 2;
  }
  if (answer.objects.empty()) {
    std::printf("nothing matched: %s\n", answer.status_message.c_str());
    return 1;
  }
  for (const auto& object : answer.objects) {
    std::printf("#%s %s (confidence %.2f)", object.id.c_str(), object.class_name.c_str(),
                object.confidence);
    if (object.pose_world) {
      std::printf(" at (%.3f, %.3f, %.3f) m", object.pose_world->x, object.pose_world->y,
                  object.pose_world->z);
    }
    std::printf("\n");
    for (const auto& a : object.annotations) {
      std::printf("    %s = %s (%.2f)\n", a.name.c_str(), a.value.c_str(), a.confidence);
    }
  }
  return 0;
}
