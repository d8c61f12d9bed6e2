// The continuous pipeline's annotators share their loops with the executor's idle worker
// (RunContext::ParallelFor): a frame run that way must come out exactly as run on one thread, and
// several frames run at once on one executor (the daemon's loop and its query workers) must not
// disturb each other. Under TSan (scripts/test) this is also the race check of those loops.

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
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

class ParallelLoops : public ::testing::Test {
 protected:
  void SetUp() override {
    auto pipeline = testing::ContinuousPipeline();
    ASSERT_TRUE(pipeline.ok()) << pipeline.status();
    pipeline_.emplace(std::move(pipeline).value());
    frames_ = Frames();
    ASSERT_EQ(frames_.size(), 4u);
  }
  // The frame run with its steps one at a time and no shared loops.
  std::string OnOneThread(const std::shared_ptr<const Frame>& frame) {
    ExecutionOptions one_thread;
    one_thread.parallel = false;
    Cas cas(frame);
    EXPECT_TRUE(executor_.Run(*pipeline_, cas, one_thread).ok());
    EXPECT_FALSE(cas.hypotheses().empty());
    return Dump(cas);
  }

  std::optional<Pipeline> pipeline_;
  std::vector<std::shared_ptr<const Frame>> frames_;
  Executor executor_;  // two workers, as the daemon's loop has
};

TEST_F(ParallelLoops, AFrameComesOutAsOnOneThread) {
  for (size_t f = 0; f < frames_.size(); ++f) {
    Cas parallel(frames_[f]);
    ASSERT_TRUE(executor_.Run(*pipeline_, parallel).ok());
    EXPECT_TRUE(OnOneThread(frames_[f]) == Dump(parallel)) << "frame " << f;
  }
}

// Three threads (the loop and two query workers) run frames on one two-worker executor at once:
// each frame's loops compete for the same workers, and every result is the one-thread result.
TEST_F(ParallelLoops, FramesRunAtOnceOnOneExecutorDoNotMix) {
  std::vector<std::string> expected;
  for (const auto& frame : frames_) expected.push_back(OnOneThread(frame));
  std::vector<std::thread> threads;
  std::vector<int> same(3, 0);
  for (int t = 0; t < 3; ++t) {
    threads.emplace_back([&, t] {
      for (size_t k = 0; k < frames_.size(); ++k) {
        const size_t f = (k + t) % frames_.size();
        Cas cas(frames_[f]);
        if (executor_.Run(*pipeline_, cas).ok() && Dump(cas) == expected[f]) ++same[t];
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 3; ++t) {
    EXPECT_EQ(same[t], static_cast<int>(frames_.size())) << "thread " << t;
  }
}

}  // namespace
}  // namespace sherlock
