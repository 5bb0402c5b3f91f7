// Neighbour search over the reference tray (thesis 3.5.1): LinkCells::bin (counting sort
// of 4000 spheres into cells one interaction range wide), VerletList::build (pairs
// closer than R_i + R_j + skin), and the two together as Simulation::rebuild_list does
// them (without its spatial sort).
#include <benchmark/benchmark.h>

#include "../sim/tray_state.hpp"
#include "shakebox/neighbor/link_cells.hpp"
#include "shakebox/neighbor/verlet_list.hpp"

namespace {

using namespace shakebox;

struct Search {
  const bench::TrayState& tray = bench::tray_state();
  double skin = tray.config.neighbor.skin;
  neighbor::LinkCells cells{tray.box, 2.0 * tray.largest_radius + skin};
  std::vector<std::size_t> order, start;
  neighbor::VerletList list;
  const core::Particles& p = tray.particles;
  std::size_t n = p.size();
  void bin() { cells.bin(p.x.data(), p.y.data(), p.z.data(), n, order, start); }
  void build() { list.build(cells, tray.box, p.x.data(), p.y.data(), p.z.data(), p.radius.data(), n, skin, order, start); }
};

void finish(benchmark::State& state, const Search& s) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * s.n));
  state.counters["cells"] = static_cast<double>(s.cells.cell_count());
  state.counters["list_entries_per_particle"] = static_cast<double>(s.list.entries()) / static_cast<double>(s.n);
}

void BM_LinkCellsBin(benchmark::State& state) {
  Search s;
  for (auto _ : state) {
    s.bin();
    benchmark::DoNotOptimize(s.order.data());
    benchmark::ClobberMemory();
  }
  s.build();
  finish(state, s);
}

void BM_VerletListBuild(benchmark::State& state) {
  Search s;
  s.bin();
  for (auto _ : state) {
    s.build();
    benchmark::DoNotOptimize(s.list.neighbors().data());
    benchmark::ClobberMemory();
  }
  finish(state, s);
}

void BM_BinAndBuild(benchmark::State& state) {
  Search s;
  for (auto _ : state) {
    s.bin();
    s.build();
    benchmark::DoNotOptimize(s.list.neighbors().data());
    benchmark::ClobberMemory();
  }
  finish(state, s);
}

BENCHMARK(BM_LinkCellsBin)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VerletListBuild)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BinAndBuild)->Unit(benchmark::kMicrosecond);

}  // namespace
