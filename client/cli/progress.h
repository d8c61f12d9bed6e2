#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <ostream>
#include <streambuf>
#include <string>
#include <thread>

namespace sherlock::cli {

/// Whether commands show progress: with --progress, or when stderr is a terminal.
bool ProgressWanted(bool flag);

/// Says on stderr what a command is waiting for once it has taken more than a second, and how
/// long it has waited: "sherlock snapshot: waiting for the snapshot... 2.0 s". On a terminal the
/// line is rewritten in place and cleared when the command goes on; otherwise a line a second.
/// Disabled (no thread, nothing printed) unless `enabled`.
/// Thread-safety: Set() from any thread.
class Progress {
 public:
  Progress(std::string command, bool enabled);
  ~Progress();  // stops and clears the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// What the command does now ("waiting for sherlockd"); the clock starts again.
  void Set(const std::string& phase);
  /// Nothing more to show (the command prints its results now).
  void Done();

 private:
  void Run();

  const std::string command_;
  const bool enabled_;
  const bool terminal_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::string phase_;                              // guarded by mu_
  std::chrono::steady_clock::time_point started_;  // guarded by mu_
  bool shown_ = false;                             // a line is on the terminal (guarded by mu_)
  bool stopping_ = false;                          // guarded by mu_
  std::thread thread_;
};

/// A stream that writes through to `target` and ends `progress` (clearing its line) before the
/// first character, so that a command's output never lands on a progress line.
class OutputAfterProgress : public std::ostream {
 public:
  OutputAfterProgress(std::ostream& target, Progress& progress);

 private:
  class Buffer : public std::streambuf {
   public:
    Buffer(std::streambuf* target, Progress& progress) : target_(target), progress_(progress) {}

   protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
    int sync() override { return target_->pubsync(); }

   private:
    std::streambuf* target_;
    Progress& progress_;
  };
  Buffer buffer_;
};

}  // namespace sherlock::cli
