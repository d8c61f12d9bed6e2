#include "server/daemon/supervisor.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace sherlock {
namespace {

using Clock = std::chrono::steady_clock;

__attribute__((format(printf, 1, 2))) void Log(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::fprintf(stderr, "sherlockd supervisor: ");
  std::vfprintf(stderr, format, args);
  std::fputc('\n', stderr);
  va_end(args);
}

long long Ms(Clock::duration d) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(d).count();
}

// Starts the child with the write end of a fresh pipe as its heartbeat fd; returns its pid and
// the read end, or -1.
pid_t StartChild(const std::vector<std::string>& argv, int& heartbeat_read) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    Log("cannot make the heartbeat pipe: %s", std::strerror(errno));
    return -1;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    Log("cannot fork: %s", std::strerror(errno));
    close(fds[0]);
    close(fds[1]);
    return -1;
  }
  if (pid == 0) {
    // The child: the write end survives exec; signals as a fresh process has them.
    const int writer = dup(fds[1]);  // dup clears O_CLOEXEC
    // A supervisor killed outright (SIGKILL) must not leave an orphan daemon serving.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    std::vector<std::string> args = argv;
    args.push_back("--heartbeat-fd");
    args.push_back(std::to_string(writer));
    std::vector<char*> c_args;
    for (auto& a : args) c_args.push_back(a.data());
    c_args.push_back(nullptr);
    execv("/proc/self/exe", c_args.data());
    std::fprintf(stderr, "sherlockd supervisor: cannot start the daemon: %s\n",
                 std::strerror(errno));
    _exit(127);
  }
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  heartbeat_read = fds[0];
  return pid;
}

std::string Describe(int status) {
  if (WIFSIGNALED(status)) {
    return std::string("was killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  }
  return "exited with code " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

void WriteHeartbeat(int fd) {
  const char beat = 'h';
  // Non-blocking by intent: if the supervisor is slow to read, a full pipe already says "alive".
  [[maybe_unused]] const ssize_t n = write(fd, &beat, 1);
}

int Supervise(const SupervisorOptions& options) {
  // Stop signals arrive through a signalfd, read in the same poll as the heartbeat pipe.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  sigprocmask(SIG_BLOCK, &stop_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);
  const int signals = signalfd(-1, &stop_signals, SFD_CLOEXEC | SFD_NONBLOCK);
  if (signals < 0) {
    Log("cannot watch signals: %s", std::strerror(errno));
    return 1;
  }

  auto backoff = options.initial_backoff;
  int starts = 0;
  while (true) {
    int heartbeat = -1;
    const pid_t child = StartChild(options.child_argv, heartbeat);
    if (child < 0) return 1;
    ++starts;
    Log("started the daemon (pid %d, start %d)", child, starts);
    const auto started = Clock::now();
    auto last_beat = started;
    bool beaten = false;
    bool stopping = false;
    Clock::time_point stop_requested;
    bool killed_for_hang = false;
    int status = 0;
    while (true) {
      pollfd fds[2] = {{heartbeat, POLLIN, 0}, {signals, POLLIN, 0}};
      poll(fds, 2, 100);  // a negative fd (pipe closed) is ignored
      if (fds[0].revents != 0 && heartbeat >= 0) {
        char buffer[256];
        const ssize_t n = read(heartbeat, buffer, sizeof(buffer));
        if (n > 0) {
          last_beat = Clock::now();
          beaten = true;
        } else if (n == 0) {  // the child closed it: it is exiting
          close(heartbeat);
          heartbeat = -1;
        }
      }
      signalfd_siginfo info;
      if (read(signals, &info, sizeof(info)) == static_cast<ssize_t>(sizeof(info))) {
        Log("%s received, stopping the daemon", strsignal(static_cast<int>(info.ssi_signo)));
        if (!stopping) stop_requested = Clock::now();
        stopping = true;
        kill(child, SIGTERM);
      }
      const pid_t done = waitpid(child, &status, WNOHANG);
      if (done == child) break;
      const auto now = Clock::now();
      const auto limit = beaten ? options.hang_timeout : options.startup_timeout;
      if (!killed_for_hang && now - last_beat > limit) {
        Log("no heartbeat from pid %d for %lld ms (limit %lld ms): it hangs; killing it", child,
            Ms(now - last_beat), static_cast<long long>(limit.count()));
        kill(child, SIGKILL);
        killed_for_hang = true;
      }
      if (stopping && now - stop_requested > std::chrono::seconds(20) && !killed_for_hang) {
        kill(child, SIGKILL);  // it did not stop in time
        killed_for_hang = true;
      }
    }
    if (heartbeat >= 0) close(heartbeat);
    const auto lived = Clock::now() - started;
    if (stopping) {
      Log("the daemon %s; stopped", Describe(status).c_str());
      return 0;
    }
    if (!killed_for_hang && WIFEXITED(status) &&
        (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 2)) {
      Log("the daemon %s; not restarting", Describe(status).c_str());
      return WEXITSTATUS(status);
    }
    if (lived >= options.healthy_after) backoff = options.initial_backoff;
    Log("the daemon %s after %lld ms; restarting in %lld ms", Describe(status).c_str(), Ms(lived),
        static_cast<long long>(backoff.count()));
    // Wait out the back-off, still answering a stop request.
    pollfd stop_fd{signals, POLLIN, 0};
    if (poll(&stop_fd, 1, static_cast<int>(backoff.count())) > 0) {
      Log("stop requested during the back-off");
      return 0;
    }
    backoff = std::min(backoff * 2, options.max_backoff);
  }
}

}  // namespace sherlock
