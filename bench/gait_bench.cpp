// The crawl gait's re-plan at a phase boundary (CrawlGait::replan, which the walk calls inside
// the tick that crosses the boundary): its cost against the walk's length, for the paper's
// static COG plan and the dynamic (ZMP) one, on flat ground and on the mesa board. A tick has
// 2 ms at 500 Hz; the re-plan is the tick's one non-constant part.
//   ./build/bench/gait_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "legik/locomotion/crawl_gait.hpp"
#include "legik/terrain/boards.hpp"

namespace {

using legik::CrawlGait;
using legik::FootPositions;
using legik::GaitParameters;

// LittleDog-like stance: feet ±0.1 m fore-aft, ±0.074 m sideways, foot centres 1 cm up.
FootPositions stance() {
  return {Eigen::Vector3d(0.107, 0.074, 0.0101), Eigen::Vector3d(0.107, -0.074, 0.0101),
          Eigen::Vector3d(-0.093, 0.074, 0.0101), Eigen::Vector3d(-0.093, -0.074, 0.0101)};
}

// args: cycles, dynamic plan (0/1), terrain (0 flat / 1 mesa).
void BM_CrawlGaitReplan(benchmark::State& state) {
  GaitParameters p;
  p.cycles = static_cast<int>(state.range(0));
  const bool dynamic = state.range(1) != 0, mesa = state.range(2) != 0;
  p.period = dynamic ? 1.2 : 6.0;
  p.stride = dynamic ? 0.09 : 0.08;
  p.swing_fraction = dynamic ? 0.7 : 0.5;
  p.zmp_height = dynamic ? 0.14 : 0.0;
  const FootPositions feet = stance();
  legik::GaitTerrain terrain;
  terrain.map = legik::makeBoard(mesa ? "mesa" : "flat").map;
  CrawlGait gait = mesa ? CrawlGait(p, feet, Eigen::Vector2d(0.007, 0.0), terrain) : CrawlGait(p, feet);
  // The shift of the first quarter of the second cycle: the measured feet are the planned ones.
  const int quarter = 4;
  const double t = gait.schedule().phaseAt(quarter * p.period / 4.0 + 1e-6).start + 1e-6;
  const FootPositions measured = gait.footholds(quarter);
  for (auto _ : state) {
    gait.replan(t, measured);
    benchmark::ClobberMemory();
  }
  state.counters["walk_s"] = p.cycles * p.period;
}

BENCHMARK(BM_CrawlGaitReplan)
    ->ArgNames({"cycles", "zmp", "mesa"})
    ->ArgsProduct({{5, 20, 100}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
