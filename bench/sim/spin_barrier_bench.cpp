// What one step barrier costs between the machine's cores: two threads passing
// sim::SpinBarrier with nothing else to do. On this project's VM it is 55-80 ns in some
// hours and 250-390 ns in others (where the host puts the two vCPUs), and the two-thread
// figures of docs/performance.md move with it: measure it in the same sitting.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "shakebox/sim/spin_barrier.hpp"

namespace {

constexpr int kPasses = 10000;  // per benchmark iteration, inside one parallel region

void BM_SpinBarrier_TwoThreads(benchmark::State& state) {
  shakebox::sim::SpinBarrier barrier;
  for (auto _ : state) {
    barrier.reset(2);
#pragma omp parallel num_threads(2)
    for (int i = 0; i < kPasses; ++i) barrier.wait();
  }
  state.counters["ns_per_barrier"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kPasses), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SpinBarrier_TwoThreads)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
