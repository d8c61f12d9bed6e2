// The continuous pipeline's annotators share their loops with the executor's idle worker
// (RunContext::ParallelFor): a frame run that way must come out exactly as run on one thread, and
// several frames run at once on one executor (the daemon's loop and its query workers) must not
// disturb each other. Under TSan (scripts/test) this is also the race check of those loops.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <thread>
#include <type_traits>
#include <variant>
#include <vector>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"
#include "engine/pipeline/executor.h"
#include "engine/sources/open_source.h"
#include "engine/sources/pcd_file.h"
#include "tests/annotators/synthetic_tuning.h"

namespace sherlock {
namespace {

// Everything the continuous pipeline leaves in a Cas, as bytes and text: normals, each support
// plane (normal, offset, hull, inliers) and each hypothesis (pixels and every annotation field).
std::string Dump(const Cas& cas) {
  std::string out;
  auto bytes = [&](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  if (const auto normals = cas.View<NormalMap>(kNormalsView)) {
    bytes(normals->normals_C.data(), normals->normals_C.size() * sizeof(Eigen::Vector3f));
  }
  if (const auto planes = cas.View<SupportPlanes>(kPlanesView)) {
    for (const SupportPlane& plane : planes->planes) {
      bytes(plane.normal_C.data(), sizeof(Eigen::Vector3f));
      bytes(&plane.offset_m, sizeof plane.offset_m);
      bytes(plane.hull_uv_m.data(), plane.hull_uv_m.size() * sizeof(Eigen::Vector2f));
      bytes(plane.inlier_pixels.data(), plane.inlier_pixels.size() * sizeof(int32_t));
    }
  }
  for (const Hypothesis& h : cas.hypotheses()) {
    bytes(h.pixels().data(), h.pixels().size() * sizeof(int32_t));
    for (const auto& a : h.annotations().All()) {
      out += std::string(a->type_name());
      for (const auto& [name, value] : a->Fields()) {
        out += " " + name + "=";
        std::visit(
            [&](const auto& v) {
              using V = std::decay_t<decltype(v)>;
              if constexpr (std::is_same_v<V, std::string>) {
                out += v;
              } else if constexpr (std::is_same_v<V, double>) {
                bytes(&v, sizeof v);
              } else if constexpr (std::is_same_v<V, std::vector<double>>) {
                bytes(v.data(), v.size() * sizeof(double));
              } else {  // a distribution: word -> weight
                for (const auto& [word, weight] : v) out += word, bytes(&weight, sizeof weight);
              }
            },
            value);
      }
      out += "\n";
    }
  }
  return out;
}

// Frames with several supports and many parts: two built-in scenes and two mOSD frames.
std::vector<std::shared_ptr<const Frame>> Frames() {
  std::vector<std::shared_ptr<const Frame>> frames;
  for (const char* scene : {"scene:supermarket-shelf", "scene:breakfast"}) {
    auto frame = LoadOneFrame(scene, 9001);
    EXPECT_TRUE(frame.ok()) << frame.status();
    if (frame.ok()) frames.push_back(*frame);
  }
  const std::string mosd = std::string(SHERLOCK_DATA_DIR) + "/mosd-learn";
  EXPECT_TRUE(std::filesystem::exists(mosd)) << "mOSD data missing: " << mosd;
  for (const char* name : {"/learn5.pcd", "/learn30.pcd"}) {
    auto frame = LoadPcdFrame(mosd + name);
    EXPECT_TRUE(frame.ok()) << frame.status();
    if (frame.ok()) frames.push_back(std::make_shared<const Frame>(std::move(frame).value()));
  }
  return frames;
}

TEST(ParallelLoops, AFrameComesOutAsOnOneThread) {
  auto pipeline = testing::ContinuousPipeline();
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  const auto frames = Frames();
  ASSERT_EQ(frames.size(), 4u);
  Executor executor;
  ExecutionOptions one_thread;
  one_thread.parallel = false;
  for (size_t f = 0; f < frames.size(); ++f) {
    Cas sequential(frames[f]), parallel(frames[f]);
    ASSERT_TRUE(executor.Run(*pipeline, sequential, one_thread).ok());
    ASSERT_TRUE(executor.Run(*pipeline, parallel).ok());
    EXPECT_FALSE(sequential.hypotheses().empty()) << "frame " << f;
    EXPECT_TRUE(Dump(sequential) == Dump(parallel)) << "frame " << f;
  }
}

// Three threads (the loop and two query workers) run frames on one two-worker executor at once:
// each frame's loops compete for the same workers, and every result is the one-thread result.
TEST(ParallelLoops, FramesRunAtOnceOnOneExecutorDoNotMix) {
  auto pipeline = testing::ContinuousPipeline();
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  const auto frames = Frames();
  ASSERT_EQ(frames.size(), 4u);
  Executor executor;
  ExecutionOptions one_thread;
  one_thread.parallel = false;
  std::vector<std::string> expected;
  for (const auto& frame : frames) {
    Cas cas(frame);
    ASSERT_TRUE(executor.Run(*pipeline, cas, one_thread).ok());
    expected.push_back(Dump(cas));
  }
  std::vector<std::thread> threads;
  std::vector<int> same(3, 0);
  for (int t = 0; t < 3; ++t) {
    threads.emplace_back([&, t] {
      for (size_t k = 0; k < frames.size(); ++k) {
        const size_t f = (k + t) % frames.size();
        Cas cas(frames[f]);
        if (executor.Run(*pipeline, cas).ok() && Dump(cas) == expected[f]) ++same[t];
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 3; ++t) EXPECT_EQ(same[t], static_cast<int>(frames.size())) << "thread " << t;
}

}  // namespace
}  // namespace sherlock
