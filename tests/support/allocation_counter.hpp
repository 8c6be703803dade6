// Counts heap allocations made by this thread, to test the "no allocation after construction"
// promise of workspaces. The global operator new/delete replacements live in
// allocation_counter.cpp, which each test program that uses this header links once.
#pragma once

#include <cstddef>

namespace legik::testing {

// Number of calls to operator new (any form) made by the calling thread so far.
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
