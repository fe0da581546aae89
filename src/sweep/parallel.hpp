// A small thread pool for a sweep's independent pieces of work (scenes, runs).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace impnav::sweep_detail {

// Runs fn(context, i) for i in [begin, end) on `threads` threads (the caller's among them);
// `tick(done)` is called from the calling thread after each item it finishes.
template <class MakeContext, class Fn>
void parallelFor(std::size_t begin, std::size_t end, int threads, MakeContext make, Fn fn,
                 const std::function<void(std::size_t)>& tick = {}) {
  std::atomic<std::size_t> next{begin}, done{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](bool caller) {
    try {
      auto context = make();
      for (;;) {
        const std::size_t i = next.fetch_add(1);
        if (i >= end) break;
        fn(context, i);
        const std::size_t d = done.fetch_add(1) + 1;
        if (caller && tick) tick(d);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(end);
    }
  };
  const std::size_t n = end > begin ? end - begin : 0;
  const std::size_t wanted = static_cast<std::size_t>(std::max(threads, 1));
  const int helpers = static_cast<int>(std::min(wanted, std::max<std::size_t>(n, 1))) - 1;
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(helpers));
  for (int t = 0; t < helpers; ++t) pool.emplace_back(work, false);
  work(true);
  for (std::thread& t : pool) t.join();
  if (tick) tick(done.load());
  if (error) std::rethrow_exception(error);
}

}  // namespace impnav::sweep_detail
