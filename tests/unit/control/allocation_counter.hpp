#pragma once
// Counts heap allocations of the test binary. Replaces the global operator
// new/delete AND the C allocator (malloc, calloc, realloc, aligned variants),
// because Eigen's dynamic matrices allocate through std::malloc, not through
// operator new. Both forward to glibc's __libc_* entry points, so nothing is
// counted twice. Include in exactly one translation unit per test binary (each
// control test binary is one .cpp). Use:
//   AllocationCounter counter;   // starts counting
//   realTimeFunction();
//   EXPECT_EQ(counter.count(), 0);

#include <malloc.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t) noexcept;
void* __libc_calloc(std::size_t, std::size_t) noexcept;
void* __libc_realloc(void*, std::size_t) noexcept;
void* __libc_memalign(std::size_t, std::size_t) noexcept;
void __libc_free(void*) noexcept;
}

namespace pab::test {
inline std::atomic<long> g_allocations{0};
inline void countAllocation() { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace pab::test

extern "C" {
void* malloc(std::size_t size) noexcept {
  pab::test::countAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  pab::test::countAllocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  pab::test::countAllocation();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  pab::test::countAllocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept { return memalign(alignment, size); }
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  void* p = memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) noexcept { __libc_free(p); }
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
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

namespace pab::test {
// Allocations since construction (or the last reset()).
class AllocationCounter {
 public:
  AllocationCounter() : start_(g_allocations.load()) {}
  long count() const { return g_allocations.load() - start_; }
  void reset() { start_ = g_allocations.load(); }

 private:
  long start_;
};
}  // namespace pab::test
