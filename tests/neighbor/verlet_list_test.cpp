// Link cells + Verlet list against brute force in random periodic boxes: every pair
// within R_i + R_j + skin is listed, for both partners, and nothing else.
#include "shakebox/neighbor/verlet_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "shakebox/core/rng.hpp"

using namespace shakebox;

namespace {
// n spheres of the reference tray's radii at random places in the box.
struct Spheres {
  std::vector<double> x, y, z, r;
};
Spheres random_spheres(const core::Box& box, std::size_t n, std::uint64_t seed) {
  core::Rng rng(seed);
  Spheres s{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = rng.uniform(0, box.length[0]);
    s.y[i] = rng.uniform(0, box.length[1]);
    s.z[i] = rng.uniform(0, box.length[2]);
    s.r[i] = rng.uniform(2.5e-4, 5e-4);
  }
  return s;
}

void check_against_brute_force(const core::Box& box, std::size_t n, std::uint64_t seed, double skin) {
  const auto [x, y, z, r] = random_spheres(box, n, seed);
  neighbor::LinkCells cells(box, 2 * 5e-4 + skin);
  std::vector<std::size_t> order, start;
  cells.bin(x.data(), y.data(), z.data(), n, order, start);
  neighbor::VerletList list;
  list.build(cells, box, x.data(), y.data(), z.data(), r.data(), n, skin, order, start);
  std::size_t expected_entries = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::size_t> listed;
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      EXPECT_TRUE(listed.insert(list.neighbor(e)).second) << "duplicate partner";
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = box.minimum_image(x[i] - x[j], 0);
      const double dy = box.minimum_image(y[i] - y[j], 1);
      const double dz = box.minimum_image(z[i] - z[j], 2);
      const double range = r[i] + r[j] + skin;
      const bool near = dx * dx + dy * dy + dz * dz < range * range;
      EXPECT_EQ(near, listed.count(j) == 1) << "pair " << i << " " << j;
      expected_entries += near;
    }
  }
  EXPECT_EQ(list.entries(), expected_entries);
}
}  // namespace

TEST(VerletList, MatchesBruteForceInPeriodicX) {
  core::Box box;
  box.length = {0.02, 0.008, 0.004};
  box.periodic = {true, false, false};
  check_against_brute_force(box, 600, 3, 2e-4);
}

TEST(VerletList, MatchesBruteForceFullyPeriodic) {
  core::Box box;
  box.length = {0.01, 0.01, 0.006};
  box.periodic = {true, true, true};
  check_against_brute_force(box, 800, 11, 1e-4);
}

TEST(VerletList, MatchesBruteForceWithFewCellsAlongAPeriodicAxis) {
  // Two cells across y: the same neighbour cell is reached both ways and must count once.
  core::Box box;
  box.length = {0.01, 0.0025, 0.004};
  box.periodic = {true, true, false};
  check_against_brute_force(box, 200, 5, 2e-4);
}

TEST(DisplacementBounds, UniformShiftNeedsNoRebuild) {
  neighbor::DisplacementBounds b;
  for (int i = 0; i < 10; ++i) b.include(0.003, -0.001, 0.0);
  EXPECT_EQ(b.diagonal_squared(), 0.0);
}

TEST(DisplacementBounds, RelativeDisplacementsSpanTheBox) {
  neighbor::DisplacementBounds a, b;
  a.include(0.001, 0.0, 0.0);
  b.include(-0.002, 0.0, 0.0004);
  a.merge(b);
  EXPECT_DOUBLE_EQ(a.diagonal_squared(), 0.003 * 0.003 + 0.0004 * 0.0004);
  neighbor::DisplacementBounds empty;
  EXPECT_EQ(empty.diagonal_squared(), 0.0);
}

