#include "client/cli/progress.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>

namespace sherlock::cli {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kQuiet = std::chrono::seconds(1);  // nothing is shown for shorter waits

}  // namespace

bool ProgressWanted(bool flag) { return flag || ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::string command, bool enabled)
    : command_(std::move(command)),
      enabled_(enabled),
      terminal_(::isatty(STDERR_FILENO) == 1),
      started_(Clock::now()) {
  if (enabled_) thread_ = std::thread([this] { Run(); });
}

Progress::~Progress() {
  Done();
  if (thread_.joinable()) thread_.join();
}

void Progress::Set(const std::string& phase) {
  std::lock_guard lock(mu_);
  phase_ = phase;
  started_ = Clock::now();
}

void Progress::Done() {
  {
    std::lock_guard lock(mu_);
    if (stopping_) return;
    stopping_ = true;
    if (shown_ && terminal_) std::fputs("\r\033[K", stderr);  // clear the line in place
    shown_ = false;
  }
  cv_.notify_all();
}

void Progress::Run() {
  // Ctrl-C and SIGTERM are for the commands that wait for them (watch, track), never this thread.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::unique_lock lock(mu_);
  auto next_line = kQuiet;  // off a terminal: one line per whole second waited
  while (!stopping_) {
    cv_.wait_for(lock, terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(100),
                 [this] { return stopping_; });
    if (stopping_ || phase_.empty()) continue;
    const auto waited = Clock::now() - started_;
    if (waited < kQuiet) {
      next_line = kQuiet;
      continue;
    }
    const double s = std::chrono::duration<double>(waited).count();
    if (terminal_) {
      std::fprintf(stderr, "\r\033[K%s: %s... %.1f s", command_.c_str(), phase_.c_str(), s);
      shown_ = true;
    } else if (waited >= next_line) {
      std::fprintf(stderr, "%s: %s... %.0f s\n", command_.c_str(), phase_.c_str(), s);
      next_line += std::chrono::seconds(1);
    }
    std::fflush(stderr);
  }
}

OutputAfterProgress::OutputAfterProgress(std::ostream& target, Progress& progress)
    : std::ostream(nullptr), buffer_(target.rdbuf(), progress) {
  rdbuf(&buffer_);
}

OutputAfterProgress::Buffer::int_type OutputAfterProgress::Buffer::overflow(int_type c) {
  progress_.Done();
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  return target_->sputc(traits_type::to_char_type(c));
}

std::streamsize OutputAfterProgress::Buffer::xsputn(const char* s, std::streamsize n) {
  progress_.Done();
  return target_->sputn(s, n);
}

}  // namespace sherlock::cli
