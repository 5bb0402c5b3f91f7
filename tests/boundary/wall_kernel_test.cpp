// The wall loop visited through plane candidates gives, bit for bit, the forces of the
// loop over every particle: a sphere that is no candidate cannot touch the plane. The
// floor with its normal as a type gives the general plane's contact, and with contact springs
// the dense floor follows the general path.
#include "shakebox/boundary/wall_kernel.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "shakebox/contact/law_choice.hpp"
#include "../reference_contacts.hpp"
#include "shakebox/boundary/plane_candidates.hpp"
#include "shakebox/core/rng.hpp"

using namespace shakebox;

namespace {
using Law = contact::ContactLaw<contact::NormalHertzViscoelastic, contact::TangentialHaffWerner,
                                contact::RollingBrilliantovPoschel>;

struct Spheres {
  std::vector<double> x, y, z, vx, vy, vz, wx, wy, wz, radius;
  std::vector<std::int32_t> material;
  std::vector<double> f[6];
  explicit Spheres(std::size_t n) : x(n), y(n), z(n), vx(n), vy(n), vz(n), wx(n), wy(n), wz(n), radius(n), material(n) {
    for (auto& a : f) a.assign(n, 0.0);
  }
  contact::KinematicsView view() const {
    return {x.data(), y.data(), z.data(), vx.data(), vy.data(), vz.data(), wx.data(), wy.data(), wz.data(),
            radius.data(), material.data()};
  }
  contact::ForceView forces() { return {f[0].data(), f[1].data(), f[2].data(), f[3].data(), f[4].data(), f[5].data()}; }
};
}  // namespace

TEST(WallKernel, CandidatesGiveTheForcesOfTheFullLoop) {
  const std::size_t n = 2000;
  const double ly = 0.02, skin = 2.5e-4;
  core::Rng rng(4);
  Spheres s(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.radius[i] = rng.uniform(2.5e-4, 5e-4);
    s.x[i] = rng.uniform(0.0, 0.1);
    s.y[i] = rng.uniform(s.radius[i] * 0.8, ly - s.radius[i] * 0.8);  // some press into a side wall
    s.z[i] = s.radius[i];
    s.vx[i] = rng.uniform(-0.3, 0.3);
    s.vy[i] = rng.uniform(-0.1, 0.1);
    s.wz[i] = rng.uniform(-100.0, 100.0);
  }
  std::vector<boundary::Plane> walls(2);
  walls[0].normal = {0.0, 1.0, 0.0};
  walls[1].origin = {0.0, ly, 0.0};
  walls[1].normal = {0.0, -1.0, 0.0};
  for (auto& w : walls) w.motion = boundary::Motion::sinusoidal({1.0, 0.0, 0.0}, 0.025, 20.0, 0.0);

  const contact::ContactParameters p = test::reference_contact_parameters();
  const Law law = contact::law_from_parameters<Law>(contact::LawSelection{}, p);
  const double t = 0.37, dt = 8e-6;

  contact::OverlapStats all_stats;
  boundary::wall_forces(&law, 1, 1, walls.data(), walls.size(), t, s.view(), nullptr, n, dt, 0, n, s.forces(),
                        all_stats);
  Spheres c = s;
  for (auto& a : c.f) a.assign(n, 0.0);
  boundary::PlaneCandidates candidates;
  candidates.build(walls.data(), walls.size(), {true, true}, s.x.data(), s.y.data(), s.z.data(), s.radius.data(),
                   n, skin, t);
  std::size_t touching = 0;
  for (std::size_t i = 0; i < n; ++i) touching += (s.y[i] < s.radius[i] || ly - s.y[i] < s.radius[i]) ? 1 : 0;
  ASSERT_GT(touching, 10u);
  ASSERT_LT(candidates.of(0).size() + candidates.of(1).size(), n / 4);  // the point: few are visited

  // Two blocks, as two threads would visit them.
  contact::OverlapStats candidate_stats;
  for (const auto& [first, last] : {std::pair<std::size_t, std::size_t>{0, 1100}, {1100, n}}) {
    std::vector<boundary::PlaneAt> at;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      boundary::PlaneAt a = boundary::plane_at(walls[w], t);
      a.candidates = candidates.of(w).data();
      a.candidates_end = a.candidates + candidates.of(w).size();
      at.push_back(boundary::restricted(a, first, last));
    }
    boundary::wall_forces(&law, 1, 1, walls.data(), at.data(), walls.size(), c.view(), nullptr, n, dt, first, last,
                          c.forces(), candidate_stats);
  }
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(std::memcmp(s.f[k].data(), c.f[k].data(), n * sizeof(double)), 0) << "component " << k;
  }
  EXPECT_EQ(all_stats.max_overlap, candidate_stats.max_overlap);
  EXPECT_GT(all_stats.max_overlap, 0.0);
}

