// integrate::kick_drift, the update pass of a step, over the 4000 spheres of the
// reference tray with the forces of their last step: velocity Verlet (full kick and
// drift), and the thesis scheme (which also writes the laws' velocity v + dt/2 a, eq.
// 3.27). Successive iterations alternate the sign of dt, so the state stays bounded while
// every iteration does the same work.
#include <benchmark/benchmark.h>

#include "../sim/tray_state.hpp"
#include "shakebox/integrate/kick_drift.hpp"

namespace {

using namespace shakebox;

void run_kick_drift(benchmark::State& state, bool thesis) {
  const bench::TrayState& tray = bench::tray_state();
  core::Particles p = tray.particles;
  const std::size_t n = p.size();
  const core::ParticleArray<double> x_ref = p.x, y_ref = p.y, z_ref = p.z;
  std::vector<double> law_vx(n), law_vy(n), law_vz(n);
  integrate::KickDrift kd;
  kd.kick_translation = 1.0;
  kd.kick_rotation = 1.0;
  kd.confine_to_floor = tray.config.run.confine_to_floor;
  kd.gravity = {0.0, 0.0, tray.config.run.gravity};
  if (thesis) {
    kd.law_vx = law_vx.data();
    kd.law_vy = law_vy.data();
    kd.law_vz = law_vz.data();
  }
  neighbor::DisplacementBounds moved;
  double dt = tray.config.run.timestep;
  for (auto _ : state) {
    kd.timestep = dt;
    integrate::kick_drift(p, kd, 0, n, tray.box, x_ref.data(), y_ref.data(), z_ref.data(), moved);
    dt = -dt;
    benchmark::DoNotOptimize(moved);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void BM_KickDrift_VelocityVerlet(benchmark::State& state) { run_kick_drift(state, false); }
void BM_KickDrift_Thesis(benchmark::State& state) { run_kick_drift(state, true); }
BENCHMARK(BM_KickDrift_VelocityVerlet)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KickDrift_Thesis)->Unit(benchmark::kMicrosecond);

}  // namespace
