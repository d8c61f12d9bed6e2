#include "server/daemon/daemon.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <utility>

#include "annotators/register.h"
#include "client/dds/participant.h"
#include "engine/base/text_file.h"
#include "engine/map/semantic_map.h"
#include "kb/knowledge_base.h"
#include "kb/robot/robot_description.h"
#include "server/common/paths.h"
#include "server/daemon/annotator_publisher.h"
#include "server/daemon/continuous_loop.h"
#include "server/daemon/dds_frame_source.h"
#include "server/daemon/fault_injection.h"
#include "server/daemon/perception_handler.h"
#include "server/daemon/snapshot_image.h"
#include "server/daemon/source_factory.h"
#include "server/daemon/world_objects.h"
#include "server/service/health_publisher.h"
#include "server/service/loop_share.h"
#include "server/service/query_service.h"
#include "server/service/snapshot_service.h"
#include "server/service/world_publisher.h"

namespace sherlock {
namespace {

std::string RobotPath(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  return ConfigDir() + "/robots/" + name + ".yaml";
}

// The semantic map the daemon runs with: the configured file (relative to the config folder), or
// for a built-in scene its own map (config/maps/<scene>.yaml) when there is one; empty: the
// pipeline's own map parameters stay as they are.
std::string SemanticMapPath(const DaemonConfig& config) {
  if (!config.semantic_map.empty()) {
    return config.semantic_map[0] == '/' ? config.semantic_map
                                         : ConfigDir() + "/" + config.semantic_map;
  }
  if (config.source.type != "scene") return "";
  const std::string scene_map = ConfigDir() + "/maps/" + config.source.scene + ".yaml";
  return std::filesystem::exists(scene_map) ? scene_map : "";
}

// Every continuous annotator with a `map` parameter (Location, RegionFilter) reads `map_path`.
void UseSemanticMap(const Registry& registry, const std::string& map_path, PipelineSpec& spec) {
  for (StepSpec& step : spec.steps) {
    const AnnotatorDescriptor* descriptor = registry.Find(step.annotator);
    if (descriptor == nullptr) continue;  // Pipeline::Build names it
    for (const ParameterSpec& parameter : descriptor->parameters) {
      if (parameter.name == "map") step.params["map"] = map_path;
    }
  }
}

}  // namespace

struct Daemon::Impl {
  DaemonConfig config;
  Registry registry;  // the built-in annotators (and FaultInjection with test_faults)
  PipelineSpec continuous_spec;
  std::optional<Pipeline> continuous;
  std::optional<kb::KnowledgeBase> kb;
  std::unique_ptr<kb::Planner> planner;
  std::unique_ptr<kb::Matcher> matcher;
  std::unique_ptr<BeliefState> belief;
  Executor loop_executor{2};
  Executor query_executor{2};
  std::unique_ptr<ContinuousLoop> loop;
  // The loop once made: query threads start before it exists (a Frame-topic source needs the
  // service's participant), so they read this instead of `loop`: a scan query arriving during
  // start-up read the unique_ptr while Start() assigned it (a data race).
  std::atomic<ContinuousLoop*> made_loop{nullptr};
  std::unique_ptr<PerceptionHandler> handler;
  std::optional<LoopShare> loop_share;  // none: the query workers never yield to the loop
  std::unique_ptr<QueryService> service;
  std::unique_ptr<HealthPublisher> health;
  std::unique_ptr<AnnotatorPublisher> annotators;
  std::unique_ptr<SnapshotService> snapshots;
  std::string source_name;
  // Frames that reached the belief state, for tasks that follow every frame.
  std::mutex frame_mu;
  std::condition_variable frame_cv;
  uint64_t frames_consumed = 0;  // guarded by frame_mu
  std::unique_ptr<TaskRegistry> tasks;
  std::mutex world_mu;  // the loop publishes while the destructor may drop the publisher
  std::unique_ptr<WorldPublisher> world;  // guarded by world_mu
  uint64_t world_errors = 0;

  std::mutex latest_mu;
  LatestAnalysis latest;
  uint64_t belief_errors = 0;

