#include "client/dds/thread_slice.h"

#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstring>

namespace sherlock::dds {
namespace {

// The kernel's struct sched_attr (linux/sched/types.h clashes with glibc's <sched.h>).
struct SchedAttr {
  uint32_t size;
  uint32_t sched_policy;
  uint64_t sched_flags;
  int32_t sched_nice;
  uint32_t sched_priority;
  uint64_t sched_runtime;  // SCHED_OTHER: the requested slice (0: the default)
  uint64_t sched_deadline;
  uint64_t sched_period;
  uint32_t sched_util_min;
  uint32_t sched_util_max;
};

bool GetAttr(SchedAttr& a) {
  std::memset(&a, 0, sizeof(a));
  return syscall(SYS_sched_getattr, 0, &a, sizeof(a), 0) == 0;
}

bool SetRuntime(SchedAttr a, uint64_t runtime_ns) {
  a.size = sizeof(a);
  a.sched_flags = 0;
  a.sched_runtime = runtime_ns;
  return syscall(SYS_sched_setattr, 0, &a, 0) == 0;
}

}  // namespace

ScopedShortSlices::ScopedShortSlices(std::chrono::microseconds slice) {
  SchedAttr a;
  // Only plain time-sharing threads: a real-time caller has chosen its own policy.
  if (!GetAttr(a) || a.sched_policy != SCHED_OTHER) return;
  applied_ = SetRuntime(a, static_cast<uint64_t>(std::chrono::nanoseconds(slice).count()));
}

ScopedShortSlices::~ScopedShortSlices() {
  SchedAttr a;
  if (applied_ && GetAttr(a)) SetRuntime(a, 0);
}

}  // namespace sherlock::dds
