// The pair kernels on a crowded random packing: evaluating each pair once
// (pair_forces_once) gives the forces of evaluating every entry (pair_forces) to rounding,
// bit-identically for any split into blocks, and conserves momentum.
#include "shakebox/contact/pair_kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "shakebox/contact/law_choice.hpp"
#include "../reference_contacts.hpp"
#include "shakebox/core/rng.hpp"
#include "shakebox/neighbor/link_cells.hpp"

using namespace shakebox;

namespace {

using Law = contact::ContactLaw<contact::NormalHertzViscoelastic, contact::TangentialHaffWerner,
                                contact::RollingBrilliantovPoschel>;

struct Packing {
  core::Box box;
  std::vector<double> x, y, z, vx, vy, vz, wx, wy, wz, r;
  std::vector<std::int32_t> material;
  neighbor::VerletList list;
  contact::KinematicsView view() const {
    return {x.data(), y.data(), z.data(), vx.data(), vy.data(), vz.data(), wx.data(), wy.data(), wz.data(),
            r.data(), material.data()};
  }
};

// n spheres of the reference radii, random positions and motions, periodic in x and y.
Packing crowded(std::size_t n, std::uint64_t seed) {
  Packing p;
  p.box.length = {0.012, 0.008, 0.002};
  p.box.periodic = {true, true, false};
  core::Rng rng(seed);
  for (auto* a : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.r}) a->resize(n);
  p.material.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = rng.uniform(0, p.box.length[0]);
    p.y[i] = rng.uniform(0, p.box.length[1]);
    p.z[i] = rng.uniform(0, p.box.length[2]);
    p.r[i] = rng.uniform(2.5e-4, 5e-4);
    p.vx[i] = rng.uniform(-0.1, 0.1);
    p.vy[i] = rng.uniform(-0.1, 0.1);
    p.vz[i] = rng.uniform(-0.1, 0.1);
    p.wx[i] = rng.uniform(-100, 100);
    p.wy[i] = rng.uniform(-100, 100);
    p.wz[i] = rng.uniform(-100, 100);
  }
  const double skin = 2e-4;
  neighbor::LinkCells cells(p.box, 2 * 5e-4 + skin);
  std::vector<std::size_t> order, start;
  cells.bin(p.x.data(), p.y.data(), p.z.data(), n, order, start);
  p.list.build(cells, p.box, p.x.data(), p.y.data(), p.z.data(), p.r.data(), n, skin, order, start);
  return p;
}

struct Forces {
  std::vector<double> fx, fy, fz, tx, ty, tz;
  explicit Forces(std::size_t n) : fx(n), fy(n), fz(n), tx(n), ty(n), tz(n) {}
  contact::ForceView view() { return {fx.data(), fy.data(), fz.data(), tx.data(), ty.data(), tz.data()}; }
};

Law reference_law() {
  const contact::ContactParameters c = test::reference_contact_parameters();
  return contact::law_from_parameters<Law>(contact::LawSelection{}, c);
}

// pair_forces_once over the blocks [bounds[b], bounds[b + 1]) one after another.
Forces once_in_blocks(const Packing& p, const std::vector<std::size_t>& bounds) {
  const std::size_t n = p.x.size();
  Forces f(n);
  const Law law = reference_law();
  std::vector<contact::PairShare> shares(p.list.entries());
  for (std::size_t b = 0; b + 1 < bounds.size(); ++b) {
    contact::PairScratch scratch;
    contact::OverlapStats stats;
    contact::pair_forces_once(&law, 1, p.view(), p.box, p.list, 1e-6, bounds[b], bounds[b + 1],
                              shares.data(), scratch, f.view(), stats, false);
  }
  return f;
}

}  // namespace

