#pragma once
// Counts heap allocations made through the global operator new in this process,
// and through malloc and its family (also from C libraries, and operator new's own
// malloc), so tests can prove that hot paths allocate nothing once their
// workspace exists; and the heap's bytes in use and their peak, for memory bounds.
#include <cstddef>

namespace stance::testing {

// Number of calls to the global operator new (all forms) since program start.
std::size_t allocationCount();

// Number of calls to malloc, calloc, realloc and the aligned forms since program
// start; always 0 where they cannot be counted (sanitizer builds, see mallocCounted).
std::size_t mallocCount();
bool mallocCounted();

// Bytes of heap in use (malloc_usable_size of every live block), and the most in
// use since the last resetHeapPeak(); 0 where malloc is not counted.
std::size_t heapBytesInUse();
std::size_t heapPeakBytes();
void resetHeapPeak();

// Counts allocations between construction and allocations() / mallocs().
class AllocationScope {
 public:
  AllocationScope() : start_(allocationCount()), startMallocs_(mallocCount()) {}
  std::size_t allocations() const { return allocationCount() - start_; }
  std::size_t mallocs() const { return mallocCount() - startMallocs_; }

 private:
  std::size_t start_;
  std::size_t startMallocs_;
};

}  // namespace stance::testing
