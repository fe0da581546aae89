// Counting heap allocations, for tests that assert a hot path allocates nothing.
//
//   impnav::testsupport::AllocationCounter counter;   // starts counting on this thread
//   computeArmTerms(model, q, qd, terms);
//   EXPECT_EQ(counter.stop(), 0u);                     // allocations made in between
//
// The replacement global operator new / delete (every form: plain, array, nothrow, aligned) and,
// on glibc, malloc / calloc / realloc (through which Eigen's dynamic matrices allocate) are
// defined once for the whole test binary, in tests/support/alloc_counter_test.cpp; this header
// only declares the switch. They count the calling thread's allocations while a counter is
// running, and forward to the C library's allocator. Under AddressSanitizer malloc is not
// replaced (the sanitizer owns it); operator new still is (mallocCounted() says which).
// Free of GoogleTest.
#pragma once

#include <cstddef>

namespace impnav::testsupport {

// Starts or stops counting on this thread; stopAllocationCount returns the count since start.
void startAllocationCount();
std::size_t stopAllocationCount();

// Whether malloc/calloc/realloc are counted as well as operator new (glibc, no sanitizer).
bool mallocCounted();

// RAII form: counts from construction to stop() (or destruction). Not nestable.
class AllocationCounter {
 public:
  AllocationCounter() { startAllocationCount(); }
  ~AllocationCounter() {
    if (running_) stopAllocationCount();
  }
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  std::size_t stop() {
    running_ = false;
    return stopAllocationCount();
  }

 private:
  bool running_ = true;
};

// Allocations made by f() on this thread.
template <class F>
std::size_t countAllocations(F&& f) {
  AllocationCounter counter;
  f();
  return counter.stop();
}

}  // namespace impnav::testsupport
