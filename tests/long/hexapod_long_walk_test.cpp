// The hexapod testbot walking on flat ground (issue 20, target 1; docs/hexapod.md): the walks
// that stand today, in torque mode with method 3, a wave and a tripod, 10 cycles. Their
// 2-cycle versions are in tests/sim/hexapod_walk_test.cpp.
#include <gtest/gtest.h>

#include "support/hexapod_walk.hpp"

namespace legik::sim {
namespace {

using testing::HexapodWalk;

class HexapodLongWalk : public ::testing::TestWithParam<HexapodWalk> {};

TEST_P(HexapodLongWalk, TenCyclesWithoutFallingAndTheCogInsideTheMargin) { testing::expectHexapodWalks(GetParam(), 10); }

INSTANTIATE_TEST_SUITE_P(Walks, HexapodLongWalk,
                         ::testing::Values(HexapodWalk{"wave", "torque", "method3"}, HexapodWalk{"tripod", "torque", "method3"}),
                         testing::hexapodWalkName);

}  // namespace
}  // namespace legik::sim
