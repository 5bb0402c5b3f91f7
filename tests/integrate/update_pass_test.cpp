// The floor evaluated inside the update pass (a local force) moves the spheres exactly as
// the floor's own loop followed by the plain update: same arithmetic, same order.
#include "shakebox/integrate/kick_drift.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "shakebox/boundary/wall_kernel.hpp"
#include "shakebox/contact/law_choice.hpp"
#include "../reference_contacts.hpp"
#include "../same_bits.hpp"
#include "shakebox/core/rng.hpp"

using namespace shakebox;

namespace {

using Law = contact::ContactLaw<contact::NormalHertzViscoelastic, contact::TangentialHaffWerner,
                                contact::RollingBrilliantovPoschel>;

// Spheres on and just above a floor, sliding, spinning and falling.
core::Particles spheres_on_floor(std::size_t n, std::uint64_t seed) {
  core::Rng rng(seed);
  core::Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = rng.uniform(2.5e-4, 5e-4);
    p.add_sphere(rng.uniform(0.0, 0.4), rng.uniform(r, 0.02 - r), r * rng.uniform(0.97, 1.05), r, 2500.0);
    p.vx[i] = rng.uniform(-0.3, 0.3);
    p.vz[i] = rng.uniform(-0.05, 0.05);
    p.wx[i] = rng.uniform(-200.0, 200.0);
    p.wy[i] = rng.uniform(-200.0, 200.0);
  }
  return p;
}

// A whole velocity-Verlet step of dt under gravity, the forces cleared once used, as the
// engine's fused pass takes it.
integrate::KickDrift full_step(double dt) {
  integrate::KickDrift kd;
  kd.timestep = dt;
  kd.gravity = {0.0, 0.0, -10.0};
  kd.kick_translation = 1.0;
  kd.kick_rotation = 1.0;
  kd.clear_forces = true;
  return kd;
}

}  // namespace

TEST(UpdatePass, FloorAsLocalForceMatchesFloorLoopThenUpdate) {
  const std::size_t n = 777;  // not a multiple of the vector width
  core::Particles fused = spheres_on_floor(n, 9);
  core::Particles separate = fused;
  core::Box box;
  boundary::Plane floor{"floor", {0, 0, 0}, {0, 0, 1}, boundary::Motion::sinusoidal({1, 0, 0}, 0.025, 20.0, 0.0), 0,
                        true};
  const contact::ContactParameters c = test::reference_contact_parameters();
  const Law law = contact::law_from_parameters<Law>(contact::LawSelection{}, c);
  const double dt = 8e-6, t = 0.1;
  const boundary::PlaneAt at = boundary::plane_at(floor, t);
  const integrate::KickDrift kd = full_step(dt);
  core::ParticleArray<double> x_ref = fused.x, y_ref = fused.y, z_ref = fused.z;

  contact::OverlapStats stats;
  const contact::KinematicsView k{separate.x.data(),  separate.y.data(),  separate.z.data(),
                                  separate.vx.data(), separate.vy.data(), separate.vz.data(),
                                  separate.wx.data(), separate.wy.data(), separate.wz.data(),
                                  separate.radius.data(), separate.material.data()};
  const contact::ForceView out{separate.fx.data(), separate.fy.data(), separate.fz.data(),
                               separate.tx.data(), separate.ty.data(), separate.tz.data()};
  boundary::wall_forces(&law, 1, 1, &floor, &at, 1, k, static_cast<Law::State*>(nullptr), n, dt, 0, n, out, stats);
  neighbor::DisplacementBounds moved_separate, moved_fused;
  integrate::kick_drift(separate, kd, 0, n, box, x_ref.data(), y_ref.data(), z_ref.data(), moved_separate);
  integrate::kick_drift(fused, kd, 0, n, box, x_ref.data(), y_ref.data(), z_ref.data(), moved_fused,
                        boundary::floor_contact(law, at, dt));

  std::size_t touching = 0;
  for (std::size_t i = 0; i < n; ++i) touching += fused.z[i] < fused.radius[i] ? 1 : 0;
  ASSERT_GT(touching, n / 4);
  EXPECT_EQ(fused.x, separate.x);
  EXPECT_EQ(fused.z, separate.z);
  EXPECT_EQ(fused.vx, separate.vx);
  EXPECT_EQ(fused.vz, separate.vz);
  EXPECT_EQ(fused.wx, separate.wx);
  EXPECT_EQ(fused.wy, separate.wy);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(moved_fused.lo[a], moved_separate.lo[a]);
    EXPECT_EQ(moved_fused.hi[a], moved_separate.hi[a]);
  }
}

// With the floor inside the pass, a sphere's bits do not depend on where the range it is
// moved in begins: blocks start anywhere (a resumed run's even split, the balanced split
// of the run it continues), and a range's first and last spheres may be taken by the
// loop's scalar remainder instead of its vector body. Fails if the floor's surface
// velocity leaves the fusing of w R into its difference to the compiler.
TEST(UpdatePass, FloorInThePassGivesTheSameBitsForAnySplit) {
  const std::size_t n = 777;
  const core::Particles start = spheres_on_floor(n, 11);
  core::Box box;
  const boundary::Plane floor{"floor", {0, 0, 0}, {0, 0, 1}, boundary::Motion::sinusoidal({1, 0, 0}, 0.025, 20.0, 0.0),
                              0, true};
  const Law law = contact::law_from_parameters<Law>(contact::LawSelection{}, test::reference_contact_parameters());
  const double dt = 8e-6;
  const auto up = boundary::floor_contact(law, boundary::plane_at(floor, 0.1), dt);
  const integrate::KickDrift kd = full_step(dt);
  const core::ParticleArray<double> x_ref = start.x, y_ref = start.y, z_ref = start.z;
  core::Particles whole = start;
  neighbor::DisplacementBounds moved;
  integrate::kick_drift(whole, kd, 0, n, box, x_ref.data(), y_ref.data(), z_ref.data(), moved, up);
  for (std::size_t piece : {std::size_t{3}, std::size_t{5}, std::size_t{37}}) {
    core::Particles parts = start;
    for (std::size_t first = 0; first < n; first += piece) {
      integrate::kick_drift(parts, kd, first, std::min(n, first + piece), box, x_ref.data(), y_ref.data(),
                            z_ref.data(), moved, up);
    }
    EXPECT_TRUE(test::same_bits(whole.vx, parts.vx)) << "pieces of " << piece;
    EXPECT_TRUE(test::same_bits(whole.vy, parts.vy)) << "pieces of " << piece;
    EXPECT_TRUE(test::same_bits(whole.wx, parts.wx)) << "pieces of " << piece;
    EXPECT_TRUE(test::same_bits(whole.wy, parts.wy)) << "pieces of " << piece;
    EXPECT_TRUE(test::same_bits(whole.x, parts.x)) << "pieces of " << piece;
  }
}