TEST(PairForcesOnce, MatchesEveryEntryEvaluatedAndConservesMomentum) {
  const Packing p = crowded(400, 3);
  const std::size_t n = p.x.size();
  const Law law = reference_law();
  Forces full(n);
  std::vector<std::uint32_t> touching;
  contact::OverlapStats full_stats;
  contact::pair_forces<Law>(&law, 1, p.view(), p.box, p.list, nullptr, 1e-6, 0, n, touching, full.view(),
                            full_stats);
  const Forces once = once_in_blocks(p, {0, n});
  double scale = 0.0, torque_scale = 0.0, sum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    scale = std::max(scale, std::hypot(full.fx[i], full.fy[i], full.fz[i]));
    torque_scale = std::max(torque_scale, std::hypot(full.tx[i], full.ty[i], full.tz[i]));
    sum[0] += once.fx[i];
    sum[1] += once.fy[i];
    sum[2] += once.fz[i];
  }
  ASSERT_GT(scale, 0.0);
  ASSERT_GT(torque_scale, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_NEAR(once.fx[i], full.fx[i], 1e-12 * scale) << i;
    ASSERT_NEAR(once.fy[i], full.fy[i], 1e-12 * scale) << i;
    ASSERT_NEAR(once.fz[i], full.fz[i], 1e-12 * scale) << i;
    ASSERT_NEAR(once.tx[i], full.tx[i], 1e-12 * torque_scale) << i;
    ASSERT_NEAR(once.ty[i], full.ty[i], 1e-12 * torque_scale) << i;
    ASSERT_NEAR(once.tz[i], full.tz[i], 1e-12 * torque_scale) << i;
  }
  // Each pair's forces are exactly opposite: only the summation's rounding remains.
  for (double s : sum) EXPECT_NEAR(s, 0.0, 1e-12 * scale * static_cast<double>(n));
}

TEST(PairForcesOnce, AnySplitIntoBlocksGivesTheSameBits) {
  const Packing p = crowded(400, 11);
  const std::size_t n = p.x.size();
  const Forces whole = once_in_blocks(p, {0, n});
  const Forces split = once_in_blocks(p, {0, 1, 133, 134, 290, n});  // uneven, single-particle blocks
  EXPECT_EQ(whole.fx, split.fx);
  EXPECT_EQ(whole.fy, split.fy);
  EXPECT_EQ(whole.fz, split.fz);
  EXPECT_EQ(whole.tx, split.tx);
  EXPECT_EQ(whole.ty, split.ty);
  EXPECT_EQ(whole.tz, split.tz);
}

// The update pass's way (sim/simulation.cpp): the block's shares first, then summed
// chunk by chunk into each chunk's own small buffer (ForceView::base) just before its
// update. The same sums in the same order: the whole-block forces, bit for bit.
TEST(PairForcesOnce, SharesSummedChunkByChunkIntoOwnBuffersGiveTheSameBits) {
  const Packing p = crowded(400, 17);
  const std::size_t n = p.x.size();
  const Forces whole = once_in_blocks(p, {0, n});
  const Law law = reference_law();
  std::vector<contact::PairShare> shares(p.list.entries());
  const std::vector<std::size_t> blocks{0, 150, n};  // two threads' blocks
  Forces chunked(n);
  for (std::size_t b = 0; b + 1 < blocks.size(); ++b) {
    contact::PairScratch scratch;
    contact::OverlapStats stats;
    contact::pair_shares_once(&law, 1, p.view(), p.box, p.list, 1e-6, blocks[b], blocks[b + 1],
                              shares.data(), scratch, stats);
    ASSERT_GT(scratch.upper_count + scratch.lower_count, 0u);
    constexpr std::size_t kChunk = 32;
    for (std::size_t c0 = blocks[b]; c0 < blocks[b + 1]; c0 += kChunk) {
      const std::size_t c1 = std::min(c0 + kChunk, blocks[b + 1]);
      Forces buffer(kChunk);
      contact::ForceView out = buffer.view();
      out.base = c0;
      contact::add_pair_shares(p.list, shares.data(), scratch, c0, c1, out);
      for (std::size_t i = c0; i < c1; ++i) {
        chunked.fx[i] = buffer.fx[i - c0];
        chunked.fy[i] = buffer.fy[i - c0];
        chunked.fz[i] = buffer.fz[i - c0];
        chunked.tx[i] = buffer.tx[i - c0];
        chunked.ty[i] = buffer.ty[i - c0];
        chunked.tz[i] = buffer.tz[i - c0];
      }
    }
  }
  EXPECT_EQ(whole.fx, chunked.fx);
  EXPECT_EQ(whole.fy, chunked.fy);
  EXPECT_EQ(whole.fz, chunked.fz);
  EXPECT_EQ(whole.tx, chunked.tx);
  EXPECT_EQ(whole.ty, chunked.ty);
  EXPECT_EQ(whole.tz, chunked.tz);
}

