// Disk full while persisting: the belief state lives on a small tmpfs the test mounts (root
// only; without root the test FAILS saying so, unless SHERLOCK_SKIP_MOUNT=1 asks to skip it
// visibly). The tmpfs is filled: sherlockd reports the failed persist and keeps serving; space
// is freed: the next persist succeeds (the unsaved changes were kept and retried); a SIGKILL
// then loses nothing: the restarted daemon has the same objects.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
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
using testing::BelievedIds;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::RestoredCount;
using testing::TestDomain;
using testing::WaitForBelievedIds;
using Clock = std::chrono::steady_clock;

bool WaitFor(const ChildProcess& p, const std::string& text, std::chrono::seconds limit) {
  const auto give_up = Clock::now() + limit;
  while (p.Output().find(text) == std::string::npos) {
    if (Clock::now() > give_up) return false;
    std::this_thread::sleep_for(100ms);
  }
  return true;
}

TEST(DiskFullTest, AFullDiskIsReportedRetriedAndNothingAcknowledgedIsLost) {
  if (const char* skip = std::getenv("SHERLOCK_SKIP_MOUNT"); skip && std::string(skip) == "1") {
    GTEST_SKIP() << "SHERLOCK_SKIP_MOUNT=1: the disk-full test was asked not to run";
  }
  ASSERT_EQ(geteuid(), 0u) << "this test mounts a small tmpfs: run it as root (CI does), or set "
                              "SHERLOCK_SKIP_MOUNT=1 to skip it visibly";
  char path[] = "/tmp/sherlock-diskfull-XXXXXX";
  const std::string dir = mkdtemp(path);
  const std::string disk = dir + "/disk";
  std::filesystem::create_directory(disk);
  ASSERT_EQ(mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=4m"), 0) << std::strerror(errno);
  const std::string config = dir + "/sherlockd.yaml";
  std::ofstream(config) << "source: {type: scene, scene: breakfast, cached_frames: 4}\n"
                        << "pipeline: continuous\nrate_hz: 4\n"
                        << "persistence_dir: " << disk << "/belief\n";
  const int domain = TestDomain();
  const std::vector<std::string> argv{BinaryPath("sherlockd"), "--config", config, "--domain",
                                      std::to_string(domain)};
  {
    ChildProcess daemon(argv);
    ASSERT_FALSE(WaitForBelievedIds(domain, 90s).empty()) << daemon.Output();
    // Fill the disk to the last byte.
    {
      std::ofstream filler(disk + "/filler", std::ios::binary);
      const std::string block(64 * 1024, 'x');
      while (filler.write(block.data(), static_cast<std::streamsize>(block.size()))) {
      }
    }
    {
      std::ofstream filler(disk + "/filler2", std::ios::binary);
      while (filler.put('x')) {
      }
    }
    ASSERT_TRUE(WaitFor(daemon, "sherlockd: persisting the belief state:", 30s))
        << "no report of the full disk:\n"
        << daemon.Output();
    // Still serving on a full disk.
    EXPECT_FALSE(BelievedIds(domain).empty()) << daemon.Output();
    std::filesystem::remove(disk + "/filler");
    std::filesystem::remove(disk + "/filler2");
    std::this_thread::sleep_for(3s);  // a dozen frames: persists retried on free space
    const std::set<std::string> before =
        WaitForBelievedIds(domain, 90s);  // one query may time out (ASan)
    ASSERT_FALSE(before.empty());
    std::this_thread::sleep_for(1s);
    daemon.Stop(SIGKILL);
    ChildProcess again(argv);
    const std::set<std::string> after = WaitForBelievedIds(domain, 90s);
    for (const auto& id : before) EXPECT_EQ(after.count(id), 1u) << id << " lost";
    ASSERT_TRUE(WaitFor(again, "objects believed", 60s)) << again.Output();
    EXPECT_GT(RestoredCount(again.Output()), 0) << again.Output();
  }
  umount(disk.c_str());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sherlock