  // On the loop's thread after every frame: the belief state's consumers, then durability.
  void Consume(const std::shared_ptr<const Cas>& cas) {
    const UpdateReport update = belief->Update(*cas);
    const Status durable = belief->Acknowledge();
    if (!durable.ok() && belief_errors++ % 100 == 0) {
      std::fprintf(stderr, "sherlockd: persisting the belief state: %s\n",
                   durable.ToString().c_str());
    }
    // Only what is durable is published: a subscriber never sees an object that a restart after
    // SIGKILL would not bring back.
    if (durable.ok()) PublishWorld();
    // The Cas it replaces is freed after the lock, so that a query never waits for its
    // megabytes of views to be unmapped.
    std::shared_ptr<const Cas> replaced;
    {
      std::lock_guard lock(latest_mu);
      replaced = std::exchange(latest.cas, cas);
      latest.assignments = update.assignments;
    }
    {
      std::lock_guard lock(frame_mu);
      ++frames_consumed;
    }
    frame_cv.notify_all();
  }

  // Stale: the source ended or failed, or no frame reached the belief state for max(2 s, four
  // periods) — a stalled sensor; one late frame is not staleness.
  AnswerFreshness Freshness() const {
    AnswerFreshness f;
    const ContinuousLoop* l = made_loop.load();
    if (l == nullptr) {
      f.stale = true;
      f.source_state = "starting";
      return f;
    }
    const LoopFreshness s = l->freshness();
    f.frame_age_s = s.since_latest_frame_s;
    f.source_state = s.source_state;
    const double limit_s = std::max(2.0, 4.0 / config.rate_hz);
    f.stale = s.since_latest_frame_s < 0 || s.since_latest_frame_s > limit_s ||
              s.source_state == "ended" || s.source_state.rfind("error", 0) == 0;
    return f;
  }

  // `sherlock snapshot`: the latest analysed frame with its hypotheses drawn, on the snapshot
  // service's thread (the loop only swaps the shared pointer).
  Result<SnapshotImage> RenderLatest() {
    LatestAnalysis copy;
    {
      std::lock_guard lock(latest_mu);
      copy = latest;
    }
    if (copy.cas == nullptr) return FailedPrecondition("sherlockd has not analysed a frame yet");
    return RenderSnapshot(*copy.cas, copy.assignments);
  }

  uint64_t WaitForFrame(uint64_t seen, std::chrono::milliseconds timeout) {
    std::unique_lock lock(frame_mu);
    frame_cv.wait_for(lock, timeout, [&] { return frames_consumed != seen; });
    return frames_consumed;
  }

