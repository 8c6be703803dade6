// The hexapod testbot walking on flat ground (issue 20, target 1; docs/hexapod.md): the walks
// that stand today, in torque mode with method 3, a wave and a tripod, 2 cycles. Their
// 10-cycle versions are in tests/long/hexapod_long_walk_test.cpp.
#include <gtest/gtest.h>

#include "support/hexapod_walk.hpp"

namespace legik::sim {
namespace {

using testing::HexapodWalk;

class HexapodShortWalk : public ::testing::TestWithParam<HexapodWalk> {};

TEST_P(HexapodShortWalk, TwoCyclesWithoutFallingAndTheCogInsideTheMargin) { testing::expectHexapodWalks(GetParam(), 2); }

INSTANTIATE_TEST_SUITE_P(Walks, HexapodShortWalk,
                         ::testing::Values(HexapodWalk{"wave", "torque", "method3"}, HexapodWalk{"tripod", "torque", "method3"}),
                         testing::hexapodWalkName);

}  // namespace
}  // namespace legik::sim
