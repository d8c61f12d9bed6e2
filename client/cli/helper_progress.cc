#include "client/cli/helper_progress.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace sherlock::cli {
namespace {

using Clock = std::chrono::steady_clock;

void WriteAll(int fd, const char* data, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;  // the reader went away: nothing more to do with the output
    data += w;
    n -= static_cast<size_t>(w);
  }
}

}  // namespace

int RunHelperWithProgress(const std::string& path, const std::vector<std::string>& args) {
  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0 || ::pipe(err_pipe) != 0) {
    std::fprintf(stderr, "sherlock: cannot make a pipe: %s\n", std::strerror(errno));
    return 126;
  }
  std::vector<std::string> argv_storage = args;
  argv_storage[0] = "sherlock-" + args.at(0);
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::fprintf(stderr, "sherlock: cannot start '%s': %s\n", path.c_str(), std::strerror(errno));
    return 126;
  }
  if (pid == 0) {
    ::dup2(out_pipe[1], STDOUT_FILENO);
    ::dup2(err_pipe[1], STDERR_FILENO);
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) ::close(fd);
    ::execv(path.c_str(), argv.data());
    std::fprintf(stderr, "sherlock: cannot run '%s': %s\n", path.c_str(), std::strerror(errno));
    ::_exit(126);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  // Ctrl-C goes to the whole process group: the helper handles it, this process waits.
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGTERM, SIG_IGN);

  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const std::string name = "sherlock " + args.at(0);
  const auto start = Clock::now();
  auto last_output = start;
  auto last_line = start;
  bool shown = false;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  const int targets[2] = {STDOUT_FILENO, STDERR_FILENO};
  int open_pipes = 2;
  char buffer[65536];
  while (open_pipes > 0) {
    const int ready = ::poll(fds, 2, terminal ? 200 : 100);
    if (ready < 0 && errno != EINTR) break;
    for (int i = 0; i < 2 && ready > 0; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof(buffer));
      if (n <= 0) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_pipes;
        continue;
      }
      if (shown && terminal) WriteAll(STDERR_FILENO, "\r\033[K", 4);
      shown = false;
      WriteAll(targets[i], buffer, static_cast<size_t>(n));
      last_output = Clock::now();
    }
    const auto now = Clock::now();
    if (now - last_output < std::chrono::seconds(1)) continue;
    const double s = std::chrono::duration<double>(now - start).count();
    if (terminal) {
      std::fprintf(stderr, "\r\033[K%s: running... %.1f s", name.c_str(), s);
      shown = true;
    } else if (now - last_line >= std::chrono::seconds(1)) {
      std::fprintf(stderr, "%s: running... %.0f s\n", name.c_str(), s);
      last_line = now;
    }
    std::fflush(stderr);
  }
  if (shown && terminal) WriteAll(STDERR_FILENO, "\r\033[K", 4);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace sherlock::cli