namespace {
// The laws without history, which the update pass also evaluates on the floor (those
// with a spring: expect_dense_springs_follow_the_general_path).
template <class Law>
void expect_floor_contact_equals_general_plane(std::uint64_t seed) {
  const boundary::Plane floor{"floor", {0, 0, 0}, {0, 0, 1}, boundary::Motion::sinusoidal({1, 0, 0}, 0.025, 20.0, 0.0),
                              0, true};
  ASSERT_TRUE(boundary::faces_up(floor));
  contact::ContactParameters c = test::reference_contact_parameters();
  c.normal_stiffness = 2.0e3;
  c.normal_damping = 0.05;
  const Law law = contact::law_from_parameters<Law>(contact::LawSelection{}, c);
  const double dt = 8e-6;
  const boundary::PlaneAt at = boundary::plane_at(floor, 0.1);
  const auto general = boundary::dense_wall_contact(law, floor, at, dt);
  const auto up = boundary::floor_contact(law, at, dt);
  core::Rng rng(seed);
  std::size_t touching = 0;
  for (int i = 0; i < 20000; ++i) {
    const double r = rng.uniform(2.5e-4, 5e-4);
    // Resting, sliding, rolling, spinning about z, at rest (exact zeros) and off the floor.
    const int kind = i % 6;
    const double x = rng.uniform(0.0, 0.4), y = rng.uniform(r, 0.02 - r);
    const double z = kind == 5 ? r * rng.uniform(1.0, 1.2) : r * rng.uniform(0.97, 1.0);
    const double vx = kind == 4 ? 0.0 : rng.uniform(-0.3, 0.3), vy = kind == 4 ? 0.0 : rng.uniform(-0.1, 0.1);
    const double vz = kind == 4 ? 0.0 : rng.uniform(-0.05, 0.05);
    const double wx = kind == 3 || kind == 4 ? 0.0 : rng.uniform(-200.0, 200.0);
    const double wy = kind == 4 ? 0.0 : rng.uniform(-200.0, 200.0), wz = kind == 3 ? rng.uniform(-50.0, 50.0) : 0.0;
    const contact::ContactForce a = general(x, y, z, vx, vy, vz, wx, wy, wz, r);
    const contact::ContactForce b = up(x, y, z, vx, vy, vz, wx, wy, wz, r);
    touching += a.normal_force > 0.0 ? 1 : 0;
    // The same operations but for products with 0 and 1 and where a product is fused into
    // a sum: some 60 roundings of 1.1e-16 each, relative to the vector's size.
    const double tol = 1e-13;
    ASSERT_EQ(a.normal_force, b.normal_force) << i;
    ASSERT_LE(core::norm(a.force - b.force), tol * core::norm(a.force)) << i;
    ASSERT_LE(core::norm(a.torque - b.torque), tol * core::norm(a.torque)) << i;
  }
  EXPECT_GT(touching, 20000u / 2);
}
}  // namespace

// The floor with its normal as a type (contact::UnitZ) gives the general plane's contact
// with normal (0, 0, 1) to round-off, for every law of the floor's dense loop.
TEST(WallKernel, FloorContactEqualsTheGeneralPlaneFacingUp) {
  using namespace contact;
  expect_floor_contact_equals_general_plane<ContactLaw<NormalHertzViscoelastic, TangentialHaffWerner, RollingBrilliantovPoschel>>(1);
  expect_floor_contact_equals_general_plane<ContactLaw<NormalHertzViscoelastic, TangentialHaffWerner, RollingNone>>(2);
  expect_floor_contact_equals_general_plane<ContactLaw<NormalHertzViscoelastic, TangentialNone, RollingBrilliantovPoschel>>(3);
  expect_floor_contact_equals_general_plane<ContactLaw<NormalLinearDashpot, TangentialHaffWerner, RollingBrilliantovPoschel>>(4);
  expect_floor_contact_equals_general_plane<ContactLaw<NormalLinearDashpot, TangentialNone, RollingNone>>(5);
}

