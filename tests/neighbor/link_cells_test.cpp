#include "shakebox/neighbor/link_cells.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace shakebox;

namespace {

core::Box tray_box() {
  core::Box box;
  box.length = {0.4, 0.02, 0.1};
  box.periodic = {true, false, false};
  return box;
}

// The cell of a point at the centre of cell (ix, iy, iz) of the grid.
std::size_t cell_at(const neighbor::LinkCells& cells, const core::Box& box, std::size_t ix, std::size_t iy,
                    std::size_t iz) {
  const auto& n = cells.counts();
  const double h[3] = {box.length[0] / static_cast<double>(n[0]), box.length[1] / static_cast<double>(n[1]),
                       box.length[2] / static_cast<double>(n[2])};
  return cells.cell_of((static_cast<double>(ix) + 0.5) * h[0], (static_cast<double>(iy) + 0.5) * h[1],
                       (static_cast<double>(iz) + 0.5) * h[2]);
}

}  // namespace

// Across the long narrow tray the short axis runs fastest: a step across the tray is one
// cell in index, a step along it eight (one column), so spheres in contact sit close
// together in memory once sorted by cell.
TEST(LinkCells, TheAxisWithFewestCellsRunsFastest) {
  const core::Box box = tray_box();
  neighbor::LinkCells cells(box, 2.5e-3);
  ASSERT_EQ(cells.counts()[0], 160u);
  ASSERT_EQ(cells.counts()[1], 8u);
  ASSERT_EQ(cells.counts()[2], 1u);
  const std::size_t c = cell_at(cells, box, 40, 3, 0);
  EXPECT_EQ(cell_at(cells, box, 40, 4, 0), c + 1);
  EXPECT_EQ(cell_at(cells, box, 41, 3, 0), c + 8);
  std::set<std::size_t> all;
  for (std::size_t ix = 0; ix < 160; ++ix) {
    for (std::size_t iy = 0; iy < 8; ++iy) all.insert(cell_at(cells, box, ix, iy, 0));
  }
  EXPECT_EQ(all.size(), cells.cell_count());
  EXPECT_EQ(*all.rbegin(), cells.cell_count() - 1);
}

// adjacent() gives exactly the cells whose grid coordinates differ from the cell's by at
// most one along every axis, with periodic axes wrapped, once each: checked against
// every pair of cells, for grids with each axis fastest and with too few cells along a
// periodic axis for the 27 neighbours to be distinct. forward() is the half stencil the
// list build walks: those of higher index, in adjacent()'s order (the list's row order).
TEST(LinkCells, AdjacentCellsAreTheNeighbourhoodOnTheGrid) {
  struct Case {
    std::array<double, 3> length;
    std::array<bool, 3> periodic;
  };
  const Case cases[] = {{{0.4, 0.02, 0.1}, {true, false, false}},
                        {{0.02, 0.4, 0.1}, {false, true, false}},
                        {{0.01, 0.03, 0.02}, {true, true, true}},
                        {{0.004, 0.03, 0.02}, {true, false, true}}};
  for (const Case& k : cases) {
    core::Box box;
    box.length = k.length;
    box.periodic = k.periodic;
    neighbor::LinkCells cells(box, 2.5e-3);
    const auto& n = cells.counts();
    std::vector<std::array<std::size_t, 3>> coords(cells.cell_count());
    for (std::size_t ix = 0; ix < n[0]; ++ix) {
      for (std::size_t iy = 0; iy < n[1]; ++iy) {
        for (std::size_t iz = 0; iz < n[2]; ++iz) coords[cell_at(cells, box, ix, iy, iz)] = {ix, iy, iz};
      }
    }
    auto near = [&](std::size_t a, std::size_t b) {
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const long d = static_cast<long>(coords[a][axis]) - static_cast<long>(coords[b][axis]);
        const long len = static_cast<long>(n[axis]);
        const bool close = std::abs(d) <= 1 || (box.periodic[axis] && len - std::abs(d) <= 1);
        if (!close) return false;
      }
      return true;
    };
    for (std::size_t c = 0; c < cells.cell_count(); ++c) {
      std::uint32_t out[27];
      const std::size_t count = cells.adjacent(c, out);
      const std::set<std::uint32_t> got(out, out + count);
      EXPECT_EQ(got.size(), count) << "cell " << c << " listed a neighbour twice";
      std::set<std::uint32_t> expected;
      for (std::size_t d = 0; d < cells.cell_count(); ++d) {
        if (near(c, d)) expected.insert(static_cast<std::uint32_t>(d));
      }
      EXPECT_EQ(got, expected) << "cell " << c;
      std::vector<std::uint32_t> higher;
      for (std::size_t a = 0; a < count; ++a) {
        if (out[a] > c) higher.push_back(out[a]);
      }
      const auto forward = cells.forward(c);
      EXPECT_EQ(std::vector<std::uint32_t>(forward.begin(), forward.end()), higher) << "cell " << c;
    }
  }
}

