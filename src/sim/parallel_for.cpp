#include "legik/sim/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace legik::sim {

void parallelFor(int count, int threads, const std::function<void(int)>& job) {
  if (count <= 0) return;
  const int workers = std::max(1, std::min(count, threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency())));
  std::atomic<int> next{0};  // the next job not yet taken
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (int i = next++; i < count; i = next++) job(i);
    });
  for (std::thread& t : pool) t.join();
}

}  // namespace legik::sim