namespace {
// A floor through the dense loop (its normal as a type, every sphere evaluated and
// masked) against the same floor through the general path, sphere by sphere, over
// steps in which springs grow, slide at the Coulomb cap, and are cleared as spheres
// leave the floor.
template <class Law>
void expect_dense_springs_follow_the_general_path(std::uint64_t seed) {
  const boundary::Plane floor{"floor", {0, 0, 0}, {0, 0, 1},
                              boundary::Motion::sinusoidal({1, 0, 0}, 0.025, 20.0, 0.0), 0, true};
  ASSERT_FALSE(boundary::takes_dense_loop(floor, true, 1));
  ASSERT_TRUE(boundary::may_take_dense_springs(floor, true, 1));
  ASSERT_FALSE(boundary::may_take_dense_springs(floor, true, 2));  // two materials: per-pair laws
  contact::ContactParameters c = test::reference_contact_parameters();
  c.tangential_stiffness = 50.0;  // [N/m], Cundall-Strack's
  c.shear_modulus = 1e6 / 2.5 / 3.5;  // G* of two Y = 1 MPa, nu = 0.25 bodies [Pa], Mindlin's
  c.normal_stiffness = 2.0e3;  // [N/m] and
  c.normal_damping = 0.05;     // [N s/m], the linear dashpot's
  const Law law = contact::law_from_parameters<Law>(contact::LawSelection{}, c);
  const std::size_t n = 3000;
  core::Rng rng(seed);
  Spheres s(n);
  std::vector<double> rise(n, 0.0);  // [m per step]
  for (std::size_t i = 0; i < n; ++i) {
    const double r = rng.uniform(2.5e-4, 5e-4);
    // Resting, slowly sliding (stuck by the spring), sliding fast (at the cap), spinning,
    // leaving the floor during the steps, and off it throughout.
    const std::size_t kind = i % 6;
    s.radius[i] = r;
    s.x[i] = rng.uniform(0.0, 0.4);
    s.y[i] = rng.uniform(r, 0.02 - r);
    s.z[i] = kind == 5 ? r * rng.uniform(1.0, 1.2) : r * rng.uniform(0.995, 1.0);
    const double speed = kind == 1 ? 1e-4 : kind == 2 ? 0.3 : 0.0;
    s.vx[i] = speed * rng.uniform(-1.0, 1.0);
    s.vy[i] = speed * rng.uniform(-1.0, 1.0);
    // Approaching or receding: off the floor, the linear dashpot's law sees a normal force
    // (its damping at no overlap), so only the clearing keeps the spring from growing.
    s.vz[i] = rng.uniform(-0.05, 0.05);
    s.wx[i] = kind == 3 ? rng.uniform(-200.0, 200.0) : 0.0;
    s.wz[i] = kind == 3 ? rng.uniform(-50.0, 50.0) : 0.0;
    if (kind == 4) rise[i] = r * 0.01 / 40.0;  // off the floor after some 20 of the 60 steps
  }
  const double dt = 8e-6;
  std::vector<typename Law::State> dense_springs(n), general_springs(n);
  std::size_t cleared = 0, capped = 0, stretched = 0;
  for (int step = 0; step < 60; ++step) {
    const double t = 0.1 + step * dt;
    Spheres a = s, b = s;
    contact::OverlapStats stats;
    boundary::PlaneAt dense = boundary::plane_at(floor, t);
    dense.dense_springs = true;
    const boundary::PlaneAt general = boundary::plane_at(floor, t);
    boundary::wall_forces(&law, 1, 1, &floor, &dense, 1, a.view(), dense_springs.data(), n, dt, 0, n, a.forces(),
                          stats);
    boundary::wall_forces(&law, 1, 1, &floor, &general, 1, b.view(), general_springs.data(), n, dt, 0, n,
                          b.forces(), stats);
    for (std::size_t i = 0; i < n; ++i) {
      const core::Vec3 fa{a.f[0][i], a.f[1][i], a.f[2][i]}, fb{b.f[0][i], b.f[1][i], b.f[2][i]};
      const core::Vec3 ta{a.f[3][i], a.f[4][i], a.f[5][i]}, tb{b.f[3][i], b.f[4][i], b.f[5][i]};
      const core::Vec3 za = dense_springs[i].displacement, zb = general_springs[i].displacement;
      // The same operations but for products with 0 and 1 and fused multiply-adds, some
      // 60 roundings per step, carried by the spring over 60 steps.
      const double tol = 1e-12;
      ASSERT_LE(core::norm(fa - fb), tol * core::norm(fb)) << "sphere " << i << ", step " << step;
      ASSERT_LE(core::norm(ta - tb), tol * core::norm(tb)) << "sphere " << i << ", step " << step;
      ASSERT_LE(core::norm(za - zb), tol * core::norm(zb)) << "sphere " << i << ", step " << step;
      if (s.z[i] >= s.radius[i]) {
        ASSERT_EQ(core::norm(za), 0.0) << "sphere " << i << " off the floor keeps a spring";
        cleared += i % 6 == 4 ? 1 : 0;
      }
      stretched += core::norm(zb) > 0.0 ? 1 : 0;
      const double normal_force = fb.z;
      const core::Vec3 tangential{fb.x, fb.y, 0.0};
      capped += normal_force > 0.0 && core::norm(tangential) >= 0.999 * c.friction * normal_force ? 1 : 0;
    }
    for (std::size_t i = 0; i < n; ++i) s.z[i] += rise[i];
  }
  EXPECT_GT(cleared, n / 6 * 10) << "spheres left the floor during the steps";
  EXPECT_GT(capped, n / 6 * 30) << "springs at the Coulomb cap";
  EXPECT_GT(stretched, n / 2 * 30) << "springs carried from step to step";
}
}  // namespace

