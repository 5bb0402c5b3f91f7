// Link cells (thesis 3.5.1): the box is cut into cells at least one interaction range
// wide, so that contacts are sought only in a particle's own and the 26 adjacent cells.
// Along a non-periodic axis coordinates outside the grid are clamped into its edge cells,
// which keeps every contact findable; so the grid has a single layer in z (see
// kMaxLayers): a submonolayer lives there, and higher spheres share its columns.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shakebox/core/box.hpp"

namespace shakebox::neighbor {

// One block's share of a binning (LinkCells::count_block ... place_block): its spheres'
// cells and, once placed, their slots in the order; per cell their count, then where its
// next sphere goes.
struct BinBlock {
  std::vector<std::size_t> cell, slot;
  std::vector<std::size_t> next;
  std::size_t share_count = 0;  // sum_cells: the spheres of every block in this block's share of the cells
};

class LinkCells {
 public:
  // min_cell_size [m]: the largest interaction range (diameter plus skin).
  LinkCells(const core::Box& box, double min_cell_size);

  // Inline: a list build bins every sphere, on one thread while the others wait, and as
  // calls (four per sphere) the binning was 1.7 % of the twin's step.
  [[nodiscard]] std::size_t cell_of(double x, double y, double z) const noexcept {
    return axis_index(x, 0) * stride_[0] + axis_index(y, 1) * stride_[1] + axis_index(z, 2) * stride_[2];
  }
  [[nodiscard]] std::size_t cell_count() const noexcept { return counts_[0] * counts_[1] * counts_[2]; }
  [[nodiscard]] const std::array<std::size_t, 3>& counts() const noexcept { return counts_; }
  // Indices of the distinct cells adjacent to (and including) cell c, in a fixed order; returns
  // their number (at most 27).
  std::size_t adjacent(std::size_t c, std::uint32_t (&out)[27]) const noexcept;
  // The adjacent cells of higher index than c, in adjacent()'s order: a half stencil,
  // each pair of neighbouring cells once. Kept from construction: a list build looks up
  // nearly one cell per sphere in a dilute layer, and adjacent() there (three integer
  // divisions and the 27-cell walk) was 3.4 % of the twin's step.
  [[nodiscard]] std::span<const std::uint32_t> forward(std::size_t c) const noexcept {
    return {forward_.data() + forward_start_[c], forward_.data() + forward_start_[c + 1]};
  }

  // Counting sort of particles by cell: after the call, particles in cell c are
  // order[start[c]] ... order[start[c+1]-1], in ascending index order.
  void bin(const double* x, const double* y, const double* z, std::size_t n,
           std::vector<std::size_t>& order, std::vector<std::size_t>& start);
  // bin() in parts, so that threads share it and the result is bin()'s for any split:
  // count_block for blocks [first, last) covering 0..n in order, in parallel; offsets
  // once, with the blocks in that order (a cell's spheres from earlier blocks first, so
  // ascending); place_block for each block, in parallel (each writes its own slots).
  void count_block(const double* x, const double* y, const double* z, std::size_t first, std::size_t last,
                   BinBlock& block) const;
  void offsets(std::span<BinBlock* const> blocks, std::size_t n, std::vector<std::size_t>& order,
               std::vector<std::size_t>& start) const;
  // offsets in parts, each block b taking the b-th of blocks.size() equal shares of the
  // cells: sum_cells for each block, in parallel; then, with start sized cell_count() + 1,
  // start_cells for each, in parallel. On one thread, while the others waited, offsets
  // was 1.3 % of the twin's two-thread step (some 6000 cells, nearly all a line apart).
  void sum_cells(std::span<BinBlock* const> blocks, std::size_t block) const noexcept;
  void start_cells(std::span<BinBlock* const> blocks, std::size_t block, std::vector<std::size_t>& start) const noexcept;
  static void place_block(std::size_t first, std::size_t last, BinBlock& block, std::vector<std::size_t>& order);

  // One z layer: a submonolayer's spheres all lie within a cell's height of the floor,
  // and the rare jumping sphere costs less in their column than 18 mostly empty cells
  // above every sphere would (measured: 5 % of the whole step in the stripe regime).
  static constexpr std::size_t kMaxLayers = 1;

 private:
  [[nodiscard]] std::size_t axis_index(double c, int axis) const noexcept {
    if (box_.periodic[axis]) c = box_.wrap(c, axis);
    const double f = c * inv_size_[axis];
    const long n = static_cast<long>(counts_[axis]);
    const long i = f > 0.0 ? static_cast<long>(f) : 0;  // NaN and negatives land in cell 0
    return static_cast<std::size_t>(i < n - 1 ? i : n - 1);
  }
  core::Box box_;
  std::array<std::size_t, 3> counts_{};
  // Cell index = sum of axis index x stride, the axis with the fewest cells running
  // fastest: across a long narrow tray (160 x 8 cells) a cell's neighbours lie a few
  // cells away in index, not a whole row of 160, so a spatial sort puts spheres in
  // contact close together in memory, and the threads' blocks meet along the short side.
  std::array<std::size_t, 3> stride_{};
  std::array<std::size_t, 3> fastest_first_{0, 1, 2};  // the axes in that order
  std::array<double, 3> inv_size_{};
  std::vector<std::uint32_t> forward_start_, forward_;  // forward(c): CSR over the cells
  bool dedupe_ = false;  // fewer than three cells along a periodic axis: neighbour cells recur
  BinBlock whole_;  // bin()'s one block, reused: no allocation per build
};

}  // namespace shakebox::neighbor
