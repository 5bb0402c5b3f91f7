// The step's spin barrier: no thread passes before all have arrived, and what each wrote
// before it is seen by all after it, round after round, also with more threads than
// cores (the waiting threads then yield).
#include "shakebox/sim/spin_barrier.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

using namespace shakebox;

TEST(SpinBarrier, EveryRoundSeesEveryThreadsWrites) {
  for (const int threads : {1, 2, 5}) {
    sim::SpinBarrier barrier;
    barrier.reset(threads);
    const int rounds = threads > 2 ? 200 : 2000;  // more threads than cores: each wait yields
    std::vector<int> written(static_cast<std::size_t>(threads), -1);
    std::vector<int> failures(static_cast<std::size_t>(threads), 0);
    std::vector<std::thread> team;
    for (int t = 0; t < threads; ++t) {
      team.emplace_back([&, t] {
        for (int r = 0; r < rounds; ++r) {
          written[static_cast<std::size_t>(t)] = r;  // plain writes, ordered by the barrier
          barrier.wait();
          for (int u = 0; u < threads; ++u) {
            failures[static_cast<std::size_t>(t)] += written[static_cast<std::size_t>(u)] != r ? 1 : 0;
          }
          barrier.wait();  // nobody writes round r + 1 before all have read round r
        }
      });
    }
    for (auto& th : team) th.join();
    for (int t = 0; t < threads; ++t) EXPECT_EQ(failures[static_cast<std::size_t>(t)], 0) << threads << " threads";
  }
}
