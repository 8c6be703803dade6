// Counts heap allocations made by this thread, to test the "no allocation after construction"
// promise of workspaces. The counting (a malloc interposer, or under AddressSanitizer its
// allocation hook) lives in allocation_counter.cpp, which each test program links once;
// tests/core/allocation_counter_test.cpp proves it sees an allocation.
#pragma once

#include <cstddef>

namespace legik::testing {

// Number of heap allocations (malloc and friends, so every operator new) made by the calling
// thread so far.
std::size_t allocationCount();

// Counts the allocations made while it is alive.
class AllocationScope {
 public:
  AllocationScope() : start_(allocationCount()) {}
  std::size_t count() const { return allocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace legik::testing
