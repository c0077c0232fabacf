// Replaces every form of the global operator new/delete with malloc/free plus a counter, so a
// test can prove that a code path allocates nothing. The binary is also linked with
// -Wl,--wrap=malloc,... so direct C allocations from statically linked code (the engine, Eigen's
// dynamic matrices) are counted too.
#include "allocation_counter.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

extern "C" {
void* __real_malloc(std::size_t);
void* __real_calloc(std::size_t, std::size_t);
void* __real_realloc(void*, std::size_t);
int __real_posix_memalign(void**, std::size_t, std::size_t);
void* __real_aligned_alloc(std::size_t, std::size_t);
}

namespace {
std::atomic<bool> counting{false};
std::atomic<long long> allocations{0};

void count() noexcept {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}

void* allocate(std::size_t size) {
  count();
  return __real_malloc(size == 0 ? 1 : size);
}

void* allocate_aligned(std::size_t size, std::align_val_t align) {
  count();
  void* p = nullptr;
  const std::size_t a = std::max(static_cast<std::size_t>(align), sizeof(void*));
  return __real_posix_memalign(&p, a, size == 0 ? 1 : size) == 0 ? p : nullptr;
}
}  // namespace

extern "C" {
void* __wrap_malloc(std::size_t size) { count(); return __real_malloc(size); }
void* __wrap_calloc(std::size_t n, std::size_t size) { count(); return __real_calloc(n, size); }
void* __wrap_realloc(void* p, std::size_t size) { count(); return __real_realloc(p, size); }
int __wrap_posix_memalign(void** p, std::size_t align, std::size_t size) {
  count();
  return __real_posix_memalign(p, align, size);
}
void* __wrap_aligned_alloc(std::size_t align, std::size_t size) { count(); return __real_aligned_alloc(align, size); }
}

namespace snakeplan::test_support {
void AllocationCounter::start() noexcept {
  allocations.store(0);
  counting.store(true);
}
long long AllocationCounter::stop() noexcept {
  counting.store(false);
  return allocations.load();
}
}  // namespace snakeplan::test_support

void* operator new(std::size_t size) {
  if (void* p = allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  if (void* p = allocate_aligned(size, align)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) {
  if (void* p = allocate_aligned(size, align)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  return allocate_aligned(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  return allocate_aligned(size, align);
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