namespace {
// pair_forces_once in blocks, each block keeping its scratch over the calls, one per
// reach (the pair pass's selection kept or made anew between them); the last call's forces.
Forces once_with_reaches(const Packing& p, const std::vector<std::size_t>& bounds,
                         const std::vector<contact::ListReach>& reaches, std::size_t* tested = nullptr) {
  const std::size_t n = p.x.size();
  Forces f(n);
  const Law law = reference_law();
  std::vector<contact::PairShare> shares(p.list.entries());
  if (tested != nullptr) *tested = 0;
  for (std::size_t b = 0; b + 1 < bounds.size(); ++b) {
    contact::PairScratch scratch;
    for (const contact::ListReach& reach : reaches) {
      contact::OverlapStats stats;
      contact::pair_forces_once(&law, 1, p.view(), p.box, p.list, 1e-6, bounds[b], bounds[b + 1], shares.data(),
                                scratch, f.view(), stats, false, reach);
    }
    if (tested != nullptr) {
      *tested += scratch.near_build >= 0 ? scratch.near_count
                                         : p.list.upper_begin(bounds[b + 1]) - p.list.upper_begin(bounds[b]);
    }
  }
  return f;
}
}  // namespace

// The pair pass tests only the entries, upper and lower, whose pair's gap at the list
// build does not exceed how far the spheres may have come closer since
// (contact::select_near): the forces are
// those of testing every entry, bit for bit, with the spheres moved by up to half the
// skin, in one block and in uneven ones, with the selection kept while the reach stays
// within it and made anew when it grows past it. With a reach that is too small for how
// far they moved, contacts are missed: the check has the power to see a wrong selection.
TEST(PairForcesOnce, TestingOnlyEntriesThatMayTouchGivesTheSameBits) {
  Packing p = crowded(400, 23);
  const std::size_t n = p.x.size();
  const double skin = 2e-4;  // crowded()'s
  core::Rng rng(5);
  std::vector<double> dx(n), dy(n), dz(n);
  for (std::size_t i = 0; i < n; ++i) {
    dx[i] = rng.uniform(-1.0, 1.0);
    dy[i] = rng.uniform(-1.0, 1.0);
    dz[i] = rng.uniform(-1.0, 1.0);
  }
  const std::vector<double> x0 = p.x, y0 = p.y, z0 = p.z;
  std::size_t entries = p.list.upper_begin(n), skipped_somewhere = 0;
  for (const double moved : {0.0, skin / 16, skin / 4}) {
    // Every sphere moved by at most `moved` in each coordinate: |d_i - d_j| <= 2 sqrt(3) moved.
    for (std::size_t i = 0; i < n; ++i) {
      p.x[i] = x0[i] + moved * dx[i];
      p.y[i] = y0[i] + moved * dy[i];
      p.z[i] = z0[i] + moved * dz[i];
    }
    const double reach = 2.0 * std::sqrt(3.0) * moved;
    const Forces all = once_in_blocks(p, {0, n});
    for (const auto& bounds : {std::vector<std::size_t>{0, n}, std::vector<std::size_t>{0, 1, 133, 134, 290, n}}) {
      std::size_t tested = 0;
      // A selection for no reach (the spheres where the list was built), made anew for
      // the whole reach, then kept for the same reach.
      const Forces near =
          once_with_reaches(p, bounds, {{0.0, 0.0, 1}, {reach, skin / 16, 1}, {reach, skin / 16, 1}}, &tested);
      EXPECT_EQ(near.fx, all.fx) << moved;
      EXPECT_EQ(near.fy, all.fy) << moved;
      EXPECT_EQ(near.fz, all.fz) << moved;
      EXPECT_EQ(near.tx, all.tx) << moved;
      EXPECT_EQ(near.ty, all.ty) << moved;
      EXPECT_EQ(near.tz, all.tz) << moved;
      EXPECT_LE(tested, entries);
      skipped_somewhere += entries - tested;
    }
    if (moved > 0.0) {
      const Forces blind = once_with_reaches(p, {0, n}, {{0.0, 0.0, 1}});
      EXPECT_NE(blind.fx, all.fx) << "moving by " << moved << " made no contact a zero reach misses";
    }
  }
  EXPECT_GT(skipped_somewhere, 0u) << "no entry was skipped: the selection was not exercised";
}
