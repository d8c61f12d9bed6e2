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

#include "sherlock/annotators.h"
#include "sherlock/expected.h"
#include "sherlock/snapshot.h"
#include "sherlock/types.h"
#include "sherlock/world.h"

namespace sherlock::client {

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
  /// How fresh sherlockd's perception was when it answered: seconds since its latest analysed
  /// frame (-1: none yet, or a daemon that does not say), and whether the answer comes from a
  /// stale belief state (the sensor stalled or its source ended; source_state says which).
  double frame_age_s = -1;
  bool stale = false;
  std::string source_state;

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
  /// Frames kept from the belief state because their hypotheses were cut short (an annotator
  /// overran its budget), and the annotators disabled for overrunning, waiting for a retry.
  std::uint64_t frames_incomplete = 0;
  std::vector<std::string> disabled_annotators;
  /// Whether queries are answered on the daemon's idle-priority workers only, so that the
  /// continuous loop keeps its rate under a flood of queries (README, "Service policies"), and
  /// how many times that began since the daemon started. A daemon older than this field sends
  /// false and 0.
  bool queries_yield_to_loop = false;
  std::uint64_t loop_share_engagements = 0;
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

class Client;

/// A continuous task running in sherlockd (Client::Track). Stop() ends it with (command stop);
/// destroying the task stops it too. REQUIRES: the task is destroyed before its client.
class Task {
 public:
  ~Task();
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  /// The query id that started the task (what `(track (query-id N) (command stop))` names).
  std::uint64_t query_id() const;
  /// Sends (command stop) and waits up to `timeout` for the task's final answer, which it
  /// returns (status_message says why it ended and how many updates it sent).
  QueryResult Stop(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  /// True once the task's final answer has arrived (stopped, refused, or the daemon ended it).
  bool done() const;

  struct Impl;
  explicit Task(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
};

/// A running watch of the world state (Client::WatchWorld); destroying it stops the callbacks.
class WorldWatch {
 public:
  ~WorldWatch();
  WorldWatch(const WorldWatch&) = delete;
  WorldWatch& operator=(const WorldWatch&) = delete;
  struct Impl;
  explicit WorldWatch(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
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

  /// (count (detect <description>)): the objects that match now, e.g.
  /// Count("(an object (type 'Cup'))"). The result's objects are the ones counted.
  QueryResult Count(const std::string& description,
                    std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

  /// (track <target> (command start)): `on_update` runs with the object's pose after every frame
  /// that saw it, until the task is stopped, the daemon ends it, or this client goes away.
  /// `target` is an object id ("obj-3" or "#obj-3") or a description
  /// ("(an object (color green))", whose best match is followed). `on_done` (may be empty) runs
  /// once with the final answer.
  std::unique_ptr<Task> Track(const std::string& target,
                              std::function<void(const ObjectAnswer&)> on_update,
                              std::function<void(const QueryResult&)> on_done = nullptr);

  /// (scan (detect <description>) (command start)): the daemon's continuous loop runs the
  /// pipeline planned for the description until the task is stopped; `on_found` runs once for
  /// each object that comes to match. One scan at a time: a second one's `on_done` gets
  /// kFailedPrecondition naming the first.
  std::unique_ptr<Task> Scan(const std::string& description,
                             std::function<void(const ObjectAnswer&)> on_found,
                             std::function<void(const QueryResult&)> on_done = nullptr);

  /// The daemon's latest health report (it publishes one a second), waiting up to `timeout`.
  Expected<Health> ReadHealth(std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));

  /// The daemon's annotator registry with every descriptor (published once at its start-up),
  /// waiting up to `timeout` for it.
  Expected<AnnotatorCatalog> ReadAnnotators(
      std::chrono::milliseconds timeout = std::chrono::milliseconds(3000));

  /// Asks for the latest analysed frame with its hypotheses and their labels drawn, as PNG,
  /// waiting up to `timeout`. kFailedPrecondition when the daemon has analysed no frame yet.
  Expected<Snapshot> TakeSnapshot(
      std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

  /// The world state as the daemon publishes it now (objects ordered by id), waiting up to
  /// `timeout` for it to arrive in full.
  Expected<std::vector<WorldObject>> ReadWorld(
      std::chrono::milliseconds timeout = std::chrono::milliseconds(3000));

  /// Calls `on_change` for every change of the world (first the world as it stands, as kAdded),
  /// on a thread of the watch, until the returned watch is destroyed.
  /// REQUIRES: the watch is destroyed before this client.
  Expected<std::unique_ptr<WorldWatch>> WatchWorld(
      std::function<void(const WorldChange&)> on_change);

  const std::string& client_id() const;

 private:
  struct Impl;
  explicit Client(std::unique_ptr<Impl> impl);
  std::unique_ptr<Task> StartTask(const std::string& verb, const std::string& target,
                                  std::function<void(const ObjectAnswer&)> on_object,
                                  std::function<void(const QueryResult&)> on_done);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sherlock::client
