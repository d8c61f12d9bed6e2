#include "engine/pipeline/parallel_for.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>

#include "engine/pipeline/thread_pool.h"

namespace sherlock {
namespace {

// Lives as long as its last holder: a worker may start its task after the call has returned
// (every chunk taken by then), and must then find nothing to do without touching `body`. Chunks
// are taken under the mutex: a call has a few dozen, and a lock makes "no chunk is running" and
// "none will start" one observation.
struct Chunks {
  int count = 0;
  int begin = 0, end = 0, grain = 1;
  const std::function<void(int, int)>* body = nullptr;  // valid while a chunk runs
  std::mutex mu;
  std::condition_variable cv;
  int next = 0;                // under mu: the next chunk to take
  int running = 0;             // under mu
  std::exception_ptr failure;  // under mu: the first exception of a chunk; no chunk starts after

  bool Done() const { return running == 0 && (next == count || failure); }

  // Takes and runs chunks until none is left.
  void Work() {
    std::unique_lock lock(mu);
    while (next < count && !failure) {
      const int from = begin + next * grain;
      ++next;
      ++running;
      lock.unlock();
      std::exception_ptr thrown;
      try {
        (*body)(from, std::min(end, from + grain));
      } catch (...) {
        thrown = std::current_exception();
      }
      lock.lock();
      if (thrown && !failure) failure = thrown;
      --running;
    }
    if (Done()) cv.notify_all();
  }
};

}  // namespace

void ParallelFor(ThreadPool* pool, int begin, int end, int grain,
                 const std::function<void(int, int)>& body) {
  if (end <= begin) return;
  grain = std::max(1, grain);
  const int count = (end - begin + grain - 1) / grain;
  if (pool == nullptr || count == 1) {
    for (int from = begin; from < end; from += grain) body(from, std::min(end, from + grain));
    return;
  }
  auto chunks = std::make_shared<Chunks>();
  chunks->count = count;
  chunks->begin = begin;
  chunks->end = end;
  chunks->grain = grain;
  chunks->body = &body;
  const int helpers = std::min(pool->size(), count - 1);
  for (int i = 0; i < helpers; ++i) pool->Submit([chunks] { chunks->Work(); });
  chunks->Work();
  std::unique_lock lock(chunks->mu);
  chunks->cv.wait(lock, [&] { return chunks->Done(); });
  if (chunks->failure) std::rethrow_exception(chunks->failure);
}

}  // namespace sherlock
