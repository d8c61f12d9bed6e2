#include "engine/recording/replay_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "engine/recording/recording_writer.h"

namespace sherlock {
namespace {

using Clock = std::chrono::steady_clock;

// A recording of `n` tiny frames stamped 1 s + k * 100 ms.
std::string WriteTinyRecording(const std::string& name, int n) {
  const std::string path =
      (std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".rec"))
          .string();
  auto writer = RecordingWriter::Create(path);
  EXPECT_TRUE(writer.ok()) << writer.status();
  for (int k = 0; k < n; ++k) {
    Frame f;
    f.intrinsics.width = 4;
    f.intrinsics.height = 2;
    f.depth_m = DepthImage(4, 2, 1.0f + static_cast<float>(k));
    f.rgb = RgbImage(4, 2);
    f.stamp_ns = 1'000'000'000 + k * 100'000'000LL;
    EXPECT_TRUE((*writer)->Write(f).ok());
  }
  return path;
}

struct FakeSleep {
  std::vector<Clock::time_point> wakes;
  std::function<void(Clock::time_point)> Fn() {
    return [this](Clock::time_point t) { wakes.push_back(t); };
  }
};

TEST(ReplaySource, PacesAtTheRecordedRateOrAChosenOne) {
  const std::string path = WriteTinyRecording("pace", 3);
  for (const auto& [speed, rate, expected_ms] :
       std::vector<std::tuple<double, double, std::vector<int>>>{
           {1.0, 0.0, {100, 200}}, {2.0, 0.0, {50, 100}}, {1.0, 20.0, {50, 100}}}) {
    FakeSleep sleep;
    ReplayOptions options;
    options.speed = speed;
    options.rate_hz = rate;
    options.sleep_until = sleep.Fn();
    auto source = ReplaySource::Open(path, options);
    ASSERT_TRUE(source.ok()) << source.status();
    const Clock::time_point before = Clock::now();
    for (int k = 0; k < 3; ++k) ASSERT_TRUE((*source)->Next().ok());
    EXPECT_EQ((*source)->Next().status().code(), StatusCode::kOutOfRange);
    ASSERT_EQ(sleep.wakes.size(), 2u);
    // Wake times are relative to the first frame, which went at once (just after `before`).
    const auto offset = [&](int i) {
      return std::chrono::duration_cast<std::chrono::milliseconds>(sleep.wakes[i] - before).count();
    };
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(offset(i), expected_ms[i]) << "speed " << speed << " rate " << rate;
      EXPECT_LT(offset(i), expected_ms[i] + 50) << "speed " << speed << " rate " << rate;
    }
  }
  std::filesystem::remove(path);
}

TEST(ReplaySource, LoopsWithStampsThatKeepGoingForward) {
  const std::string path = WriteTinyRecording("loop", 3);
  ReplayOptions options;
  options.speed = 0;  // unpaced
  options.loop = true;
  auto source = ReplaySource::Open(path, options);
  ASSERT_TRUE(source.ok()) << source.status();
  std::vector<int64_t> stamps;
  std::vector<float> depths;
  for (int k = 0; k < 7; ++k) {
    auto f = (*source)->Next();
    ASSERT_TRUE(f.ok()) << f.status();
    stamps.push_back((*f)->stamp_ns);
    depths.push_back((*f)->depth_m.at(0, 0));
  }
  EXPECT_EQ(stamps,
            (std::vector<int64_t>{1'000'000'000, 1'100'000'000, 1'200'000'000, 1'300'000'000,
                                  1'400'000'000, 1'500'000'000, 1'600'000'000}));
  EXPECT_EQ(depths, (std::vector<float>{1, 2, 3, 1, 2, 3, 1}));
  EXPECT_EQ((*source)->Describe(), "recording " + path);
  std::filesystem::remove(path);
}

TEST(ReplaySource, DamagedRecordingReportsAfterItsWholeFramesEvenWhenLooping) {
  const std::string path = WriteTinyRecording("damaged", 3);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 3);
  ReplayOptions options;
  options.speed = 0;
  options.loop = true;
  auto source = ReplaySource::Open(path, options);
  ASSERT_TRUE(source.ok());
  ASSERT_TRUE((*source)->Next().ok());
  ASSERT_TRUE((*source)->Next().ok());
  EXPECT_EQ((*source)->Next().status(),
            DataLoss("recording '" + path +
                     "': frame 2 is truncated or corrupt (2 whole frames before it)"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sherlock
