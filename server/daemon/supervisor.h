#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace sherlock {

/// How `sherlockd --supervise` watches the real daemon.
struct SupervisorOptions {
  /// The daemon's command line; "--heartbeat-fd N" is appended for each start.
  std::vector<std::string> child_argv;
  /// No heartbeat for this long after the first one: the daemon hangs and is killed. Default: 10 s.
  std::chrono::milliseconds hang_timeout{10000};
  /// Time allowed from start to the first heartbeat (the knowledge base loads). Default: 120 s.
  std::chrono::milliseconds startup_timeout{120000};
  /// Wait before the first restart; doubles on each quick crash, up to max_backoff. Default: 0.5 s.
  std::chrono::milliseconds initial_backoff{500};
  std::chrono::milliseconds max_backoff{30000};
  /// A child that ran this long resets the back-off. Default: 60 s.
  std::chrono::milliseconds healthy_after{60000};
};

/// Runs the daemon as a child and restarts it when it crashes (a signal or an unexpected exit
/// code) or hangs (no heartbeat byte on its pipe in time: the continuous loop writes one per
/// iteration, so an annotator that never returns stops them). Exits when the child exits 0
/// (it was stopped) or 2 (its config is wrong: restarting cannot help), and forwards SIGTERM and
/// SIGINT to it. Returns the exit code for main. Call from a single-threaded process.
int Supervise(const SupervisorOptions& options);

/// The child's side: writes a heartbeat byte to `fd` (never blocks; a full pipe is fine).
void WriteHeartbeat(int fd);

}  // namespace sherlock
