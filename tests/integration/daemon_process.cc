#include "daemon_process.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

namespace sherlock::testing {
namespace {

pid_t Spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env, int out_fd) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // Child: only async-signal-safe work until exec.
  dup2(out_fd, STDOUT_FILENO);
  dup2(out_fd, STDERR_FILENO);
  for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  execv(args[0], args.data());
  _exit(127);
}

int WaitFor(pid_t pid, int timeout_ms) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (true) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (std::chrono::steady_clock::now() > give_up) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv,
                           const std::vector<std::string>& env) {
  char path[] = "/tmp/sherlock-child-XXXXXX";
  const int fd = mkstemp(path);
  log_path_ = path;
  pid_ = Spawn(argv, env, fd);
  close(fd);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) Stop(SIGKILL, 5000);
  unlink(log_path_.c_str());
}

int ChildProcess::Stop(int signal, int timeout_ms) {
  if (pid_ <= 0) return -1;
  kill(pid_, signal);
  const int status = WaitFor(pid_, timeout_ms);
  if (status != -1) pid_ = -1;
  return status;
}

int ChildProcess::Wait(int timeout_ms) {
  if (pid_ <= 0) return -1;
  const int status = WaitFor(pid_, timeout_ms);
  if (status != -1) pid_ = -1;
  return status;
}

std::string ChildProcess::Output() const {
  std::ifstream in(log_path_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string BinaryPath(const std::string& name) {
  return std::string(SHERLOCK_BINARY_DIR) + "/bin/" + name;
}

int TestDomain(int which) {
  // Per test and `which`, one domain, the same on every call.
  static std::map<std::string, int> taken;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string key =
      std::string(info->test_suite_name()) + "." + info->name() + "#" + std::to_string(which);
  if (const auto it = taken.find(key); it != taken.end()) return it->second;
  constexpr int kDomains = 90;
  const int first = static_cast<int>(std::hash<std::string>{}(key) % kDomains);
  // The hash alone gave nine pairs of the 45 integration tests one domain (a plain daemon of
  // TaskTest answered the client SecurityTest expected to see nothing), so each domain is also
  // held by an exclusive lock on a file until this process ends: a test running beside this
  // one (ctest -j) takes the next free domain.
  for (int k = 0; k < kDomains; ++k) {
    const int domain = 1 + (first + k) % kDomains;
    const std::string path = "/tmp/sherlock-test-domain-" + std::to_string(domain) + ".lock";
    const int fd = open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) {  // fd stays open: the lock lasts with the process
      taken[key] = domain;
      return domain;
    }
    close(fd);
  }
  ADD_FAILURE() << "all " << kDomains << " test domains are held by other test processes";
  return 1 + first;
}

int RunCommand(const std::vector<std::string>& argv, std::string& out, int timeout_ms) {
  char path[] = "/tmp/sherlock-cmd-XXXXXX";
  const int fd = mkstemp(path);
  const pid_t pid = Spawn(argv, {}, fd);
  close(fd);
  int status = WaitFor(pid, timeout_ms);
  if (status == -1) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    status = -1;
  }
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  out = s.str();
  unlink(path);
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string WriteConfig(const std::string& text) {
  char path[] = "/tmp/sherlockd-config-XXXXXX";
  const int fd = mkstemp(path);
  close(fd);
  std::ofstream(path) << text;
  return path;
}

std::string TempPath(const std::string& prefix) {
  std::string pattern = "/tmp/" + prefix + "-XXXXXX";
  close(mkstemp(pattern.data()));
  return pattern;
}

double TimeScale() {
  const char* s = std::getenv("SHERLOCK_TEST_TIME_SCALE");
  return s != nullptr && std::atof(s) >= 1 ? std::atof(s) : 1.0;
}

std::chrono::milliseconds Scaled(std::chrono::milliseconds wait) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(wait.count() * TimeScale()));
}

std::string LoopConfig(double rate_hz) {
  const auto budget =
      std::min<std::int64_t>(Scaled(std::chrono::milliseconds(3000)).count(), 60000);
  std::ostringstream lines;
  lines << "rate_hz: " << rate_hz / TimeScale() << "\nannotator_timeout_ms: " << budget << "\n";
  return lines.str();
}

std::string ClassifyingPipeline() {
  const std::string path = TempPath("sherlock-classifying-pipeline");
  std::ofstream(path) << "name: classifying\nannotators:\n"
                      << "  - DepthToCloud\n  - OrganizedNormals\n  - SupportPlanes\n"
                      << "  - OrganizedClusters\n  - Color\n  - Geometry\n  - Shape\n"
                      << "  - VfhDescriptor\n  - Classifier\n  - Location\n";
  return path;
}

}  // namespace sherlock::testing