// Spheres spread alike in every direction: the corners of the bounding box are made by
// different spheres, and 2 max |d - c| about its centre is the true largest relative
// displacement, sqrt(3) below the diagonal.
TEST(DisplacementBounds, AnIsotropicSpreadIsBoundedByTheSphereAroundTheShift) {
  neighbor::DisplacementBounds b;
  const double rho = 1e-4;
  for (int a = 0; a < 3; ++a) {
    double d[3] = {0.0, 0.0, 0.0};
    for (double sign : {-1.0, 1.0}) {
      d[a] = sign * rho;
      b.include(d[0], d[1], d[2]);
    }
  }
  EXPECT_DOUBLE_EQ(b.diagonal_squared(), 12.0 * rho * rho);
  EXPECT_DOUBLE_EQ(b.relative_squared(), 4.0 * rho * rho);
  double c[3];
  b.centre(c);
  EXPECT_EQ(c[0], 0.0);
  EXPECT_EQ(c[2], 0.0);
}

// The criterion's premise, for random displacements and random (stale) shifts: the bound
// is never below the largest |d_i - d_j|, and it is the diagonal when that is smaller.
TEST(DisplacementBounds, NeverBelowTheLargestRelativeDisplacement) {
  core::Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    neighbor::DisplacementBounds b;
    for (double& c : b.shift) c = 2e-4 * (rng.uniform() - 0.5);
    std::vector<std::array<double, 3>> d(20);
    for (auto& v : d) {
      for (double& x : v) x = 1e-4 * (rng.uniform() - 0.5) + (trial % 2 == 0 ? 3e-4 : 0.0);
      b.include(v[0], v[1], v[2]);
    }
    double largest = 0.0;
    for (const auto& p : d) {
      for (const auto& q : d) {
        largest = std::max(largest, (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                        (p[2] - q[2]) * (p[2] - q[2]));
      }
    }
    EXPECT_GE(b.relative_squared(), largest * (1.0 - 1e-12)) << "trial " << trial;
    EXPECT_LE(b.relative_squared(), b.diagonal_squared());
  }
  // A layer carried as a whole, far from the shift: the diagonal (zero) decides.
  neighbor::DisplacementBounds carried;
  carried.shift[0] = 0.01;
  for (int i = 0; i < 5; ++i) carried.include(0.003, -0.001, 0.0);
  EXPECT_EQ(carried.relative_squared(), 0.0);
}

// Threads build the list in blocks (collect_rows; arrange as count_rows, offset_rows and
// size_entries; place_rows): any split must give
// exactly the list built at once, entry for entry, so that force sums keep their order.
TEST(VerletList, BuiltInBlocksEqualsBuiltAtOnce) {
  core::Box box;
  box.length = {0.02, 0.008, 0.004};
  box.periodic = {true, false, false};
  const std::size_t n = 700;
  const double skin = 2e-4;
  const auto [x, y, z, r] = random_spheres(box, n, 17);
  neighbor::LinkCells cells(box, 2 * 5e-4 + skin);
  std::vector<std::size_t> order, start;
  cells.bin(x.data(), y.data(), z.data(), n, order, start);
  neighbor::VerletList whole;
  whole.build(cells, box, x.data(), y.data(), z.data(), r.data(), n, skin, order, start);

  const std::size_t bounds[] = {0, 1, 250, 251, 700};  // uneven, one block of a single particle
  neighbor::VerletList blocks;
  blocks.index_cells(order, start, n);
  std::vector<neighbor::VerletRows> rows(4);
  for (std::size_t b = 0; b < 4; ++b) {
    blocks.collect_rows(cells, box, x.data(), y.data(), z.data(), r.data(), skin, order, start, bounds[b],
                        bounds[b + 1], rows[b]);
  }
  std::vector<neighbor::VerletRows*> parts;
  for (auto& part : rows) parts.push_back(&part);
  // arrange in its parts, each in the reverse of block order: threads finish them in any order.
  for (std::size_t b = 4; b-- > 0;) blocks.count_rows(parts, b);
  for (std::size_t b = 4; b-- > 0;) blocks.offset_rows(parts, b);
  blocks.size_entries(parts);
  for (std::size_t b = 0; b < 4; ++b) blocks.place_rows(rows[b], bounds[b]);
  ASSERT_GT(whole.entries(), n);
  EXPECT_EQ(blocks.offsets(), whole.offsets());
  EXPECT_EQ(blocks.neighbors(), whole.neighbors());
  for (std::size_t e = 0; e < whole.entries(); ++e) {
    ASSERT_EQ(blocks.owner(e), whole.owner(e)) << e;
    ASSERT_EQ(blocks.mirror_data()[e], whole.mirror_data()[e]) << e;
  }
  for (const auto half : {&neighbor::VerletList::upper, &neighbor::VerletList::lower}) {
    EXPECT_EQ((blocks.*half)().entry, (whole.*half)().entry);
    EXPECT_EQ((blocks.*half)().owner, (whole.*half)().owner);
    EXPECT_EQ((blocks.*half)().neighbor, (whole.*half)().neighbor);
    EXPECT_EQ((blocks.*half)().other, (whole.*half)().other);
  }
  for (std::size_t i = 0; i <= n; ++i) ASSERT_EQ(blocks.upper_begin(i), whole.upper_begin(i)) << i;
}

