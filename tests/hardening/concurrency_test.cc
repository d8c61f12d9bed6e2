// The daemon's threads meeting, without DDS, for ThreadSanitizer (scripts/test runs this under
// TSan): query workers read the continuous loop's latest Cas and stats and swap its pipeline
// while it runs; several query workers run planned pipelines on one Executor at once; query
// workers read belief-state snapshots and add inspect results while the loop integrates and
// persists; query workers share one cache of planned pipelines and the candidates of the latest
// belief-state snapshot.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "../engine/pipeline/test_annotators.h"
#include "engine/belief/belief_state.h"
#include "engine/pipeline/executor.h"
#include "server/daemon/belief_candidates.h"
#include "server/daemon/continuous_loop.h"
#include "server/daemon/plan_cache.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;

std::shared_ptr<const Frame> TinyFrame(int64_t stamp_ns = 0) {
  auto f = std::make_shared<Frame>();
  f->intrinsics = {10, 10, 2, 2, 4, 4};
  f->depth_m = DepthImage(4, 4, 1.0f);
  f->rgb = RgbImage(4, 4);
  f->stamp_ns = stamp_ns;
  return f;
}

Pipeline Build(const std::vector<std::string>& names) {
  PipelineSpec spec{"test", {}};
  for (const auto& n : names) spec.steps.push_back({n, {}});
  auto p = Pipeline::Build(testing::TestRegistry(), spec);
  EXPECT_TRUE(p.ok()) << p.status();
  return std::move(p).value();
}

// An endless camera of tiny frames.
class TinySource final : public FrameSource {
 public:
  Result<std::shared_ptr<const Frame>> Next() override { return TinyFrame(++n_); }
  std::string Describe() const override { return "tiny frames"; }

 private:
  int64_t n_ = 0;
};

// Reads what a query worker reads of a Cas: every hypothesis and its annotations.
size_t ReadCas(const Cas& cas) {
  size_t n = 0;
  for (const auto& h : cas.hypotheses()) {
    for (const auto& a : h.annotations().All()) n += a->Fields().size();
  }
  return n;
}

TEST(LoopConcurrency, QueryThreadsReadTheLoopAndSwapItsPipelineWhileItRuns) {
  const Pipeline own = Build({"FrameLevel", "Generator", "MarkerX", "MarkerY", "NeedsX"});
  auto scan = std::make_shared<const Pipeline>(Build({"Generator", "MarkerX"}));
  Executor executor(2);
  std::atomic<int> consumed{0};
  ContinuousLoop loop(std::make_unique<TinySource>(), own, executor, 100.0, 500,
                      [&](const std::shared_ptr<const Cas>& cas, const FrameReport& report) {
                        EXPECT_TRUE(report.ok());
                        EXPECT_GT(ReadCas(*cas), 0u);
                        ++consumed;
                      });
  loop.Start();
  std::atomic<bool> stop{false};
  std::atomic<size_t> read{0};
  std::vector<std::thread> queries;
  for (int t = 0; t < 2; ++t) {
    queries.emplace_back([&, t] {
      for (int i = 0; !stop; ++i) {
        if (const auto cas = loop.latest()) read += ReadCas(*cas);
        const LoopStats s = loop.stats();
        EXPECT_LE(s.frames, s.iterations + 1);  // a frame counts before its iteration ends
        if (t == 0 && i % 8 == 0) loop.SetPipeline(i % 16 == 0 ? scan : nullptr);
        std::this_thread::sleep_for(1ms);
      }
    });
  }
  const auto give_up = std::chrono::steady_clock::now() + 60s;
  while (consumed < 40 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(10ms);
  }
  stop = true;
  for (auto& q : queries) q.join();
  loop.Stop();
  EXPECT_GE(consumed, 40);
  EXPECT_GT(read, 0u);
  EXPECT_EQ(loop.stats().frames, static_cast<uint64_t>(consumed));
}

// Stopping the loop tells the running annotators to stop; what they leave is not a frame of the
// world (no objects where there are some), so neither the consumer nor a query sees it.
TEST(LoopConcurrency, AFrameCutShortByStopIsHandedToNobody) {
  testing::sleeper_returns_at_once = false;
  testing::sleeper_was_stopped = false;
  const Pipeline own = Build({"Sleeper"});
  Executor executor(2);
  std::atomic<int> consumed{0};
  ContinuousLoop loop(std::make_unique<TinySource>(), own, executor, 1.0, 0,
                      [&](const std::shared_ptr<const Cas>&, const FrameReport&) { ++consumed; });
  const int starts_before = testing::sleeper_starts;
  loop.Start();
  const auto give_up = std::chrono::steady_clock::now() + 30s;
  while (testing::sleeper_starts == starts_before && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(10ms);  // until the Sleeper runs (10 s unless told to stop)
  }
  ASSERT_GT(testing::sleeper_starts, starts_before);
  loop.Stop();
  EXPECT_TRUE(testing::sleeper_was_stopped);
  EXPECT_EQ(consumed, 0);
  EXPECT_EQ(loop.latest(), nullptr);
  EXPECT_EQ(loop.stats().frames, 0u);
}

