#include "allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

#include <malloc.h>

namespace {
std::atomic<std::size_t> g_allocations{0};
std::atomic<std::size_t> g_mallocs{0};
std::atomic<std::size_t> g_live{0};
std::atomic<std::size_t> g_peak{0};

[[maybe_unused]] void* taken(void* p) {
  if (p == nullptr) return p;
  const std::size_t live = g_live.fetch_add(malloc_usable_size(p), std::memory_order_relaxed) + malloc_usable_size(p);
  std::size_t peak = g_peak.load(std::memory_order_relaxed);
  while (live > peak && !g_peak.compare_exchange_weak(peak, live, std::memory_order_relaxed)) {
  }
  return p;
}
[[maybe_unused]] void given(void* p) {
  if (p != nullptr) g_live.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
}

void* countedAllocate(std::size_t size, std::size_t alignment) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  void* p = nullptr;
  if (alignment <= alignof(std::max_align_t)) {
    p = std::malloc(size);
  } else {
    size = (size + alignment - 1) / alignment * alignment;
    p = std::aligned_alloc(alignment, size);
  }
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

// malloc and its family, replaced in this executable (glibc lets a program
// interpose them; shared libraries such as libccd then call these too) and
// forwarded to glibc's own. Not under a sanitizer, which interposes them itself.
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define STANCE_COUNT_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return taken(__libc_malloc(size));
}
void* calloc(std::size_t count, std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return taken(__libc_calloc(count, size));
}
void* realloc(void* p, std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  const std::size_t before = p != nullptr ? malloc_usable_size(p) : 0;
  void* moved = __libc_realloc(p, size);
  if (moved == nullptr && size != 0) return nullptr;  // p is still live, unchanged
  g_live.fetch_sub(before, std::memory_order_relaxed);
  return taken(moved);
}
void* memalign(std::size_t alignment, std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return taken(__libc_memalign(alignment, size));
}
void* aligned_alloc(std::size_t alignment, std::size_t size) { return memalign(alignment, size); }
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  void* p = memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) {
  given(p);
  __libc_free(p);
}
}
#endif

namespace stance::testing {
std::size_t allocationCount() { return g_allocations.load(std::memory_order_relaxed); }
std::size_t mallocCount() { return g_mallocs.load(std::memory_order_relaxed); }
std::size_t heapBytesInUse() { return g_live.load(std::memory_order_relaxed); }
std::size_t heapPeakBytes() { return g_peak.load(std::memory_order_relaxed); }
void resetHeapPeak() { g_peak.store(g_live.load(std::memory_order_relaxed), std::memory_order_relaxed); }
bool mallocCounted() {
#ifdef STANCE_COUNT_MALLOC
  return true;
#else
  return false;
#endif
}
}  // namespace stance::testing

// Replacements of the global allocation functions (all forms the standard allows).
void* operator new(std::size_t size) { return countedAllocate(size, 0); }
void* operator new[](std::size_t size) { return countedAllocate(size, 0); }
void* operator new(std::size_t size, std::align_val_t a) {
  return countedAllocate(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return countedAllocate(size, static_cast<std::size_t>(a));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try { return countedAllocate(size, 0); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try { return countedAllocate(size, 0); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
