// Independent jobs on a pool of threads: walks do not share state (each has its own MuJoCo
// model and data, and shares only the immutable robot description), so a grid of walks
// (`legik robustness`, `legik sweep`) runs on every core.
#pragma once

#include <functional>

namespace legik::sim {

// Runs job(0) … job(count − 1), each exactly once, on min(count, threads) workers (threads ≤ 0:
// one per hardware thread), and returns when all are done. A job must not throw.
void parallelFor(int count, int threads, const std::function<void(int)>& job);

}  // namespace legik::sim
