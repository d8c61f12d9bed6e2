#pragma once

#include <functional>

namespace sherlock {

class ThreadPool;

/// Runs body(chunk_begin, chunk_end) over [begin, end) in chunks of `grain` (the last may be
/// shorter), on the calling thread and on whichever of `pool`'s workers are free, and returns when
/// every chunk is done. The calling thread works too and takes every chunk no worker has taken:
/// a pool whose workers are all busy (or none: pool == nullptr) costs nothing but the loop, and a
/// task that calls ParallelFor from inside the same pool cannot deadlock. Chunks may run in any
/// order and at the same time, so `body` must write only what its own chunk owns.
/// A grain below 1 counts as 1. When a chunk throws, no chunk starts after it, and the first
/// exception is rethrown on the calling thread once the running chunks are done.
void ParallelFor(ThreadPool* pool, int begin, int end, int grain,
                 const std::function<void(int, int)>& body);

}  // namespace sherlock