  void PublishWorld() {
    const auto snapshot = belief->Snapshot();
    std::lock_guard lock(world_mu);
    if (world == nullptr) return;
    const Status s = world->Publish(WorldObjectsFromSnapshot(*snapshot), snapshot->version());
    if (!s.ok() && world_errors++ % 100 == 0) {
      std::fprintf(stderr, "sherlockd: publishing the world state: %s\n", s.ToString().c_str());
    }
  }
};

Daemon::Daemon(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Result<std::unique_ptr<Daemon>> Daemon::Start(const DaemonConfig& config) {
  auto d = std::make_unique<Impl>();
  d->config = config;
  d->registry = BuiltinRegistry();
  if (config.test_faults) RegisterFaultInjection(d->registry);
  const Registry& registry = d->registry;
  SHERLOCK_ASSIGN_OR_RETURN(d->continuous_spec, LoadPipelineSpec(PipelinePath(config.pipeline)));
  const std::string map_path = SemanticMapPath(config);
  std::optional<SemanticMap> semantic_map;
  if (!map_path.empty()) {
    auto map = LoadSemanticMap(map_path);
    if (!map.ok()) return map.status().WithContext("semantic_map");
    semantic_map = std::move(map).value();
    UseSemanticMap(registry, map_path, d->continuous_spec);
  }
  SHERLOCK_ASSIGN_OR_RETURN(Pipeline pipeline, Pipeline::Build(registry, d->continuous_spec));
  d->continuous.emplace(std::move(pipeline));
  SHERLOCK_ASSIGN_OR_RETURN(RobotDescription robot, LoadRobotDescription(RobotPath(config.robot)));
  auto kb = kb::KnowledgeBase::Load(&registry, config.knowledge_base);
  if (!kb.ok()) return kb.status().WithContext("knowledge base");
  d->kb.emplace(std::move(kb).value());
  d->planner = std::make_unique<kb::Planner>(registry, *d->kb, robot);
  d->matcher = std::make_unique<kb::Matcher>(*d->kb);

  BeliefStateOptions belief_options;
  if (!config.belief_yaml.empty()) {
    SHERLOCK_ASSIGN_OR_RETURN(
        belief_options, ParseBeliefStateOptions(YAML::Load(config.belief_yaml), "config: belief"));
  }
  if (belief_options.persist_dir.empty()) belief_options.persist_dir = config.persistence_dir;
  // The region of interest is the semantic map's unless the belief section gives its own.
  if (belief_options.regions.empty() && semantic_map)
    belief_options.regions = semantic_map->regions;
  SHERLOCK_ASSIGN_OR_RETURN(
      ExpertReliabilities reliabilities,
      LoadConfiguredReliabilities(belief_options.reliabilities_file, ConfigDir()));
  auto belief = BeliefState::Open(belief_options, std::move(reliabilities));
  if (!belief.ok()) return belief.status().WithContext("belief state");
  d->belief = std::move(belief).value();
  if (!d->belief->recovery_report().empty()) {
    std::fprintf(stderr, "sherlockd: restoring the belief state: %s\n",
                 d->belief->recovery_report().c_str());
  }

  std::unique_ptr<FrameSource> source;
  if (config.source.type != "dds") {  // a Frame-topic source needs the participant, made below
    auto made = MakeSource(config.source);
    if (!made.ok()) return made.status().WithContext("source");
    source = std::move(made).value();
  }
  std::string dds_xml;
  if (!config.dds.config_file.empty()) {
    SHERLOCK_ASSIGN_OR_RETURN(dds_xml, ReadTextFile(config.dds.config_file, "DDS config file"));
  } else if (config.source.type == "dds") {
    dds_xml = dds::LargeSampleConfigXml();  // VGA RGB-D frames (DDS-NOTES.md)
  }

  Impl* raw = d.get();
  PerceptionContext context;
  context.latest = [raw] {
    std::lock_guard lock(raw->latest_mu);
    return raw->latest;
  };
  context.belief = d->belief.get();
  context.planner = d->planner.get();
  context.matcher = d->matcher.get();
  context.registry = &registry;
  context.continuous = &d->continuous_spec;
  context.executor = &d->query_executor;
  context.plan_cache_entries = static_cast<size_t>(config.queries.plan_cache);
  // Tasks hold a worker each; one worker always stays free for queries.
  d->tasks = std::make_unique<TaskRegistry>(std::max(1, config.queries.workers - 1));
  context.tasks = d->tasks.get();
  context.swap_pipeline = [raw](std::shared_ptr<const Pipeline> scan) {
    if (ContinuousLoop* l = raw->made_loop.load()) l->SetPipeline(std::move(scan));
  };
  context.freshness = [raw] { return raw->Freshness(); };
  context.wait_for_frame = [raw](uint64_t seen, std::chrono::milliseconds timeout) {
    return raw->WaitForFrame(seen, timeout);
  };
  d->handler = std::make_unique<PerceptionHandler>(std::move(context));

  QueryServiceOptions service_options;
  service_options.domain_id = static_cast<uint32_t>(config.dds.domain);
  service_options.dds_config_xml = dds_xml;
  service_options.workers = config.queries.workers;
  service_options.worker_nice = config.queries.nice;
  if (config.queries.loop_calm_periods > 0) {
    d->loop_share.emplace(config.queries.loop_calm_periods);
    service_options.loop_share = &*d->loop_share;
  }
  service_options.max_queued = static_cast<size_t>(config.queries.max_queued);
  service_options.default_deadline_ms = config.queries.default_deadline_ms;
  SHERLOCK_ASSIGN_OR_RETURN(d->service, QueryService::Create(service_options, d->handler.get()));
  if (source == nullptr) {
    // Half a period: a loop waiting for a frame must not overrun and count skipped periods.
    const auto wait = std::chrono::milliseconds(static_cast<int>(500.0 / config.rate_hz));
    auto dds_source =
        DdsFrameSource::Create(d->service->participant(), config.source.sensor_id, wait);
    if (!dds_source.ok()) return dds_source.status().WithContext("source");
    source = std::move(dds_source).value();
  }
  d->source_name = source->Describe();
  d->loop = std::make_unique<ContinuousLoop>(
      std::move(source), *d->continuous, d->loop_executor, config.rate_hz,
      config.annotator_timeout_ms,
      [raw](const std::shared_ptr<const Cas>& cas, const FrameReport&) { raw->Consume(cas); });
  if (d->loop_share) {
    d->loop->SetPeriodObserver([raw](double used_periods) {
      LoopShare& share = *raw->loop_share;
      const bool was_yielding = share.yielding();
      share.ReportPeriod(used_periods, share.TakeBusyWorkers(LoopShare::Clock::now()));
      if (share.yielding() == was_yielding) return;
      if (share.yielding()) {
        std::fprintf(stderr,
                     "sherlockd: the loop used %.0f%% of a period under a flood of queries; they "
                     "are answered at SCHED_IDLE until %d periods are calm\n",
                     100 * used_periods, share.calm_periods_needed());
      } else {
        std::fprintf(stderr, "sherlockd: the flood of queries is over; normal workers again\n");
      }
    });
  }
  d->made_loop = d->loop.get();
  SHERLOCK_ASSIGN_OR_RETURN(d->world, WorldPublisher::Create(d->service->participant()));
  d->PublishWorld();  // the restored world, before the first frame
  SHERLOCK_ASSIGN_OR_RETURN(d->health, HealthPublisher::Create(d->service->participant(), [raw] {
                              const LoopStats l = raw->loop->stats();
                              HealthReport r;
                              r.loop_rate_hz = l.achieved_rate_hz;
                              r.target_rate_hz = l.target_rate_hz;
                              r.frames_skipped = l.skipped;
                              r.queue_depth = raw->service->stats().queued;
                              r.source_state = l.source_state;
                              r.latest_frame_age_s = l.latest_frame_age_s;
                              r.median_ms = l.median_ms;
                              r.frames_incomplete = l.frames_incomplete;
                              r.disabled_annotators = l.disabled_annotators;
                              if (raw->loop_share) {
                                r.queries_yield_to_loop = raw->loop_share->yielding();
                                r.loop_share_engagements = raw->loop_share->engagements();
                              }
                              return r;
                            }));
  SHERLOCK_ASSIGN_OR_RETURN(
      d->annotators,
      AnnotatorPublisher::Create(d->service->participant(), registry, d->continuous_spec));
  SHERLOCK_ASSIGN_OR_RETURN(d->snapshots, SnapshotService::Create(d->service->participant(), [raw] {
                              return raw->RenderLatest();
                            }));
  d->loop->Start();
  return std::unique_ptr<Daemon>(new Daemon(std::move(d)));
}

Daemon::~Daemon() {
  impl_->tasks->StopAll();  // running tracks end, so that the service can finish its queries
  impl_->health.reset();
  impl_->snapshots.reset();  // its entities live in the service's participant
  impl_->annotators.reset();
  {
    std::lock_guard lock(impl_->world_mu);
    impl_->world.reset();  // before the participant it lives in goes with the service
  }
  impl_->service.reset();  // queries in flight finish; queued ones are answered "cancelled"
  impl_->loop->Stop();
  const Status s = impl_->belief->Acknowledge();
  if (!s.ok()) std::fprintf(stderr, "sherlockd: final persist: %s\n", s.ToString().c_str());
}

uint64_t Daemon::LoopIterations() const { return impl_->loop->stats().iterations; }

std::string Daemon::Describe() const {
  char line[512];
  std::snprintf(
      line, sizeof(line),
      "serving on DDS domain %d; source %s; pipeline '%s' at %.1f Hz; %d objects believed",
      impl_->config.dds.domain, impl_->source_name.c_str(), impl_->continuous->name().c_str(),
      impl_->config.rate_hz, impl_->belief->Snapshot()->CountConfirmed());
  return line;
}

}  // namespace sherlock