// A frame whose cluster extractor overran holds fewer hypotheses than there are objects: given to
// the belief state it would mark them disappeared (seen: the demo under ASan answered "no
// candidate objects" once OrganizedClusters overran). Such frames go to nobody and are counted;
// once the generator keeps its budget again, frames flow.
TEST(LoopConcurrency, AFrameWhoseHypothesesWereCutShortIsHandedToNobody) {
  testing::sleeper_returns_at_once = false;
  const Pipeline own = Build({"SleepingGenerator", "MarkerX"});
  Executor executor(2);
  std::atomic<int> consumed{0};
  ContinuousLoop loop(std::make_unique<TinySource>(), own, executor, 20.0, 30,
                      [&](const std::shared_ptr<const Cas>& cas, const FrameReport& report) {
                        EXPECT_TRUE(report.hypotheses.ok()) << report.hypotheses;
                        EXPECT_EQ(cas->hypotheses().size(), 1u);
                        ++consumed;
                      });
  const int starts_before = testing::sleeper_starts;
  loop.Start();
  auto give_up = std::chrono::steady_clock::now() + 30s;
  // Two overruns, fewer than the five that disable it.
  while (loop.stats().frames_incomplete < 2 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(5ms);
  }
  const LoopStats cut = loop.stats();
  EXPECT_EQ(consumed, 0);
  EXPECT_EQ(loop.latest(), nullptr);
  testing::sleeper_returns_at_once = true;
  EXPECT_GE(cut.frames_incomplete, 2u);
  EXPECT_GE(testing::sleeper_starts - starts_before, 2);
  EXPECT_EQ(cut.frames, 0u);
  give_up = std::chrono::steady_clock::now() + 30s;
  while (consumed < 3 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(5ms);
  }
  loop.Stop();
  testing::sleeper_returns_at_once = false;
  EXPECT_GE(consumed, 3);
  EXPECT_NE(loop.latest(), nullptr);
  EXPECT_EQ(loop.stats().frames, static_cast<uint64_t>(consumed));
}

TEST(ExecutorConcurrency, PlannedPipelinesOfSeveralQueriesShareOneExecutor) {
  const Pipeline p = Build({"FrameLevel", "Generator", "MarkerX", "MarkerY", "NeedsX"});
  Executor executor(2);
  std::vector<std::thread> workers;
  std::atomic<int> ok{0};
  for (int t = 0; t < 3; ++t) {
    workers.emplace_back([&] {
      for (int round = 0; round < 20; ++round) {
        Cas cas(TinyFrame());
        if (executor.Run(p, cas).ok() && ReadCas(cas) == 9u) ++ok;
      }
    });
  }
  for (auto& w : workers) w.join();
  EXPECT_EQ(ok, 60);
}

// Four query workers look up and plan through one PlanCache smaller than their keys (so entries
// are evicted while others are read) while a fifth clears it now and then: every lookup gets the
// plan of its own key, the bound holds, and every lookup is counted once.
TEST(PlanCacheConcurrency, QueryWorkersShareOneCache) {
  PlanCache cache(8);
  constexpr int kWorkers = 4;
  constexpr int kLookups = 3000;
  std::atomic<bool> stop{false};
  std::atomic<int> wrong{0};
  std::atomic<int> oversized{0};
  std::vector<std::thread> workers;
  for (int t = 0; t < kWorkers; ++t) {
    workers.emplace_back([&, t] {
      for (int i = 0; i < kLookups; ++i) {
        const std::string key =
            "(detect (an object (color c" + std::to_string((i * 7 + t) % 12) + ")))";
        const PlanCache::Entry plan = cache.GetOrPlan(key, [&]() -> Result<kb::Plan> {
          kb::Plan made;
          made.notes.push_back(key);
          return made;
        });
        if (!plan->ok() || (*plan)->notes != std::vector<std::string>{key}) ++wrong;
        if (cache.size() > cache.capacity()) ++oversized;
      }
    });
  }
  std::thread clearer([&] {
    while (!stop) {
      cache.Clear();
      std::this_thread::sleep_for(1ms);
    }
  });
  for (auto& w : workers) w.join();
  stop = true;
  clearer.join();
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(oversized, 0);
  EXPECT_LE(cache.size(), cache.capacity());
  EXPECT_EQ(cache.hits() + cache.misses(), static_cast<uint64_t>(kWorkers * kLookups));
  EXPECT_GT(cache.hits(), 0u);
}

// A snapshot of `n` confirmed objects obj-0 .. obj-<n-1>.
std::shared_ptr<const WorldSnapshot> SnapshotOf(int n, uint64_t version) {
  std::vector<std::shared_ptr<const BeliefObject>> objects;
  for (int i = 0; i < n; ++i) {
    auto o = std::make_shared<BeliefObject>();
    o->id = "obj-" + std::to_string(i);
    o->confirmed = true;
    objects.push_back(std::move(o));
  }
  return std::make_shared<const WorldSnapshot>(std::move(objects), version, 0);
}

