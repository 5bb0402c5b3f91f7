// contact::pair_forces (every entry evaluated, the path of laws with a spring) and
// contact::pair_forces_once (each pair once, the path the engine takes for the thesis'
// laws) over the reference tray: 4000 spheres of a settled, briefly shaken
// submonolayer with their Verlet list (hardly any contacts yet: the spheres still sit near
// their lattice sites), evaluated with the tray's law (viscoelastic Hertz, Haff-Werner,
// Brilliantov-Poeschel rolling; thesis eq. 3.8, 3.12, 3.15). Items are particles: items/s
// is particles per second through the pair phase.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <variant>
#include <vector>

#include "../sim/tray_state.hpp"
#include "shakebox/contact/pair_kernel.hpp"
#include "shakebox/neighbor/link_cells.hpp"
#include "shakebox/neighbor/verlet_list.hpp"

namespace {

using namespace shakebox;

// squeeze < 1 maps x to squeeze * x: the spheres crowd into that share of the tray
// length, as in a stripe, so that most list entries are contacts.
void run_pair_forces(benchmark::State& state, double squeeze, bool once) {
  const bench::TrayState& tray = bench::tray_state();
  core::Particles p = tray.particles;
  const std::size_t n = p.size();
  for (double& x : p.x) x *= squeeze;
  const double skin = tray.config.neighbor.skin;
  neighbor::LinkCells cells(tray.box, 2.0 * tray.largest_radius + skin);
  std::vector<std::size_t> order, start;
  cells.bin(p.x.data(), p.y.data(), p.z.data(), n, order, start);
  neighbor::VerletList list;
  list.build(cells, tray.box, p.x.data(), p.y.data(), p.z.data(), p.radius.data(), n, skin, order, start);

  const contact::KinematicsView k = bench::kinematics(p);
  const contact::ForceView out = bench::forces(p);
  const double dt = tray.config.run.timestep;
  // The kernels' scratch, as sim::Simulation keeps it.
  std::vector<std::uint32_t> touching;
  contact::PairScratch scratch;
  std::vector<contact::PairShare> shares(list.entries());
  std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        std::vector<typename Law::State> history(Law::has_history ? list.entries() : 0);
        if constexpr (!Law::has_history) {
          if (once) {
            for (auto _ : state) {
              contact::OverlapStats stats;
              contact::pair_forces_once(&law, 1, k, tray.box, list, dt, 0, n, shares.data(), scratch, out, stats,
                                        false);
              benchmark::DoNotOptimize(stats);
              benchmark::ClobberMemory();
            }
            return;
          }
        }
        if (once) {
          state.SkipWithError("the tray's law has a spring: it is evaluated per entry");
          return;
        }
        for (auto _ : state) {
          contact::OverlapStats stats;
          contact::pair_forces(&law, 1, k, tray.box, list, history.data(), dt, 0, n, touching, out, stats);
          benchmark::DoNotOptimize(stats);
          benchmark::ClobberMemory();
        }
      },
      bench::pair_law(tray.config));

  std::size_t contacts = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const std::size_t j = list.neighbor(e);
      const double dx = tray.box.minimum_image(p.x[i] - p.x[j], 0);
      const double dy = tray.box.minimum_image(p.y[i] - p.y[j], 1);
      const double dz = tray.box.minimum_image(p.z[i] - p.z[j], 2);
      const double range = p.radius[i] + p.radius[j];
      contacts += dx * dx + dy * dy + dz * dz < range * range ? 1 : 0;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["particles"] = static_cast<double>(n);
  state.counters["list_entries_per_particle"] = static_cast<double>(list.entries()) / static_cast<double>(n);
  state.counters["contacts_per_particle"] = static_cast<double>(contacts) / static_cast<double>(n);
}
void BM_PairForces(benchmark::State& state) { run_pair_forces(state, 1.0, false); }
void BM_PairForcesOnce(benchmark::State& state) { run_pair_forces(state, 1.0, true); }
// Synthetic: the settled tray squeezed into 40 % of its length (mean x spacing about one
// mean diameter). Overlaps are far from physical; the case times the law per contact.
void BM_PairForces_SqueezedStripe(benchmark::State& state) { run_pair_forces(state, 0.4, false); }
void BM_PairForcesOnce_SqueezedStripe(benchmark::State& state) { run_pair_forces(state, 0.4, true); }
BENCHMARK(BM_PairForces)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairForcesOnce)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairForces_SqueezedStripe)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairForcesOnce_SqueezedStripe)->Unit(benchmark::kMicrosecond);

}  // namespace
