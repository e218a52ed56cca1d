#pragma once
// Counts heap allocations in a test binary. Include from exactly ONE .cpp of
// the binary: it replaces the global operator new/delete and the C allocator
// (malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign), because
// Eigen's dynamic matrices allocate through std::malloc, not operator new.
// Everything forwards to glibc's __libc_* entry points.
//
//   const long before = pab::test::allocationCount();
//   algorithm(...);
//   EXPECT_EQ(pab::test::allocationCount() - before, 0);
//
// or with the scoped AllocationCounter below.

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace pab::test {
inline std::atomic<long>& allocationCounter() {
  static std::atomic<long> count{0};
  return count;
}
inline long allocationCount() { return allocationCounter().load(std::memory_order_relaxed); }
inline void countAllocation() { allocationCounter().fetch_add(1, std::memory_order_relaxed); }

// Allocations since construction (or the last reset()):
//   AllocationCounter counter;  realTimeFunction();  EXPECT_EQ(counter.count(), 0);
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocationCount()) {}
  long count() const { return allocationCount() - start_; }
  void reset() { start_ = allocationCount(); }

 private:
  long start_;
};
}  // namespace pab::test

extern "C" {
void* malloc(std::size_t size) {
  pab::test::countAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  pab::test::countAllocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  pab::test::countAllocation();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  pab::test::countAllocation();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  pab::test::countAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  pab::test::countAllocation();
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}

void* operator new(std::size_t size) {
  pab::test::countAllocation();
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  pab::test::countAllocation();
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return ::operator new(size, tag); }
void* operator new(std::size_t size, std::align_val_t align) {
  pab::test::countAllocation();
  if (void* p = __libc_memalign(static_cast<std::size_t>(align), size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return ::operator new(size, align); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
