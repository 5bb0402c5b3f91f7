// What core::ParticleArray's stagger is for: a loop streaming 21 arrays of 256000
// doubles (the update pass streams ~25), once with every array page-aligned (as malloc
// returns large blocks) and once with each at its own cache-line offset. Page-aligned,
// the i-th elements of all arrays fall into one set of the 8-way L1 cache.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "shakebox/core/particle_array.hpp"

namespace {

constexpr std::size_t kArrays = 21;
constexpr std::size_t kElements = 256000;

struct FreeDeleter {
  void operator()(double* p) const noexcept { std::free(p); }
};

// a[0] += 1e-9 * (a[1] + ... + a[20]); a[1..3] = that sum: 21 streams read, 4 written.
// The arrays are distinct (omp simd: no dependence between iterations), so the loop
// vectorises as the update pass does.
[[gnu::noinline]] void stream(double* const* a, std::size_t n) {
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
#pragma GCC unroll 21
    for (std::size_t k = 1; k < kArrays; ++k) s += a[k][i];
    a[0][i] += 1e-9 * s;
#pragma GCC unroll 3
    for (std::size_t k = 1; k < 4; ++k) a[k][i] = s;
  }
}

void run(benchmark::State& state, double* const* a) {
  for (auto _ : state) {
    stream(a, kElements);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * kElements * (kArrays + 4) * sizeof(double)));
}

void BM_StreamArrays_PageAligned(benchmark::State& state) {
  std::vector<std::unique_ptr<double, FreeDeleter>> owned;
  std::vector<double*> a;
  for (std::size_t k = 0; k < kArrays; ++k) {
    auto* p = static_cast<double*>(std::aligned_alloc(4096, kElements * sizeof(double)));
    for (std::size_t i = 0; i < kElements; ++i) p[i] = 1.0 + static_cast<double>(k);
    owned.emplace_back(p);
    a.push_back(p);
  }
  run(state, a.data());
}
BENCHMARK(BM_StreamArrays_PageAligned)->Unit(benchmark::kMicrosecond);

void BM_StreamArrays_Staggered(benchmark::State& state) {
  std::vector<shakebox::core::ParticleArray<double>> owned;
  std::vector<double*> a;
  for (std::size_t k = 0; k < kArrays; ++k) owned.emplace_back(kElements, 1.0 + static_cast<double>(k));
  for (auto& v : owned) a.push_back(v.data());
  run(state, a.data());
}
BENCHMARK(BM_StreamArrays_Staggered)->Unit(benchmark::kMicrosecond);

}  // namespace
