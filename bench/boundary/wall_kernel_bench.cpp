// boundary::wall_forces for the tray's three planes (the shaken floor, marked
// mostly_in_contact so it takes the branch-free dense loop, and the side walls at y = 0
// and y = ly) over 4000 spheres resting on the floor (eq. 3.17/3.18 with the pair law).
// The second case clears mostly_in_contact to time the general loop on the floor too.
#include <benchmark/benchmark.h>

#include <variant>

#include "../sim/tray_state.hpp"
#include "shakebox/boundary/wall_kernel.hpp"

namespace {

using namespace shakebox;

void run_wall_forces(benchmark::State& state, bool dense_floor) {
  const bench::TrayState& tray = bench::tray_state();
  core::Particles p = tray.particles;
  const std::size_t n = p.size();
  std::vector<boundary::Plane> planes = tray.planes;
  for (auto& plane : planes) {
    if (plane.name == "floor") plane.mostly_in_contact = dense_floor;
  }
  const contact::KinematicsView k = bench::kinematics(p);
  const contact::ForceView out = bench::forces(p);
  const double dt = tray.config.run.timestep;
  std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        std::vector<typename Law::State> history(Law::has_history ? planes.size() * n : 0);
        for (auto _ : state) {
          contact::OverlapStats stats;
          boundary::wall_forces(&law, 1, 1, planes.data(), planes.size(), tray.time, k, history.data(), n, dt, 0,
                                n, out, stats);
          benchmark::DoNotOptimize(stats);
          benchmark::ClobberMemory();
        }
      },
      bench::wall_law(tray.config));

  std::size_t on_floor = 0;
  for (std::size_t i = 0; i < n; ++i) on_floor += p.z[i] < p.radius[i] ? 1 : 0;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["planes"] = static_cast<double>(planes.size());
  state.counters["on_floor_share"] = static_cast<double>(on_floor) / static_cast<double>(n);
}

void BM_WallForces(benchmark::State& state) { run_wall_forces(state, true); }
void BM_WallForces_GeneralFloorLoop(benchmark::State& state) { run_wall_forces(state, false); }
BENCHMARK(BM_WallForces)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WallForces_GeneralFloorLoop)->Unit(benchmark::kMicrosecond);

}  // namespace
