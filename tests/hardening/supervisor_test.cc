// sherlockd --supervise survives a daemon that crashes (a real SIGSEGV) or hangs in an annotator
// that never looks at its stop token: the supervisor restarts it, and it comes back with its
// belief state from disk. Prints the time from the fault to the first answer of the new daemon.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "../integration/daemon_process.h"
#include "believed_objects.h"
#include "sherlock/client.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::RestoredCount;
using testing::TestDomain;
using testing::WaitForBelievedIds;
using Clock = std::chrono::steady_clock;

struct Setup {
  std::string dir, config, trigger;
};

// A daemon config whose pipeline is the continuous one plus FaultInjection in `mode`.
Setup MakeSetup(const std::string& mode) {
  char path[] = "/tmp/sherlock-supervisor-XXXXXX";
  Setup s;
  s.dir = mkdtemp(path);
  s.trigger = s.dir + "/fire";
  std::ifstream continuous(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  std::ofstream pipeline(s.dir + "/pipeline.yaml");
  pipeline << continuous.rdbuf();
  pipeline << "  - name: FaultInjection\n    params: {trigger: " << s.trigger << ", mode: " << mode
           << "}\n";
  pipeline.close();
  s.config = s.dir + "/sherlockd.yaml";
  std::ofstream(s.config) << "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                          << "pipeline: " << s.dir << "/pipeline.yaml\n"
                          << testing::LoopConfig(4)  // the sanitizer's rate and budget
                          << "persistence_dir: " << s.dir << "/belief\n";
  return s;
}

void ExpectRestartWithBeliefState(const std::string& mode, const std::string& supervisor_says) {
  const Setup s = MakeSetup(mode);
  const int domain = TestDomain();
  ChildProcess daemon(
      {BinaryPath("sherlockd"), "--supervise", "--enable-test-faults", "--hang-timeout-ms", "5000",
       "--config", s.config, "--domain", std::to_string(domain)},
      // Under ASan the child's SIGSEGV must stay a signal (ASan would turn it
      // into exit code 1); release builds ignore the variable.
      {"ASAN_OPTIONS=handle_segv=0"});
  const std::set<std::string> before = WaitForBelievedIds(domain, 90s);
  ASSERT_FALSE(before.empty()) << daemon.Output();
  std::this_thread::sleep_for(1s);  // a few more frames, every change made durable

  const auto fault = Clock::now();
  std::ofstream(s.trigger).flush();
  const auto give_up = Clock::now() + 60s;
  while (daemon.Output().find(supervisor_says) == std::string::npos && Clock::now() < give_up) {
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_NE(daemon.Output().find(supervisor_says), std::string::npos) << daemon.Output();
  const auto noticed = Clock::now();
  const std::set<std::string> after = WaitForBelievedIds(domain, 90s);
  const auto back = Clock::now();
  ASSERT_FALSE(after.empty()) << daemon.Output();
  std::printf(
      "supervisor (%s): fault noticed after %.2f s, answering again after %.2f s; "
      "%zu objects before, %zu after\n",
      mode.c_str(), std::chrono::duration<double>(noticed - fault).count(),
      std::chrono::duration<double>(back - fault).count(), before.size(), after.size());
  // The same objects, by id: restored from disk (a fresh belief state would give new ids).
  for (const auto& id : before)
    EXPECT_EQ(after.count(id), 1u) << id << " lost\n" << daemon.Output();
  EXPECT_GT(RestoredCount(daemon.Output()), 0) << daemon.Output();
  EXPECT_NE(daemon.Output().find("started the daemon (pid"), std::string::npos);

  const int status = daemon.Stop(SIGTERM, 20000);
  ASSERT_NE(status, -1) << daemon.Output();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << daemon.Output();
  std::filesystem::remove_all(s.dir);
}

TEST(SupervisorTest, ASegfaultingDaemonIsRestartedWithItsBeliefState) {
  ExpectRestartWithBeliefState("segfault", "was killed by signal 11");
}

TEST(SupervisorTest, ADaemonHungInAnAnnotatorIsKilledAndRestartedWithItsBeliefState) {
  ExpectRestartWithBeliefState("hang", "it hangs; killing it");
}

}  // namespace
}  // namespace sherlock
