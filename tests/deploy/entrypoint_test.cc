// docker/entrypoint.sh outside a container: the same script, the same config files the image
// holds (config/, docker/sherlockd.yaml), with the binaries of this build.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "../integration/daemon_process.h"

namespace sherlock {
namespace {

using testing::BinaryPath;
using testing::ChildProcess;
using testing::TestDomain;

const std::string kEntrypoint = std::string(SHERLOCK_SOURCE_DIR) + "/docker/entrypoint.sh";

std::string TempDir() {
  char path[] = "/tmp/sherlock-entrypoint-XXXXXX";
  return mkdtemp(path);
}

// The image's environment, pointed at this checkout and build.
std::vector<std::string> ImageEnvironment(const std::string& state_dir, int domain) {
  return {"SHERLOCK_CONFIG_DIR=" + std::string(SHERLOCK_SOURCE_DIR) + "/config",
          "SHERLOCK_DAEMON_CONFIG=" + std::string(SHERLOCK_SOURCE_DIR) + "/docker/sherlockd.yaml",
          "SHERLOCK_BIN_DIR=" + std::string(SHERLOCK_BINARY_DIR) + "/bin",
          "SHERLOCK_STATE_DIR=" + state_dir, "SHERLOCK_DDS_DOMAIN=" + std::to_string(domain)};
}

// Runs the entrypoint with `args` to completion; returns the exit code, output in `out`.
int RunEntrypoint(const std::vector<std::string>& args, const std::vector<std::string>& env,
                  std::string& out, int timeout_ms = 60000) {
  std::vector<std::string> argv{"/bin/bash", kEntrypoint};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, env);
  const int status = p.Wait(timeout_ms);
  out = p.Output();
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The image's daemon config; in a sanitized build (several times slower) with the sanitizer's
// rate and annotator budget instead of its own rate_hz (LoopConfig), or OrganizedClusters
// overruns the default 200 ms on every frame and no frame reaches the belief state.
std::string DaemonConfigForThisBuild() {
  const std::string image = std::string(SHERLOCK_SOURCE_DIR) + "/docker/sherlockd.yaml";
  if (testing::TimeScale() <= 1) return image;
  std::ifstream in(image);
  std::string text;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("rate_hz:", 0) != 0) text += line + "\n";
  }
  return testing::WriteConfig(text + testing::LoopConfig(2));
}

TEST(EntrypointTest, StartsTheSupervisedDaemonFromTheConfigFolderAndAnswersAQuery) {
  const int domain = TestDomain();
  const std::string state = TempDir();
  auto env = ImageEnvironment(state, domain);
  for (std::string& e : env) {
    if (e.rfind("SHERLOCK_DAEMON_CONFIG=", 0) == 0)
      e = "SHERLOCK_DAEMON_CONFIG=" + DaemonConfigForThisBuild();
  }
  ChildProcess daemon({"/bin/bash", kEntrypoint, "sherlockd"}, env);

  // The CLI through the same entrypoint: wait until the daemon serves (its start loads the
  // knowledge base), then ask.
  std::string out;
  int code = -1;
  for (int attempt = 0; attempt < 30 && code != 0; ++attempt) {
    code = RunEntrypoint({"sherlock", "status"}, env, out);
  }
  ASSERT_EQ(code, 0) << out << "\ndaemon:\n" << daemon.Output();
  EXPECT_NE(out.find("loop:"), std::string::npos) << out;
  // Objects are believed after a few frames; until then the query answers "no match".
  code = -1;
  for (int attempt = 0; attempt < 30 && code != 0; ++attempt) {
    code = RunEntrypoint({"sherlock", "query", "--timeout-ms", "20000", "(detect (an object))"},
                         env, out);
    if (code != 0) std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  ASSERT_EQ(code, 0) << out << "\ndaemon:\n" << daemon.Output();
  EXPECT_NE(out.find("#"), std::string::npos) << "no object id in the answer:\n" << out;
  EXPECT_TRUE(std::filesystem::is_directory(state + "/belief"));
  EXPECT_NE(daemon.Output().find("sherlockd supervisor: started the daemon"), std::string::npos)
      << daemon.Output();

  // docker stop sends SIGTERM to the entrypoint's process, which is the supervisor (exec).
  const int status = daemon.Stop(SIGTERM, 20000);
  ASSERT_NE(status, -1) << "did not stop in 20 s:\n" << daemon.Output();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << daemon.Output();
  EXPECT_NE(daemon.Output().find("sherlockd: stopped"), std::string::npos) << daemon.Output();
  std::filesystem::remove_all(state);
}

TEST(EntrypointTest, AMissingPieceIsNamedWithExitCode2) {
  const std::string state = TempDir();
  auto env = ImageEnvironment(state, TestDomain());
  std::string out;
  auto with = [&](const std::string& extra) {
    auto e = env;
    e.push_back(extra);
    return e;
  };
  EXPECT_EQ(RunEntrypoint({"sherlockd"}, with("SHERLOCK_DDS_PROFILE=moon"), out), 2);
  EXPECT_NE(out.find("DDS profile 'moon' (SHERLOCK_DDS_PROFILE): no file"), std::string::npos)
      << out;
  EXPECT_EQ(RunEntrypoint({"sherlockd"}, with("SHERLOCK_DDS_PROFILE=unicast-peers"), out), 2);
  EXPECT_NE(out.find("needs SHERLOCK_DDS_INTERFACE and SHERLOCK_DDS_PEER"), std::string::npos)
      << out;
  EXPECT_EQ(RunEntrypoint({"sherlockd"}, with("SHERLOCK_DAEMON_CONFIG=/no/such.yaml"), out), 2);
  EXPECT_NE(out.find("no daemon config: /no/such.yaml"), std::string::npos) << out;
  EXPECT_EQ(RunEntrypoint({"sherlockd"}, with("SHERLOCK_CONFIG_DIR=/no/such/dir"), out), 2);
  EXPECT_NE(out.find("config folder '/no/such/dir'"), std::string::npos) << out;
  // A config error inside the daemon: the supervisor does not restart it, and passes on code 2.
  const std::string bad = state + "/bad.yaml";
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("rate_hz: 100\n", f);
    std::fclose(f);
  }
  EXPECT_EQ(RunEntrypoint({"sherlockd"}, with("SHERLOCK_DAEMON_CONFIG=" + bad), out), 2);
  EXPECT_NE(out.find("'rate_hz' is 100"), std::string::npos) << out;
  EXPECT_NE(out.find("not restarting"), std::string::npos) << out;
  std::filesystem::remove_all(state);
}

}  // namespace
}  // namespace sherlock