// The query workers' shared SnapshotCandidates: made once per snapshot (the same vector again
// for the same snapshot, a new one for another), and right while a loop thread publishes new
// snapshots and four workers ask about whichever is the latest.
TEST(SnapshotCandidatesConcurrency, QueryWorkersShareTheCandidatesOfTheLatestSnapshot) {
  SnapshotCandidates shared;
  const auto two = SnapshotOf(2, 1), three = SnapshotOf(3, 2);
  const SnapshotCandidates::Candidates first = shared.Of(two);
  EXPECT_EQ(shared.Of(two), first);
  ASSERT_EQ(first->size(), 2u);
  EXPECT_EQ((*first)[1].id, "obj-1");
  EXPECT_EQ(shared.Of(three)->size(), 3u);
  EXPECT_EQ(shared.Of(two)->size(), 2u);

  std::mutex latest_mu;
  std::shared_ptr<const WorldSnapshot> latest = SnapshotOf(1, 3);
  std::atomic<bool> stop{false};
  std::atomic<int> wrong{0};
  std::thread loop([&] {
    for (uint64_t v = 4; !stop; ++v) {
      auto next = SnapshotOf(static_cast<int>(v % 5) + 1, v);
      std::lock_guard lock(latest_mu);
      latest = std::move(next);
    }
  });
  std::vector<std::thread> workers;
  for (int t = 0; t < 4; ++t) {
    workers.emplace_back([&] {
      for (int i = 0; i < 2000; ++i) {
        std::shared_ptr<const WorldSnapshot> snapshot;
        {
          std::lock_guard lock(latest_mu);
          snapshot = latest;
        }
        const SnapshotCandidates::Candidates c = shared.Of(snapshot);
        if (c->size() != snapshot->objects().size() ||
            c->back().id != "obj-" + std::to_string(c->size() - 1)) {
          ++wrong;
        }
      }
    });
  }
  for (auto& w : workers) w.join();
  stop = true;
  loop.join();
  EXPECT_EQ(wrong, 0);
}

// Three objects 0.3 m apart, seen by a camera 1.5 m away (world z up).
CameraView View(int64_t stamp_ns) {
  CameraView view;
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = Eigen::Vector3d::UnitX();
  R_WC.col(1) = -Eigen::Vector3d::UnitZ();
  R_WC.col(2) = Eigen::Vector3d::UnitY();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = Eigen::Vector3d(0, -1.5, 0);
  view.X_WC = X_WC;
  view.stamp_ns = stamp_ns;
  return view;
}

std::vector<Observation> Seen(int frame) {
  std::vector<Observation> out;
  for (int i = 0; i < 3; ++i) {
    Observation o;
    o.hypothesis_id = i;
    o.position_W = Eigen::Vector3d(0.3 * (i - 1), 0.001 * (frame % 5), 0);
    o.extent_m = Eigen::Vector3d::Constant(0.1);
    o.histogram.assign(kFallbackHistogramBins, 0.0);
    o.histogram[static_cast<size_t>(10 * i)] = 1.0;
    out.push_back(o);
  }
  return out;
}

TEST(BeliefConcurrency, SnapshotsAreReadWhileTheLoopIntegratesAndPersists) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sherlock-belief-concurrency-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  BeliefStateOptions options;
  options.persist_dir = dir.string();
  auto state = BeliefState::Open(options);
  ASSERT_TRUE(state.ok()) << state.status();
  BeliefState& belief = **state;
  std::atomic<bool> stop{false};
  std::vector<std::thread> readers;
  std::atomic<int> confirmed_seen{0};
  for (int t = 0; t < 2; ++t) {
    readers.emplace_back([&] {
      uint64_t last_version = 0;
      while (!stop) {
        const auto snapshot = belief.Snapshot();
        EXPECT_GE(snapshot->version(), last_version);
        const bool fresh = snapshot->version() > last_version;
        last_version = snapshot->version();
        for (const auto& o : snapshot->Confirmed()) {
          EXPECT_FALSE(o->id.empty());
          EXPECT_TRUE(o->position_W.allFinite());
          // An inspect's worker adds what its experts measured (the loop applies it).
          if (fresh) {
            belief.AddInspected(o->id, {{"volume", {"1e-04 m^3", 0.9, "test", 0, o->position_W}}});
          }
        }
        if (snapshot->CountConfirmed() == 3) ++confirmed_seen;
      }
    });
  }
  constexpr int64_t kSecond = 1'000'000'000;
  for (int frame = 0; frame < 200; ++frame) {
    belief.Integrate(Seen(frame), View(frame * kSecond / 10));
    ASSERT_TRUE(belief.Acknowledge().ok());
  }
  stop = true;
  for (auto& r : readers) r.join();
  EXPECT_EQ(belief.Snapshot()->CountConfirmed(), 3);
  EXPECT_GT(confirmed_seen, 0);
  belief.Integrate({}, View(200 * kSecond / 10));  // applies the last ones queued
  for (const auto& o : belief.Snapshot()->Confirmed()) EXPECT_EQ(o->inspected.count("volume"), 1u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sherlock