// Each pair is listed twice; its upper entry (from the sphere first in cell order) and its
// lower entry are each other's mirrors, and the upper and lower arrays hold them in row
// order.
TEST(VerletList, UpperAndLowerEntriesAreMirrors) {
  core::Box box;
  box.length = {0.02, 0.008, 0.004};
  box.periodic = {true, true, false};
  const std::size_t n = 500;
  const double skin = 2e-4;
  const auto [x, y, z, r] = random_spheres(box, n, 5);
  neighbor::LinkCells cells(box, 2 * 5e-4 + skin);
  std::vector<std::size_t> order, start;
  cells.bin(x.data(), y.data(), z.data(), n, order, start);
  neighbor::VerletList list;
  list.build(cells, box, x.data(), y.data(), z.data(), r.data(), n, skin, order, start);
  ASSERT_GT(list.entries(), n);
  ASSERT_EQ(list.entries() % 2, 0u);
  const std::uint32_t* mirror = list.mirror_data();
  for (std::size_t e = 0; e < list.entries(); ++e) {
    ASSERT_EQ(list.owner(mirror[e]), list.neighbor(e)) << e;
    ASSERT_EQ(list.neighbor(mirror[e]), list.owner(e)) << e;
    ASSERT_EQ(mirror[mirror[e]], e) << e;
  }
  // A pair's upper entry is in the row of the sphere that comes first in the order of
  // the cells, then of the indices; a row holds its upper entries first.
  auto first_of_pair = [&](std::size_t i, std::size_t j) {
    const std::size_t ci = cells.cell_of(x[i], y[i], z[i]), cj = cells.cell_of(x[j], y[j], z[j]);
    return ci != cj ? ci < cj : i < j;
  };
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::uint32_t> upper, lower;
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      (first_of_pair(i, list.neighbor(e)) ? upper : lower).push_back(static_cast<std::uint32_t>(e));
    }
    ASSERT_TRUE(std::is_sorted(upper.begin(), upper.end()) && std::is_sorted(lower.begin(), lower.end()));
    if (!upper.empty() && !lower.empty()) {
      ASSERT_LT(upper.back(), lower.front()) << i;
    }
    const auto& u = list.upper().entry;
    const auto& l = list.lower().entry;
    ASSERT_EQ(std::vector<std::uint32_t>(u.begin() + static_cast<std::ptrdiff_t>(list.upper_begin(i)),
                                         u.begin() + static_cast<std::ptrdiff_t>(list.upper_begin(i + 1))),
              upper)
        << i;
    ASSERT_EQ(std::vector<std::uint32_t>(l.begin() + static_cast<std::ptrdiff_t>(list.lower_begin(i)),
                                         l.begin() + static_cast<std::ptrdiff_t>(list.lower_begin(i + 1))),
              lower)
        << i;
  }
  // What the pair loops read of each half: owner, partner and the way to the mirror.
  for (std::size_t k = 0; k < list.entries() / 2; ++k) {
    const std::uint32_t e = list.upper().entry[k];
    ASSERT_EQ(list.upper().owner[k], list.owner(e));
    ASSERT_EQ(list.upper().neighbor[k], list.neighbor(e));
    ASSERT_EQ(list.upper().other[k], mirror[e]);
    const std::uint32_t f = list.lower().entry[k];
    ASSERT_EQ(list.lower().owner[k], list.owner(f));
    ASSERT_EQ(list.lower().neighbor[k], list.neighbor(f));
    ASSERT_EQ(list.upper().entry[list.lower().other[k]], mirror[f]);
  }
}
