#pragma once

// Starts sherlockd (or any command) as a child process for integration tests, and stops it.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace sherlock::testing {

/// A child process with its stdout and stderr in a file. The destructor kills what is left.
class ChildProcess {
 public:
  /// Starts `argv` (argv[0] is a path) with extra environment entries "K=V".
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Sends `signal` and waits up to `timeout_ms` for the exit; returns the exit status as
  /// waitpid gives it, or -1 if it did not exit in time.
  int Stop(int signal, int timeout_ms = 10000);
  /// Waits for the process to exit by itself; -1 on timeout.
  int Wait(int timeout_ms);
  bool running() const { return pid_ > 0; }
  /// What the process wrote so far.
  std::string Output() const;

 private:
  pid_t pid_ = -1;
  std::string log_path_;
};

/// Path of a built executable: bin/<name> under the build folder.
std::string BinaryPath(const std::string& name);

/// A DDS domain in 1..90 of the test's own, so parallel tests never meet: the same for the same
/// test and `which` (a test that needs two passes 0 and 1), held by a file lock until the process
/// ends so that no test running beside it gets it.
int TestDomain(int which = 0);

/// Runs a command to completion; returns its exit code and puts its stdout in `out`.
int RunCommand(const std::vector<std::string>& argv, std::string& out, int timeout_ms = 20000);

/// Writes `text` (a daemon config) to a fresh file under /tmp; returns its path.
std::string WriteConfig(const std::string& text);

/// Makes a fresh empty file /tmp/<prefix>-XXXXXX; returns its path.
std::string TempPath(const std::string& prefix);

/// How much longer than in the release build a daemon takes here: sanitizer builds analyse a
/// frame several times slower, so waits on a daemon's progress are multiplied by this
/// (SHERLOCK_TEST_TIME_SCALE, set by scripts/test for the ASan and TSan stages; 1 otherwise).
double TimeScale();

/// `wait` multiplied by TimeScale().
std::chrono::milliseconds Scaled(std::chrono::milliseconds wait);

/// The loop's lines of a daemon config ("rate_hz: ...\nannotator_timeout_ms: ...\n") for a test
/// that waits for the daemon to perceive: `rate_hz` divided by TimeScale() and a 3 s annotator
/// budget multiplied by it. A frame's budget is four periods (ContinuousLoop): at the release
/// rate a sanitized daemon on a loaded machine overran it, its OrganizedClusters was disabled
/// and no object was ever confirmed.
std::string LoopConfig(double rate_hz);

/// Writes the continuous pipeline with the classifier (config/models/scenes-rf.yml) to a fresh
/// file; returns its path. With it the belief state knows each object's class (the inspect rules
/// and class queries read it), and Location gives each the region of the scene's semantic map it
/// is on (the daemon gives a built-in scene its own map); task-specific experts (FlatObjects,
/// TransparentObjects, HandleDetector) are not in it: the planner adds them for the queries that
/// need them.
std::string ClassifyingPipeline();

}  // namespace sherlock::testing
