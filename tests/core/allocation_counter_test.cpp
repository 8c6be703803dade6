// Positive control of the allocation counter: every "allocates nothing" test is only as good
// as the counter's ability to see an allocation, so show it sees each kind the code makes.
#include "support/allocation_counter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdlib>
#include <memory>
#include <vector>

namespace legik {
namespace {

using testing::AllocationScope;

// Written through volatile pointers so that the compiler cannot prove the blocks unused and
// elide the allocations (it may remove a new/delete or malloc/free pair otherwise).
void* volatile g_sink = nullptr;
std::size_t volatile g_size = 1000;

TEST(AllocationScope, SeesMallocInsideTheScope) {
  AllocationScope scope;
  void* p = std::malloc(g_size);
  g_sink = p;
  const std::size_t seen = scope.count();
  std::free(p);
  EXPECT_GE(seen, 1u);
}

TEST(AllocationScope, SeesOperatorNewAndAStdVector) {
  AllocationScope scope;
  auto* v = new std::vector<double>(g_size, 1.0);
  g_sink = v;
  const std::size_t seen = scope.count();
  delete v;
  EXPECT_GE(seen, 2u);  // the vector object and its buffer
}

TEST(AllocationScope, SeesAnEigenDynamicMatrix) {
  AllocationScope scope;
  Eigen::MatrixXd m = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(g_size), 3, 2.0);
  g_sink = m.data();
  EXPECT_GE(scope.count(), 1u);
  EXPECT_EQ(m.sum(), 6.0 * static_cast<double>(g_size));
}

TEST(AllocationScope, CountsNothingWhenNothingIsAllocated) {
  Eigen::Vector3d a(1, 2, 3);
  AllocationScope scope;
  const Eigen::Vector3d b = a.cross(Eigen::Vector3d::UnitZ()) * 2.0;  // fixed size: on the stack
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(b, Eigen::Vector3d(4, -2, 0));
}

TEST(AllocationScope, OnlyCountsItsOwnScope) {
  void* before = std::malloc(g_size);
  g_sink = before;
  AllocationScope scope;
  std::free(before);  // freeing is not allocating
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace legik
