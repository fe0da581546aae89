// The counting allocator of tests/support/alloc_counter.hpp: replacement global operator new /
// delete and (glibc, no sanitizer) malloc / calloc / realloc / free, defined in this one
// translation unit of impnav_tests; plus the tests that the counter sees what it must.
#include "support/alloc_counter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "support/sanitized.hpp"

#if defined(__GLIBC__) && !IMPNAV_SANITIZED
#define IMPNAV_COUNT_MALLOC 1
#endif

namespace {

// Constant-initialised thread-locals: reading them never allocates.
thread_local bool t_counting = false;
thread_local std::size_t t_count = 0;

inline void note() {
  if (t_counting) ++t_count;
}

}  // namespace

#ifdef IMPNAV_COUNT_MALLOC
// glibc's own entry points: the replacements below forward to them.
extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t n, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
void __libc_free(void* p) noexcept;

void* malloc(std::size_t size) noexcept {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  note();
  return __libc_realloc(p, size);
}
void free(void* p) noexcept { __libc_free(p); }
}
namespace {
inline void* rawAlloc(std::size_t size) { return __libc_malloc(size); }
inline void rawFree(void* p) { __libc_free(p); }
}  // namespace
#else
namespace {
inline void* rawAlloc(std::size_t size) { return std::malloc(size); }
inline void rawFree(void* p) { std::free(p); }
}  // namespace
#endif

namespace {

void* countedNew(std::size_t size) {
  note();
  if (void* p = rawAlloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

void* countedAlignedNew(std::size_t size, std::align_val_t align) {
  note();
  void* p = nullptr;
  const std::size_t a = std::max(static_cast<std::size_t>(align), sizeof(void*));
  if (posix_memalign(&p, a, size ? size : 1) != 0) throw std::bad_alloc();
  return p;
}

}  // namespace

void* operator new(std::size_t size) { return countedNew(size); }
void* operator new[](std::size_t size) { return countedNew(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return countedNew(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return countedNew(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t align) {
  return countedAlignedNew(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return countedAlignedNew(size, align);
}
void* operator new(std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  try {
    return countedAlignedNew(size, align);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  try {
    return countedAlignedNew(size, align);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { rawFree(p); }
void operator delete[](void* p) noexcept { rawFree(p); }
void operator delete(void* p, std::size_t) noexcept { rawFree(p); }
void operator delete[](void* p, std::size_t) noexcept { rawFree(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { rawFree(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { rawFree(p); }
void operator delete(void* p, std::align_val_t) noexcept { rawFree(p); }
void operator delete[](void* p, std::align_val_t) noexcept { rawFree(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { rawFree(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { rawFree(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { rawFree(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { rawFree(p); }

namespace impnav::testsupport {

void startAllocationCount() {
  t_count = 0;
  t_counting = true;
}

std::size_t stopAllocationCount() {
  t_counting = false;
  return t_count;
}

bool mallocCounted() {
#ifdef IMPNAV_COUNT_MALLOC
  return true;
#else
  return false;
#endif
}

namespace {

// Keeps the compiler from eliding an allocation/deallocation pair.
template <class T>
void escape(T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

TEST(AllocationCounter, CountsOperatorNewAndContainers) {
  const std::size_t n = countAllocations([] {
    auto p = std::make_unique<double>(1.0);
    escape(p);
    std::vector<int> v(100, 1);
    escape(v);
    auto* a = new (std::align_val_t{64}) double[4];
    escape(a);
    ::operator delete[](a, std::align_val_t{64});
  });
  EXPECT_EQ(n, 3u);
}

TEST(AllocationCounter, CountsEigenDynamicMatricesThroughMalloc) {
  if (!mallocCounted()) GTEST_SKIP() << "malloc is not replaced in this build (sanitizer)";
  const std::size_t n = countAllocations([] {
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(20, 20);
    escape(A);
    void* p = std::malloc(16);
    escape(p);
    std::free(p);
  });
  EXPECT_EQ(n, 2u);
}

TEST(AllocationCounter, CountsNothingWhenStoppedOrForFixedSizeEigen) {
  AllocationCounter counter;
  Eigen::Matrix3d A = Eigen::Matrix3d::Random();
  Eigen::Vector3d b = A.partialPivLu().solve(Eigen::Vector3d::Ones());
  escape(b);
  EXPECT_EQ(counter.stop(), 0u);
  auto p = std::make_unique<int>(3);  // after stop(): not counted
  escape(p);
  EXPECT_EQ(stopAllocationCount(), 0u);
}

}  // namespace
}  // namespace impnav::testsupport
