// The one way the library runs work on several threads: `worker` pulls jobs from a queue the
// caller owns (typically an atomic index) until none is left, on `threads` threads.
//
// Every worker runs under the calling thread's stop token (common/interrupt.h), so a per-call
// interrupt reaches the whole pool. Threads are std::jthread, joined on every way out. A
// thread that cannot be created leaves the work to those that could, and to this thread when
// none could: the results never depend on how many threads ran.
#pragma once

#include <algorithm>
#include <cstddef>
#include <system_error>
#include <thread>
#include <vector>

#include "gaitcont/common/interrupt.h"

namespace gaitcont::internal {

// The thread count for `jobs` jobs: `requested` (0 = the machine's cores), at least 1 and at
// most one per job.
inline int PoolSize(int requested, std::size_t jobs) {
  int n = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  const int most = static_cast<int>(std::min<std::size_t>(std::max<std::size_t>(jobs, 1), 1 << 16));
  return std::clamp(n, 1, most);
}

// Runs worker() on `threads` threads (on this thread alone when threads <= 1) and returns when
// every call has returned. `worker` must not throw (catch and record inside it).
template <class Worker>
void RunOnThreads(int threads, const Worker& worker) {
  if (threads <= 1) {
    worker();
    return;
  }
  const std::stop_token token = CurrentStopToken();
  auto run = [&worker, token] {
    const InterruptScope scope(token);
    worker();
  };
  std::vector<std::jthread> pool;
  try {
    pool.reserve(static_cast<std::size_t>(threads));
    for (int k = 0; k < threads; ++k) pool.emplace_back(run);
  } catch (const std::system_error&) {
    if (pool.empty()) worker();
  } catch (const std::bad_alloc&) {
    if (pool.empty()) worker();
  }
  pool.clear();  // joins
}

}  // namespace gaitcont::internal
