// What core::GuardedAllocator is for: two threads each stream through their own half of
// 12 arrays of 4000 doubles, one step after another with a barrier between (as the
// simulation's threads do with their blocks), with the halves in one (guarded) block per
// quantity, a gap of 0, 512 or 2048 bytes between them, and with each thread's half in a
// guarded block of its own. A core's prefetchers run some 2 KiB past the end of what it
// streams through, so halves closer than that trade lines between the cores every step.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <array>
#include <vector>

#include "shakebox/core/guarded_allocator.hpp"
#include "shakebox/sim/spin_barrier.hpp"

namespace {

constexpr std::size_t kArrays = 12;
constexpr std::size_t kHalf = 2000;
constexpr int kSteps = 200;  // per benchmark iteration, inside one parallel region

// The two threads' halves of every array: half[t][k] points to thread t's elements.
using Halves = std::array<std::array<double*, kArrays>, 2>;

[[gnu::noinline]] void update(double* const* a, std::size_t n) noexcept {
  for (std::size_t k = 0; k < kArrays; ++k) {
    double* __restrict x = a[k];
    const double* __restrict y = a[(k + 1) % kArrays];
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) x[i] = 0.999999 * x[i] + 1e-9 * y[i];
  }
}

void run(benchmark::State& state, const Halves& halves) {
  shakebox::sim::SpinBarrier barrier;
  for (auto _ : state) {
    barrier.reset(2);
#pragma omp parallel num_threads(2)
    {
      const auto& mine = halves[static_cast<std::size_t>(omp_get_thread_num())];
      for (int s = 0; s < kSteps; ++s) {
        update(mine.data(), kHalf);
        barrier.wait();
      }
    }
    benchmark::ClobberMemory();
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kSteps), benchmark::Counter::kIsRate);
}

// state.range(0): the gap between the two halves [bytes].
void BM_NeighbourBlocks_Gap(benchmark::State& state) {
  const auto gap = static_cast<std::size_t>(state.range(0)) / sizeof(double);
  std::vector<shakebox::core::GuardedVector<double>> owned;
  for (std::size_t k = 0; k < kArrays; ++k) owned.emplace_back(2 * kHalf + gap, 1.0);
  Halves halves{};
  for (std::size_t k = 0; k < kArrays; ++k) {
    halves[0][k] = owned[k].data();
    halves[1][k] = owned[k].data() + kHalf + gap;
  }
  run(state, halves);
}
BENCHMARK(BM_NeighbourBlocks_Gap)->Arg(0)->Arg(512)->Arg(2048)->UseRealTime()->Unit(benchmark::kMicrosecond);

void BM_NeighbourBlocks_Guarded(benchmark::State& state) {
  std::vector<shakebox::core::GuardedVector<double>> owned;
  for (std::size_t k = 0; k < 2 * kArrays; ++k) owned.emplace_back(kHalf, 1.0);
  Halves halves{};
  for (std::size_t k = 0; k < kArrays; ++k) {
    halves[0][k] = owned[k].data();
    halves[1][k] = owned[kArrays + k].data();
  }
  run(state, halves);
}
BENCHMARK(BM_NeighbourBlocks_Guarded)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
