#include "engine/pipeline/executor.h"

#include <gtest/gtest.h>

#include <thread>

#include "test_annotators.h"

namespace sherlock {
namespace {

using testing::TestRegistry;

std::shared_ptr<const Frame> TinyFrame() {
  auto f = std::make_shared<Frame>();
  f->intrinsics = {10, 10, 2, 2, 4, 4};
  f->depth_m = DepthImage(4, 4, 1.0f);
  f->rgb = RgbImage(4, 4);
  return f;
}

Pipeline Build(std::vector<std::string> names) {
  PipelineSpec spec{"test", {}};
  for (auto& n : names) spec.steps.push_back({n, {}});
  auto p = Pipeline::Build(TestRegistry(), spec);
  EXPECT_TRUE(p.ok()) << p.status();
  return std::move(p).value();
}

// Every annotation of every hypothesis, as text, for comparing two Cas objects.
std::vector<std::string> Dump(const Cas& cas) {
  std::vector<std::string> out;
  for (const auto& h : cas.hypotheses()) {
    for (const auto& a : h.annotations().All()) {
      std::string line = std::to_string(h.id()) + " " + std::string(a->type_name());
      for (const auto& [name, value] : a->Fields()) {
        if (const auto* s = std::get_if<std::string>(&value)) line += " " + name + "=" + *s;
      }
      out.push_back(line);
    }
  }
  return out;
}

TEST(ExecutorTest, ThrowingAnnotatorBecomesAStatusNamingItAndOthersSurvive) {
  const Pipeline p = Build({"Generator", "MarkerX", "Thrower", "NeedsX"});
  Executor executor;
  Cas cas(TinyFrame());
  const FrameReport report = executor.Run(p, cas);
  ASSERT_EQ(report.steps.size(), 4u);
  EXPECT_EQ(report.steps[2].status.code(), StatusCode::kInternal);
  EXPECT_EQ(report.steps[2].status.message(), "annotator 'Thrower' threw: boom");
  EXPECT_EQ(report.FirstError(), report.steps[2].status);
  EXPECT_TRUE(report.steps[3].status.ok()) << report.steps[3].status;  // the frame went on
  ASSERT_EQ(cas.hypotheses().size(), 3u);
  for (const auto& h : cas.hypotheses()) {
    ASSERT_NE(h.Get<testing::MarkX>(), nullptr);
    EXPECT_EQ(h.Get<testing::MarkX>()->by, "MarkerX#" + std::to_string(h.id()));
    ASSERT_NE(h.Get<testing::MarkY>(), nullptr);
    EXPECT_EQ(h.Get<testing::MarkY>()->by, "NeedsX");
  }
}

TEST(ExecutorTest, ParallelAndSequentialRunsProduceTheSameCas) {
  const Pipeline p = Build({"FrameLevel", "Generator", "MarkerX", "MarkerY", "NeedsX"});
  Executor executor(4);
  for (int round = 0; round < 20; ++round) {
    Cas parallel(TinyFrame()), sequential(TinyFrame());
    ExecutionOptions par, seq;
    seq.parallel = false;
    ASSERT_TRUE(executor.Run(p, parallel, par).ok());
    ASSERT_TRUE(executor.Run(p, sequential, seq).ok());
    EXPECT_EQ(Dump(parallel), Dump(sequential));
    EXPECT_EQ(Dump(parallel).size(), 9u);  // 3 hypotheses x (MarkX, MarkY by MarkerY and NeedsX)
    EXPECT_EQ(*parallel.View<double>("test_view"), 1.0);
  }
}

TEST(ExecutorTest, IndependentAnnotatorsReallyRunAtTheSameTime) {
  // Each waits (at most 5 s) for the other to arrive: only concurrent execution lets both pass.
  testing::ResetBarrier();
  const Pipeline p = Build({"BarrierX", "BarrierY"});
  EXPECT_TRUE(p.steps()[1].depends_on.empty());
  Executor executor(2);
  Cas cas(TinyFrame());
  const FrameReport report = executor.Run(p, cas);
  EXPECT_TRUE(report.steps[0].status.ok()) << report.steps[0].status;
  EXPECT_TRUE(report.steps[1].status.ok()) << report.steps[1].status;
}

TEST(ExecutorTest, AnnotatorPastItsDeadlineIsToldToStopAndTheFrameGoesOn) {
  const Pipeline p = Build({"Generator", "Sleeper", "MarkerX"});
  Executor executor;
  ExecutionOptions options;
  options.step_timeout = std::chrono::milliseconds(50);
  options.parallel = false;
  Cas cas(TinyFrame());
  const FrameReport report = executor.Run(p, cas, options);
  EXPECT_TRUE(testing::sleeper_was_stopped);
  EXPECT_EQ(report.steps[1].status.code(), StatusCode::kDeadlineExceeded);
  EXPECT_EQ(report.steps[1].status.message(),
            "annotator 'Sleeper' passed its deadline and was told to stop (Sleeper: told to stop)");
  EXPECT_GE(report.steps[1].duration_ms, 50.0);
  EXPECT_LT(report.steps[1].duration_ms, 5000.0);
  EXPECT_TRUE(report.steps[2].status.ok());
  EXPECT_NE(cas.hypotheses()[0].Get<testing::MarkX>(), nullptr);
}

TEST(ExecutorTest, AFrameSaysWhetherItsHypothesesAreComplete) {
  testing::sleeper_returns_at_once = false;
  Executor executor;
  ExecutionOptions options;
  options.step_timeout = std::chrono::milliseconds(50);
  {  // A failing annotator that makes no hypotheses: the frame fails, its hypotheses are whole.
    const Pipeline p = Build({"Generator", "Thrower", "Sleeper"});
    Cas cas(TinyFrame());
    const FrameReport report = executor.Run(p, cas, options);
    EXPECT_FALSE(report.ok());
    EXPECT_TRUE(report.hypotheses.ok()) << report.hypotheses;
  }
  {  // A generator told to stop: the first of its failures.
    const Pipeline p = Build({"Generator", "SleepingGenerator", "MarkerX"});
    Cas cas(TinyFrame());
    const FrameReport report = executor.Run(p, cas, options);
    EXPECT_EQ(report.hypotheses.code(), StatusCode::kDeadlineExceeded);
    EXPECT_EQ(report.hypotheses.message(),
              "annotator 'SleepingGenerator' passed its deadline and was told to stop "
              "(SleepingGenerator: told to stop)");
    EXPECT_TRUE(report.steps[2].status.ok());  // the frame itself goes on
  }
  {  // All within their budget.
    const Pipeline p = Build({"Generator", "MarkerX"});
    Cas cas(TinyFrame());
    EXPECT_TRUE(executor.Run(p, cas, options).hypotheses.ok());
  }
}

TEST(ExecutorTest, AnAnnotatorOverrunningOnFramesInARowIsDisabledAndTheFramesGoOn) {
  const Pipeline p = Build({"Generator", "Sleeper", "MarkerX"});
  Executor executor;
  ExecutionOptions options;
  // The budget binds Generator and MarkerX too, which take microseconds but must not be stopped
  // when a loaded (sanitized) machine keeps their worker from running for a few milliseconds.
  options.step_timeout = std::chrono::milliseconds(100);
  options.parallel = false;
  options.disable_after_overruns = 3;
  for (int frame = 0; frame < 5; ++frame) {
    Cas cas(TinyFrame());
    const FrameReport report = executor.Run(p, cas, options);
    if (frame < 3) {
      EXPECT_TRUE(report.steps[1].ran) << frame;
      EXPECT_EQ(report.steps[1].status.code(), StatusCode::kDeadlineExceeded) << frame;
    } else {
      EXPECT_FALSE(report.steps[1].ran) << frame;
      EXPECT_EQ(report.steps[1].status.message(),
                "annotator 'Sleeper' not run: disabled after overrunning its deadline on 3 frames "
                "in a row");
    }
    EXPECT_TRUE(report.steps[2].status.ok()) << frame;  // the frame goes on without it
    EXPECT_NE(cas.hypotheses()[0].Get<testing::MarkX>(), nullptr) << frame;
    EXPECT_EQ(executor.Disabled().size(), frame < 2 ? 0u : 1u) << frame;
  }
  EXPECT_EQ(executor.Disabled(), std::vector<std::string>{"Sleeper"});
  // Without the option nothing is ever disabled.
  Executor patient;
  options.disable_after_overruns = 0;
  for (int frame = 0; frame < 4; ++frame) {
    Cas cas(TinyFrame());
    EXPECT_TRUE(patient.Run(p, cas, options).steps[1].ran);
  }
  EXPECT_TRUE(patient.Disabled().empty());
}

TEST(ExecutorTest, ADisabledAnnotatorIsRetriedLaterWithADoublingPause) {
  const Pipeline p = Build({"Generator", "Sleeper", "MarkerX"});
  Executor executor;
  ExecutionOptions options;
  // A budget that the Sleeper returning at once keeps on a loaded (sanitized) machine too.
  options.step_timeout = std::chrono::milliseconds(100);
  options.parallel = false;
  options.disable_after_overruns = 2;
  // 500 ms, doubled to 1000: the check inside the doubled pause (at 600 ms) tells doubling from
  // not doubling with 400 ms to spare for a descheduled test thread.
  options.retry_disabled_after = std::chrono::milliseconds(500);
  auto sleeper_ran = [&]() {
    Cas cas(TinyFrame());
    const FrameReport report = executor.Run(p, cas, options);
    EXPECT_TRUE(report.steps[2].status.ok());  // the frame goes on either way
    return report.steps[1].ran;
  };
  EXPECT_TRUE(sleeper_ran());
  EXPECT_TRUE(sleeper_ran());  // second overrun in a row: disabled from now on
  EXPECT_FALSE(sleeper_ran());
  std::this_thread::sleep_for(std::chrono::milliseconds(550));
  EXPECT_TRUE(sleeper_ran());  // the retry, which overruns again: disabled for 1000 ms
  EXPECT_EQ(executor.Disabled(), std::vector<std::string>{"Sleeper"});
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_FALSE(sleeper_ran());  // 500 ms < 600 ms < 1000 ms
  std::this_thread::sleep_for(std::chrono::milliseconds(450));
  // Past the doubled pause it is tried again; now within its budget, it is enabled again.
  testing::sleeper_returns_at_once = true;
  EXPECT_TRUE(sleeper_ran());
  EXPECT_TRUE(executor.Disabled().empty());
  EXPECT_TRUE(sleeper_ran());
  testing::sleeper_returns_at_once = false;
}

TEST(ExecutorTest, StepsNotStartedByTheFrameDeadlineAreSkipped) {
  const Pipeline p = Build({"Generator", "MarkerX"});
  Executor executor;
  ExecutionOptions options;
  options.frame_deadline = std::chrono::steady_clock::now() - std::chrono::milliseconds(1);
  Cas cas(TinyFrame());
  const FrameReport report = executor.Run(p, cas, options);
  EXPECT_FALSE(report.steps[0].ran);
  EXPECT_EQ(report.steps[0].status.message(),
            "annotator 'Generator' not run: the frame's deadline had passed");
  EXPECT_TRUE(cas.hypotheses().empty());
}

TEST(ExecutorTest, ReportsATimingForEveryAnnotator) {
  const Pipeline p = Build({"Generator", "MarkerX", "MarkerY"});
  Executor executor;
  Cas cas(TinyFrame());
  const FrameReport report = executor.Run(p, cas);
  ASSERT_EQ(report.steps.size(), 3u);
  EXPECT_EQ(report.steps[0].annotator, "Generator");
  EXPECT_EQ(report.steps[2].annotator, "MarkerY");
  for (const auto& s : report.steps) {
    EXPECT_TRUE(s.ran);
    EXPECT_GE(s.duration_ms, 0.0);
    EXPECT_LE(s.duration_ms, report.total_ms);
  }
  const std::string text = FormatTimings(report);
  EXPECT_NE(text.find("MarkerX"), std::string::npos);
  EXPECT_NE(text.find("total"), std::string::npos);
}

}  // namespace
}  // namespace sherlock
