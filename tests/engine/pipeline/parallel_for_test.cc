#include "engine/pipeline/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "engine/pipeline/thread_pool.h"

namespace sherlock {
namespace {

// Each index of the range once, whatever the grain, with workers and without.
TEST(ParallelFor, CoversEveryIndexOnce) {
  ThreadPool pool(2);
  for (ThreadPool* p : {&pool, static_cast<ThreadPool*>(nullptr)}) {
    for (int grain : {1, 3, 32, 1000}) {
      std::vector<std::atomic<int>> seen(101);
      ParallelFor(p, 5, 106, grain, [&](int from, int to) {
        EXPECT_LE(to - from, grain);
        for (int i = from; i < to; ++i) ++seen[i - 5];
      });
      for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i].load(), 1) << i << " " << grain;
    }
  }
  int calls = 0;
  ParallelFor(&pool, 3, 3, 8, [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

// An idle worker takes chunks. A chunk on the calling thread waits (10 s at most) until a worker
// has run one, so the caller cannot finish the loop alone before a worker starts; a worker may
// as well take every chunk itself.
TEST(ParallelFor, IdleWorkersShareTheLoop) {
  ThreadPool pool(2);
  std::atomic<bool> worker_ran{false};
  const auto caller = std::this_thread::get_id();
  ParallelFor(&pool, 0, 16, 1, [&](int, int) {
    if (std::this_thread::get_id() != caller) {
      worker_ran = true;
      return;
    }
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!worker_ran && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  EXPECT_TRUE(worker_ran);
}

// Called from the pool's only worker, the loop's helper task waits behind it: the caller runs
// every chunk itself and returns; the helper, run later, finds nothing left and touches nothing
// of the finished call (ASan would see it).
TEST(ParallelFor, FromInsideABusyPoolRunsOnTheCaller) {
  ThreadPool pool(1);
  std::promise<std::set<std::thread::id>> result;
  pool.Submit([&] {
    std::set<std::thread::id> threads;
    ParallelFor(&pool, 0, 10, 1, [&](int, int) { threads.insert(std::this_thread::get_id()); });
    result.set_value(threads);
  });
  auto future = result.get_future();
  ASSERT_EQ(future.wait_for(std::chrono::seconds(30)), std::future_status::ready);
  EXPECT_EQ(future.get().size(), 1u);
}

// The first exception reaches the caller; no chunk starts after it. Chunk 0, the first taken,
// throws at once; the others take 2 ms each, so all 1000 would take a second or more: only a
// thrower stalled for half of that would let half of them start.
TEST(ParallelFor, AThrowingChunkStopsTheLoop) {
  ThreadPool pool(2);
  std::atomic<int> started{0};
  EXPECT_THROW(ParallelFor(&pool, 0, 1000, 1,
                           [&](int from, int) {
                             ++started;
                             if (from == 0) throw std::runtime_error("chunk 0");
                             std::this_thread::sleep_for(std::chrono::milliseconds(2));
                           }),
               std::runtime_error);
  EXPECT_LT(started.load(), 500);
  // Without workers too.
  EXPECT_THROW(ParallelFor(nullptr, 0, 4, 1, [](int, int) { throw std::runtime_error("x"); }),
               std::runtime_error);
}

}  // namespace
}  // namespace sherlock
