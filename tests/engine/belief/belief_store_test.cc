#include "engine/belief/belief_store.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include "engine/belief/belief_state.h"

namespace sherlock {
namespace {

namespace fs = std::filesystem;

std::string FreshDir(const std::string& name) {
  const std::string dir = testing::TempDir() + "/belief-store-" + name;
  fs::remove_all(dir);
  return dir;
}

BeliefStateOptions Persisted(const std::string& dir, int compact_after = 2000) {
  BeliefStateOptions options;
  options.persist_dir = dir;
  options.compact_after_records = compact_after;
  options.identity.confirm_after = 1;
  return options;
}

// A view from far away: no object is expected in it, so none is missed or forgotten.
CameraView FarView(int64_t stamp_ns) {
  CameraView view;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation() = Eigen::Vector3d(1e5, 1e5, 0);
  view.X_WC = X_WC;
  view.stamp_ns = stamp_ns;
  return view;
}

Observation At(double x) {
  Observation o;
  o.position_W = Eigen::Vector3d(x, 0, 0);
  o.extent_m = Eigen::Vector3d::Constant(0.1);
  o.histogram = std::vector<double>(kFallbackHistogramBins, 1.0 / kFallbackHistogramBins);
  return o;
}

TEST(BeliefStore, RestartsWithEveryAcknowledgedObject) {
  const std::string dir = FreshDir("restart");
  {
    auto state = BeliefState::Open(Persisted(dir));
    ASSERT_TRUE(state.ok()) << state.status();
    (*state)->Integrate({At(0), At(1), At(2)}, FarView(1));
    ASSERT_TRUE((*state)->Acknowledge().ok());
    (*state)->Integrate({At(3)}, FarView(2));  // never acknowledged: may be lost
  }
  auto state = BeliefState::Open(Persisted(dir));
  ASSERT_TRUE(state.ok()) << state.status();
  EXPECT_EQ((*state)->recovery_report(), "");
  auto snapshot = (*state)->Snapshot();
  EXPECT_EQ(snapshot->objects().size(), 3u);
  ASSERT_NE(snapshot->Find("obj-2"), nullptr);
  EXPECT_DOUBLE_EQ(snapshot->Find("obj-2")->position_W.x(), 1.0);
  // Ids are never reused after a restart.
  (*state)->Integrate({At(10)}, FarView(3));
  EXPECT_NE((*state)->Snapshot()->Find("obj-4"), nullptr);
}

// Inspect's measurements are part of the object: queued from a query worker, made by the next
// frame, persisted with it, back after a restart (from the log and from a compacted snapshot).
TEST(BeliefStore, InspectedValuesAreKeptFromTheNextFrameOnAndSurviveARestart) {
  for (const int compact_after : {2000, 1}) {
    const std::string dir = FreshDir("inspected-" + std::to_string(compact_after));
    const InspectedAttribute volume{"4.8e-04 m^3", 0.9, "SacModelFitter", 7,
                                    Eigen::Vector3d(1, 0, 0)};
    {
      auto state = BeliefState::Open(Persisted(dir, compact_after));
      ASSERT_TRUE(state.ok()) << state.status();
      (*state)->Integrate({At(0), At(1)}, FarView(1));
      (*state)->AddInspected("obj-2", {{"volume", volume}});
      (*state)->AddInspected("obj-99", {{"volume", volume}});               // gone by then: dropped
      EXPECT_TRUE((*state)->Snapshot()->Find("obj-2")->inspected.empty());  // queued
      (*state)->Integrate({}, FarView(2));
      ASSERT_EQ((*state)->Snapshot()->Find("obj-2")->inspected.count("volume"), 1u);
      EXPECT_EQ((*state)->Snapshot()->Find("obj-2")->inspected.at("volume"), volume);
      EXPECT_TRUE((*state)->Snapshot()->Find("obj-1")->inspected.empty());
      EXPECT_EQ((*state)->Snapshot()->Find("obj-99"), nullptr);
      ASSERT_TRUE((*state)->Acknowledge().ok());
    }
    auto state = BeliefState::Open(Persisted(dir, compact_after));
    ASSERT_TRUE(state.ok()) << state.status();
    const auto object = (*state)->Snapshot()->Find("obj-2");
    ASSERT_NE(object, nullptr);
    ASSERT_EQ(object->inspected.count("volume"), 1u) << "compact_after " << compact_after;
    EXPECT_EQ(object->inspected.at("volume"), volume);
  }
}

TEST(BeliefStore, CompactionKeepsEverything) {
  const std::string dir = FreshDir("compact");
  {
    auto state = BeliefState::Open(Persisted(dir, 5));
    ASSERT_TRUE(state.ok());
    for (int i = 0; i < 23; ++i) {
      (*state)->Integrate({At(i)}, FarView(i));
      ASSERT_TRUE((*state)->Acknowledge().ok());
    }
  }
  EXPECT_TRUE(fs::exists(dir + "/snapshot.pb"));
  // Uncompacted, 23 records of about 600 bytes; compacted every 5, at most 5 remain.
  EXPECT_LT(fs::file_size(dir + "/log.bin"), 5u * 700u);
  auto state = BeliefState::Open(Persisted(dir, 5));
  ASSERT_TRUE(state.ok());
  EXPECT_EQ((*state)->Snapshot()->objects().size(), 23u);
}

TEST(BeliefStore, ACorruptLogTailIsReportedAndCut) {
  const std::string dir = FreshDir("corrupt");
  {
    auto state = BeliefState::Open(Persisted(dir));
    ASSERT_TRUE(state.ok());
    (*state)->Integrate({At(0), At(1)}, FarView(1));
    ASSERT_TRUE((*state)->Acknowledge().ok());
    (*state)->Integrate({At(2)}, FarView(2));
    ASSERT_TRUE((*state)->Acknowledge().ok());
  }
  const std::string log = dir + "/log.bin";
  const auto good_size = fs::file_size(log);
  {
    // Flip a byte inside the last record's payload.
    std::fstream file(log, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(static_cast<std::streamoff>(good_size) - 3);
    file.put('\x5a');
  }
  auto state = BeliefState::Open(Persisted(dir));
  ASSERT_TRUE(state.ok()) << state.status();
  EXPECT_NE((*state)->recovery_report().find("bad checksum"), std::string::npos)
      << (*state)->recovery_report();
  EXPECT_NE((*state)->recovery_report().find("kept 2 records"), std::string::npos)
      << (*state)->recovery_report();
  EXPECT_EQ((*state)->Snapshot()->objects().size(), 2u);
  EXPECT_LT(fs::file_size(log), good_size);
  state = Result<std::unique_ptr<BeliefState>>(NotFound("closed"));

  // Garbage appended (a torn write of a huge length): cut again, nothing lost.
  {
    std::ofstream file(log, std::ios::app | std::ios::binary);
    file.write("\xff\xff\xff\x7f\0\0\0\0abc", 11);
  }
  auto again = BeliefState::Open(Persisted(dir));
  ASSERT_TRUE(again.ok());
  EXPECT_NE((*again)->recovery_report().find("longer than the file"), std::string::npos)
      << (*again)->recovery_report();
  EXPECT_EQ((*again)->Snapshot()->objects().size(), 2u);
  again = Result<std::unique_ptr<BeliefState>>(NotFound("closed"));
  auto clean = BeliefState::Open(Persisted(dir));
  ASSERT_TRUE(clean.ok());
  EXPECT_EQ((*clean)->recovery_report(), "");
}

TEST(BeliefStore, ADamagedSnapshotIsAnErrorNotACrash) {
  const std::string dir = FreshDir("bad-snapshot");
  fs::create_directories(dir);
  std::ofstream(dir + "/snapshot.pb") << "\x08\xff\xff\xff";
  auto state = BeliefState::Open(Persisted(dir));
  ASSERT_FALSE(state.ok());
  EXPECT_EQ(state.status().code(), StatusCode::kDataLoss);
}

// The child: creates objects one by one, acknowledges each, then tells the parent its id.
[[noreturn]] void WriteUntilKilled(const std::string& dir, int pipe_fd, int child_index) {
  auto state = BeliefState::Open(Persisted(dir, 7));
  if (!state.ok()) _exit(2);
  for (int i = 0;; ++i) {
    // 0.5 m apart, and each child far beyond where any earlier child could have got to (a fast
    // machine writes hundreds of objects in the 50 ms before the kill): always a new object.
    const double x = 10000.0 * child_index + 0.5 * i;
    UpdateReport report = (*state)->Integrate({At(x)}, FarView(i));
    if (report.created != 1 || !(*state)->Acknowledge().ok()) _exit(3);
    char record[32] = {};
    const std::string& id = report.assignments.at(0).second;
    std::copy(id.begin(), id.end(), record);
    if (write(pipe_fd, record, sizeof(record)) != sizeof(record)) _exit(4);
  }
}

TEST(BeliefStore, SigkillAtARandomMomentLosesNoAcknowledgedObject) {
  const std::string dir = FreshDir("kill");
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> delay_us(0, 50000);
  std::set<std::string> acknowledged;
  constexpr int kIterations = 60;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(fds[0]);
      WriteUntilKilled(dir, fds[1], iteration);
    }
    close(fds[1]);
    // Even iterations: the kill falls anywhere from start-up on (during Open's recovery too).
    // Odd ones: after the child's first acknowledged object, so that on a loaded machine, where
    // one fsync can take longer than the whole delay, the kill still falls among the writes.
    char record[32];
    if (iteration % 2 == 1) {
      ASSERT_EQ(read(fds[0], record, sizeof(record)), static_cast<ssize_t>(sizeof(record)))
          << "the child acknowledged nothing";
      acknowledged.insert(std::string(record, strnlen(record, sizeof(record))));
    }
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ASSERT_EQ(kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child ended by itself: " << WEXITSTATUS(status);
    while (read(fds[0], record, sizeof(record)) == sizeof(record)) {
      acknowledged.insert(std::string(record, strnlen(record, sizeof(record))));
    }
    close(fds[0]);

    auto state = BeliefState::Open(Persisted(dir, 7));
    ASSERT_TRUE(state.ok()) << state.status();
    auto snapshot = (*state)->Snapshot();
    for (const std::string& id : acknowledged) {
      ASSERT_NE(snapshot->Find(id), nullptr) << "iteration " << iteration << ": lost " << id << " ("
                                             << (*state)->recovery_report() << ")";
    }
  }
  EXPECT_GE(acknowledged.size(), static_cast<size_t>(kIterations / 2));  // the children worked
}

}  // namespace
}  // namespace sherlock
