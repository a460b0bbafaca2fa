#pragma once
// Counts heap allocations made through the global operator new in this process,
// so tests can prove that hot paths allocate nothing once their workspace exists.
#include <cstddef>

namespace stance::testing {

// Number of calls to the global operator new (all forms) since program start.
std::size_t allocationCount();

// Counts allocations between construction and allocations().
class AllocationScope {
 public:
  AllocationScope() : start_(allocationCount()) {}
  std::size_t allocations() const { return allocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace stance::testing
