#pragma once

/// Sherlock's client library: ask a running sherlockd perception questions over DDS.
/// Standard C++ only; no DDS, PCL or OpenCV types appear here.
///
///   sherlock::client::ClientOptions options;          // loopback DDS, domain 0 by default
///   auto client = sherlock::client::Client::Connect(options);
///   if (!client.ok()) { /* client.error().message says why */ }
///   auto answer = client.value()->Query("(detect (an object (color green)))");
///   for (const auto& object : answer.objects) { /* object.id, object.annotations, ... */ }

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sherlock/expected.h"

namespace sherlock::client {

/// Pose of an object in the world frame: metres and a unit quaternion.
struct Pose {
  double x = 0, y = 0, z = 0;
  double qx = 0, qy = 0, qz = 0, qw = 1;
};

/// One annotation of an object: "SemanticColor.color" = "green" with its confidence in [0, 1].
struct Annotation {
  std::string name;
  std::string value;
  double confidence = 1.0;
};

/// One object that answers a query. `id` is the `#uid` that inspect and track take.
struct ObjectAnswer {
  std::string id;
  std::string class_name;
  double confidence = 0.0;
  std::optional<Pose> pose_world;
  std::vector<Annotation> annotations;
  std::vector<Annotation> inspected;  // for inspect: the attributes asked for

  /// The value of annotation `name`, or nullopt.
  std::optional<std::string> Value(const std::string& name) const;
};

/// The whole answer to a query: the objects (ranked by confidence) and the final status.
/// status_code is 0 when the query was served (even with no objects: then status_message says
/// why nothing matched); other codes are those of sherlock::StatusCode (engine/base/status.h).
struct QueryResult {
  std::vector<ObjectAnswer> objects;
  int status_code = 0;
  std::string status_message;
  std::uint64_t query_id = 0;

  bool ok() const { return status_code == 0; }
};

/// The daemon's health, from its Status topic.
struct Health {
  double loop_rate_hz = 0;
  double target_rate_hz = 0;
  std::uint64_t frames_skipped = 0;
  std::uint64_t queue_depth = 0;
  std::string source_state;
  double latest_frame_age_s = -1;
  std::vector<std::pair<std::string, double>> annotator_median_ms;
};

struct ClientOptions {
  /// DDS domain. Default: $SHERLOCK_DDS_DOMAIN, else 0.
  std::optional<std::uint32_t> domain_id;
  /// Cyclone XML configuration. Default: empty, meaning loopback only (127.0.0.1, no multicast).
  std::string dds_config_xml;
  /// How long Connect() waits to discover a sherlockd. Default: 3 s.
  std::chrono::milliseconds discovery_timeout{3000};
  /// Identifies this client in queries and answers. Default: empty, meaning a unique one.
  std::string client_id;
};

/// A connection to sherlockd.
/// Thread-safety: every method may be called from any thread; answers are delivered to callbacks
/// on the client's own reader thread (do not block in them).
class Client {
 public:
  /// Creates the DDS entities and waits until a sherlockd is discovered.
  static Expected<std::unique_ptr<Client>> Connect(const ClientOptions& options = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  /// Sends a query and waits for its final answer or the timeout (then status_code is
  /// kDeadlineExceeded, 6). A malformed query comes back with the daemon's line/column error.
  QueryResult Query(const std::string& text,
                    std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

  /// (detect <description>), e.g. Detect("(an object (color green))").
  QueryResult Detect(const std::string& description,
                     std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  /// (inspect #id :k1 :k2), e.g. Inspect("obj-3", {"pose", "volume"}).
  QueryResult Inspect(const std::string& object_id, const std::vector<std::string>& keywords,
                      std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

  /// Sends a query without waiting: `on_object` runs for each object as it arrives, `on_done`
  /// once with the final result (also on timeout). Returns the query id.
  std::uint64_t QueryAsync(const std::string& text,
                           std::function<void(const ObjectAnswer&)> on_object,
                           std::function<void(const QueryResult&)> on_done,
                           std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

  /// The daemon's latest health report (it publishes one a second), waiting up to `timeout`.
  Expected<Health> ReadHealth(std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));

  const std::string& client_id() const;

 private:
  struct Impl;
  explicit Client(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sherlock::client
