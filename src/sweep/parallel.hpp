// A small thread pool for a sweep's independent pieces of work (scenes, runs).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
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

// Runs fn(context, i, result) for i in [begin, end) on `threads` threads and hands the results to
// deliver(i, result) in the order of i, one call at a time, each as soon as all before it are
// delivered. Memory stays bounded: a worker does not start item i before item i - window is
// delivered. Once stop() is true no further item starts; the ones in progress finish and are
// delivered. Returns the end of the delivered prefix ([begin, returned) were all delivered).
// `tick(done)` is called from the calling thread after each item it finishes.
template <class T, class MakeContext, class Fn, class Deliver, class Stop>
std::size_t orderedParallelFor(std::size_t begin, std::size_t end, int threads,
                               std::size_t window, MakeContext make, Fn fn, Deliver deliver,
                               Stop stop, const std::function<void(std::size_t)>& tick = {}) {
  std::mutex m;
  std::condition_variable room;
  std::size_t next = begin, delivered = begin, done = 0;
  bool delivering = false, failed = false;
  std::exception_ptr error;
  std::vector<std::optional<T>> slots(window);
  // Delivers what is ready, in order; called with `lock` held, by one thread at a time.
  auto flush = [&](std::unique_lock<std::mutex>& lock) {
    while (!delivering && !failed && slots[delivered % window]) {
      delivering = true;
      T result = std::move(*slots[delivered % window]);
      slots[delivered % window].reset();
      const std::size_t i = delivered;
      lock.unlock();
      try {
        deliver(i, result);
      } catch (...) {
        lock.lock();
        delivering = false;
        throw;
      }
      lock.lock();
      ++delivered;
      delivering = false;
      room.notify_all();
    }
  };
  auto work = [&](bool caller) {
    try {
      auto context = make();
      for (;;) {
        std::size_t i = 0;
        {
          std::unique_lock<std::mutex> lock(m);
          while (!failed && next < end && next >= delivered + window && !stop())
            room.wait_for(lock, std::chrono::milliseconds(50));
          if (failed || next >= end || stop()) break;
          i = next++;
        }
        T result{};
        fn(context, i, result);
        std::unique_lock<std::mutex> lock(m);
        ++done;
        slots[i % window] = std::move(result);
        flush(lock);
        const std::size_t d = done;
        lock.unlock();
        if (caller && tick) tick(d);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(m);
      if (!error) error = std::current_exception();
      failed = true;
      room.notify_all();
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
  if (error) std::rethrow_exception(error);
  if (tick) tick(done);
  return delivered;
}

}  // namespace impnav::sweep_detail
