#pragma once

#include <string>
#include <vector>

#include "engine/base/result.h"

namespace sherlock {

/// Where frames come from.
struct SourceConfig {
  /// scene (built-in synthetic scene), pcd, robosherlock (a folder like the sample), tum, dds
  /// (the Frame topic). Default: scene.
  std::string type = "scene";
  /// Built-in scene name, for type scene. Default: breakfast.
  std::string scene = "breakfast";
  /// File or folder, for pcd, robosherlock and tum. Default: empty.
  std::string path;
  /// Seed of the synthetic sensor noise. Default: 1.
  int seed = 1;
  /// Frames rendered once and replayed in a loop for a static scene, for type scene. Default: 8.
  int cached_frames = 8;
  /// For type dds: take only frames whose sensor_id is this; empty takes every sensor's.
  /// Default: empty.
  std::string sensor_id;
};

struct QueryConfig {
  /// Threads answering queries. Default: 4.
  int workers = 4;
  /// Added to sherlockd's nice value for the query workers, 0 to 19 (QueryServiceOptions::
  /// worker_nice). Default: 0.
  int nice = 0;
  /// While a flood of queries makes the continuous loop late, queries are answered by
  /// SCHED_IDLE workers only (LoopShare), until this many periods in a row were on time without
  /// a flood; 0 to 100000, 0 turns the policy off. Default: 30 (LoopShare::kDefaultCalmPeriods).
  int loop_calm_periods = 30;
  /// Queries waiting for a worker before new ones are answered "busy". Default: 256.
  int max_queued = 256;
  /// Deadline of a query that gives none, in ms. Default: 5000.
  int default_deadline_ms = 5000;
  /// Plans kept for repeated detect and count queries (PlanCache), 0 to 100000; 0 plans every
  /// query. Default: 256.
  int plan_cache = 256;
};

struct DdsConfig {
  /// DDS domain id. Default: 0.
  int domain = 0;
  /// Cyclone XML file; empty means the built-in loopback-only configuration. Default: empty.
  std::string config_file;
};

/// sherlockd's configuration (config/sherlockd.yaml documents every key).
struct DaemonConfig {
  SourceConfig source;
  /// Continuous pipeline: a name under config/pipelines or a path. Default: continuous.
  std::string pipeline = "continuous";
  /// Rate of the continuous loop in Hz, 0.1 to 30. Default: 10.
  double rate_hz = 10.0;
  /// Budget of each annotator in ms; past it the annotator is told to stop. Default: 200.
  int annotator_timeout_ms = 200;
  /// Robot description: a name under config/robots or a path. Default: pr2.
  std::string robot = "pr2";
  /// Semantic map file (relative to the config folder): the continuous pipeline's Location and
  /// RegionFilter read it, and its regions are the belief state's region of interest unless the
  /// belief section lists its own. Empty: for a built-in scene its own map
  /// (maps/<scene>.yaml) when there is one, else the pipeline's own. Default: empty.
  std::string semantic_map;
  /// Ontology files for the knowledge base; empty for the built-in set. Default: empty.
  std::vector<std::string> knowledge_base;
  /// Folder for the persisted belief state; empty disables persistence. Default: empty.
  std::string persistence_dir;
  QueryConfig queries;
  DdsConfig dds;
  /// Registers the test-only FaultInjection annotator; set by sherlockd --enable-test-faults,
  /// never from the YAML file. Default: false.
  bool test_faults = false;
  /// The `belief:` section as YAML text, parsed by the belief state's own options. Default: "".
  std::string belief_yaml;
};

/// Parses the YAML text of a config; errors name `source` (the file), the key and what is wrong.
Result<DaemonConfig> ParseDaemonConfig(const std::string& yaml_text, const std::string& source);
Result<DaemonConfig> LoadDaemonConfig(const std::string& path);

}  // namespace sherlock