// bin() is a stable counting sort by cell (each cell's spheres in ascending index), and
// the binning in blocks (count_block, offsets or its parts sum_cells and start_cells,
// place_block: threads sharing a list build) gives the same order and starts for any
// split, with each block's slots where its spheres landed.
TEST(LinkCells, BinningInBlocksIsTheWholeBinningForAnySplit) {
  const core::Box box = tray_box();
  neighbor::LinkCells cells(box, 2.5e-3);
  const std::size_t n = 3001;
  std::vector<double> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Spread by a fixed sequence over the box, some outside it along the periodic x
    // (wrapped) and above its single layer (clamped).
    x[i] = std::fmod(0.6180339887 * static_cast<double>(i), 1.0) * 0.5 - 0.05;
    y[i] = std::fmod(0.7548776662 * static_cast<double>(i), 1.0) * 0.02;
    z[i] = std::fmod(0.5698402910 * static_cast<double>(i), 1.0) * 0.12;
  }
  std::vector<std::size_t> order, start;
  cells.bin(x.data(), y.data(), z.data(), n, order, start);
  ASSERT_EQ(start.size(), cells.cell_count() + 1);
  ASSERT_EQ(start.back(), n);
  std::vector<bool> seen(n, false);
  for (std::size_t c = 0; c < cells.cell_count(); ++c) {
    for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
      const std::size_t i = order[k];
      ASSERT_FALSE(seen[i]);
      seen[i] = true;
      EXPECT_EQ(cells.cell_of(x[i], y[i], z[i]), c);
      if (k > start[c]) {
        EXPECT_LT(order[k - 1], i) << "cell " << c;
      }
    }
  }
  const std::vector<std::vector<std::size_t>> splits = {{0, n}, {0, 1, n}, {0, 1234, 2000, n}, {0, n, n}, {0, 0, 17, n}};
  for (const auto& split : splits) {
    std::vector<neighbor::BinBlock> blocks(split.size() - 1);
    std::vector<neighbor::BinBlock*> in_order;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      cells.count_block(x.data(), y.data(), z.data(), split[b], split[b + 1], blocks[b]);
      in_order.push_back(&blocks[b]);
    }
    std::vector<std::size_t> order_b, start_b;
    if (blocks.size() < 3) {
      cells.offsets(in_order, n, order_b, start_b);
    } else {
      // offsets in its parts, each in the reverse of block order: threads finish them in any order.
      start_b.resize(cells.cell_count() + 1);
      order_b.resize(n);
      for (std::size_t b = blocks.size(); b-- > 0;) cells.sum_cells(in_order, b);
      for (std::size_t b = blocks.size(); b-- > 0;) cells.start_cells(in_order, b, start_b);
    }
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      neighbor::LinkCells::place_block(split[b], split[b + 1], blocks[b], order_b);
    }
    EXPECT_EQ(order_b, order) << blocks.size() << " blocks";
    EXPECT_EQ(start_b, start) << blocks.size() << " blocks";
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      for (std::size_t i = split[b]; i < split[b + 1]; ++i) {
        EXPECT_EQ(order[blocks[b].slot[i - split[b]]], i);
        EXPECT_EQ(blocks[b].cell[i - split[b]], cells.cell_of(x[i], y[i], z[i]));
      }
    }
  }
}
