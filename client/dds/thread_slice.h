#pragma once

#include <chrono>

namespace sherlock::dds {

/// Asks the kernel (Linux >= 6.12, EEVDF) for short CPU time slices on the calling thread while
/// this object lives; threads it creates meanwhile inherit them (DDS's receive and event threads
/// made by the first participant, a service's own threads). Why: on a small machine a query
/// thread that wakes while a CPU-bound pipeline thread runs otherwise waits for that thread's
/// slice (about 3 ms) to end; with a short slice of its own its deadline comes first and it
/// runs at once. CPU shares (nice) are unchanged, so the pipeline keeps its rate under load.
/// Unprivileged; best effort: a kernel without custom slices keeps its defaults.
class ScopedShortSlices {
 public:
  explicit ScopedShortSlices(std::chrono::microseconds slice);
  ~ScopedShortSlices();  // the calling thread gets the default slice again; its children keep
                         // theirs
  ScopedShortSlices(const ScopedShortSlices&) = delete;
  ScopedShortSlices& operator=(const ScopedShortSlices&) = delete;

 private:
  bool applied_ = false;
};

/// The slice latency-sensitive DDS threads ask for: the kernel's minimum is 0.1 ms.
inline constexpr std::chrono::microseconds kLatencySlice{200};

}  // namespace sherlock::dds