// Laws with history take the floor's dense loop too while most spheres touch it
// (PlaneAt::dense_springs): its forces and springs are those of the general path sphere
// by sphere, to round-off.
TEST(WallKernel, DenseFloorWithSpringsFollowsTheGeneralPath) {
  using namespace contact;
  expect_dense_springs_follow_the_general_path<ContactLaw<NormalHertzViscoelastic, TangentialCundallStrack, RollingBrilliantovPoschel>>(7);
  expect_dense_springs_follow_the_general_path<ContactLaw<NormalHertzViscoelastic, TangentialMindlin, RollingNone>>(8);
  expect_dense_springs_follow_the_general_path<ContactLaw<NormalLinearDashpot, TangentialCundallStrack, RollingNone>>(9);
}

TEST(WallKernel, OnlyAPlaneWithNormalPlusZFacesUp) {
  boundary::Plane p{"floor", {0, 0, 0}, {0, 0, 1}, boundary::Motion{}, 0, true};
  EXPECT_TRUE(boundary::faces_up(p));
  p.normal = {0, 0, -1};
  EXPECT_FALSE(boundary::faces_up(p));
  p.normal = {0, 1, 0};
  EXPECT_FALSE(boundary::faces_up(p));
  p.normal = {1e-17, 0, 1};
  EXPECT_FALSE(boundary::faces_up(p));
}

// The overlap record (wall_overlap_stats, its divisions only where a sphere may set a new
// record) is, bit for bit, OverlapStats::include over every sphere, for a floor (its
// normal as a type) and a tilted plane, over the whole range or in pieces, from no record,
// from one a few spheres beat, and from one none does.
TEST(WallKernel, OverlapRecordIsTheLargestOverlapAndFractionOfAnySphere) {
  const std::size_t n = 3001;  // odd, so that the loops' scalar remainders run too
  core::Rng rng(11);
  Spheres s(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Radii over a factor 4: the largest fraction is not the largest overlap's sphere.
    s.radius[i] = rng.uniform(2.5e-4, 1e-3);
    s.x[i] = rng.uniform(0.0, 0.1);
    s.y[i] = rng.uniform(0.0, 0.02);
    s.z[i] = s.radius[i] * rng.uniform(0.9, 1.3);
  }
  const boundary::Plane floor{"floor", {0, 0, 0}, {0, 0, 1}, boundary::Motion::sinusoidal({1, 0, 0}, 0.025, 20.0, 0.0),
                              0, true};
  boundary::Plane tilted = floor;
  tilted.name = "tilted";
  tilted.normal = core::Vec3{0.1, -0.05, 1.0} * (1.0 / std::sqrt(1.0 + 0.01 + 0.0025));
  ASSERT_TRUE(boundary::faces_up(floor));
  ASSERT_FALSE(boundary::faces_up(tilted));
  for (const boundary::Plane& plane : {floor, tilted}) {
    const boundary::PlaneAt at = boundary::plane_at(plane, 0.013);
    contact::OverlapStats all;
    std::vector<double> overlaps, fractions;
    for (std::size_t i = 0; i < n; ++i) {
      const core::Vec3 d{s.x[i] - at.origin.x, s.y[i] - at.origin.y, s.z[i] - at.origin.z};
      overlaps.push_back(s.radius[i] - core::dot(d, plane.normal));
      all.include(overlaps[i], s.radius[i]);
      fractions.push_back(overlaps[i] / s.radius[i]);
    }
    std::sort(fractions.begin(), fractions.end());
    ASSERT_GT(all.max_overlap, 0.0);
    ASSERT_EQ(all.max_fraction, fractions.back());
    // Records to start from: none, one the 5 highest spheres beat, one above every sphere.
    for (const double start : {0.0, fractions[n - 6], 2.0 * fractions.back()}) {
      contact::OverlapStats expected;
      expected.max_fraction = start;
      for (std::size_t i = 0; i < n; ++i) expected.include(overlaps[i], s.radius[i]);
      for (const std::size_t piece : {n, std::size_t{37}, std::size_t{500}}) {
        contact::OverlapStats got;
        got.max_fraction = start;
        for (std::size_t first = 0; first < n; first += piece) {
          boundary::dense_overlap_stats(plane, at, s.view(), first, std::min(n, first + piece), got);
        }
        EXPECT_EQ(got.max_overlap, expected.max_overlap) << plane.name << " from " << start << " in " << piece;
        EXPECT_EQ(got.max_fraction, expected.max_fraction) << plane.name << " from " << start << " in " << piece;
      }
    }
  }
}