// The rebuild criterion's bounds from the vectorised pass are those of including each
// sphere's displacement one by one, bit for bit, for any split into blocks: the list is
// rebuilt at the same step whatever the thread count.
TEST(UpdatePass, DisplacementBoundsMatchOneByOneForAnySplit) {
  const std::size_t n = 777;
  const core::Particles start = spheres_on_floor(n, 3);
  core::Box box;  // closed: displacements need no minimum image
  integrate::KickDrift kd = full_step(1e-3);  // long, so that the spheres move by ~1e-4 m
  kd.clear_forces = false;
  const core::ParticleArray<double> x_ref = start.x, y_ref = start.y, z_ref = start.z;
  const double shift[3] = {2e-5, -1e-5, -3e-5};
  for (std::size_t split : {std::size_t{0}, std::size_t{5}, std::size_t{388}, std::size_t{776}}) {
    core::Particles p = start;
    neighbor::DisplacementBounds a, b;
    std::copy(shift, shift + 3, a.shift);
    std::copy(shift, shift + 3, b.shift);
    integrate::kick_drift(p, kd, 0, split, box, x_ref.data(), y_ref.data(), z_ref.data(), a);
    integrate::kick_drift(p, kd, split, n, box, x_ref.data(), y_ref.data(), z_ref.data(), b);
    a.merge(b);
    neighbor::DisplacementBounds one_by_one;
    std::copy(shift, shift + 3, one_by_one.shift);
    for (std::size_t i = 0; i < n; ++i) one_by_one.include(p.x[i] - x_ref[i], p.y[i] - y_ref[i], p.z[i] - z_ref[i]);
    ASSERT_GT(one_by_one.reach_squared, 1e-10);
    EXPECT_EQ(a.reach_squared, one_by_one.reach_squared) << "split " << split;
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(a.lo[axis], one_by_one.lo[axis]);
      EXPECT_EQ(a.hi[axis], one_by_one.hi[axis]);
    }
  }
}

// The pass reading a chunk's forces from a buffer of its own (KickDrift::forces, slot
// i - base) moves the spheres as from the particles' arrays, and clears what it read.
TEST(UpdatePass, ForcesFromAChunkBufferMatchTheParticlesArrays) {
  const std::size_t n = 777, c0 = 300, c1 = 555;
  core::Particles from_arrays = spheres_on_floor(n, 5);
  core::Rng rng(6);
  for (std::size_t i = 0; i < n; ++i) {
    from_arrays.fx[i] = rng.uniform(-1e-4, 1e-4);
    from_arrays.fz[i] = rng.uniform(0.0, 2e-4);
    from_arrays.ty[i] = rng.uniform(-1e-8, 1e-8);
  }
  core::Particles from_buffer = from_arrays;
  std::vector<double> buffer(6 * (c1 - c0));
  double* f = buffer.data();
  const std::size_t m = c1 - c0;
  for (std::size_t i = c0; i < c1; ++i) {
    f[i - c0] = from_buffer.fx[i];
    f[m + i - c0] = from_buffer.fy[i];
    f[2 * m + i - c0] = from_buffer.fz[i];
    f[3 * m + i - c0] = from_buffer.tx[i];
    f[4 * m + i - c0] = from_buffer.ty[i];
    f[5 * m + i - c0] = from_buffer.tz[i];
  }
  core::Box box;
  integrate::KickDrift kd = full_step(8e-6);
  const core::ParticleArray<double> x_ref = from_arrays.x, y_ref = from_arrays.y, z_ref = from_arrays.z;
  neighbor::DisplacementBounds a, b;
  integrate::kick_drift(from_arrays, kd, c0, c1, box, x_ref.data(), y_ref.data(), z_ref.data(), a);
  kd.forces = {f, f + m, f + 2 * m, f + 3 * m, f + 4 * m, f + 5 * m, c0};
  integrate::kick_drift(from_buffer, kd, c0, c1, box, x_ref.data(), y_ref.data(), z_ref.data(), b);
  EXPECT_EQ(from_arrays.x, from_buffer.x);
  EXPECT_EQ(from_arrays.z, from_buffer.z);
  EXPECT_EQ(from_arrays.vx, from_buffer.vx);
  EXPECT_EQ(from_arrays.vz, from_buffer.vz);
  EXPECT_EQ(from_arrays.wy, from_buffer.wy);
  EXPECT_NE(from_arrays.vx, spheres_on_floor(n, 5).vx);  // the forces did act
  EXPECT_TRUE(std::all_of(buffer.begin(), buffer.end(), [](double v) { return v == 0.0; }));
  EXPECT_EQ(a.reach_squared, b.reach_squared);
}
