#include "shakebox/neighbor/link_cells.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace shakebox::neighbor {

namespace {
// Block b's share of the cells, [first, last).
std::pair<std::size_t, std::size_t> cell_share(std::size_t cells, std::size_t blocks, std::size_t b) noexcept {
  return {cells * b / blocks, cells * (b + 1) / blocks};
}
}  // namespace

LinkCells::LinkCells(const core::Box& box, double min_cell_size) : box_(box) {
  if (!(min_cell_size > 0.0)) throw std::invalid_argument("link cells: cell size must be positive");
  for (int a = 0; a < 3; ++a) {
    const double l = box.length[a];
    std::size_t n = static_cast<std::size_t>(std::floor(l / min_cell_size));
    n = std::max<std::size_t>(n, 1);
    double size = l / static_cast<double>(n);
    if (a == 2 && n > kMaxLayers) {
      n = kMaxLayers;
      size = min_cell_size;  // the top cell reaches to infinity by clamping
    }
    counts_[a] = n;
    inv_size_[a] = 1.0 / size;
    dedupe_ = dedupe_ || (box.periodic[a] && n < 3);
  }
  std::stable_sort(fastest_first_.begin(), fastest_first_.end(),
                   [&](std::size_t a, std::size_t b) { return counts_[a] < counts_[b]; });
  std::size_t stride = 1;
  for (std::size_t a : fastest_first_) {
    stride_[a] = stride;
    stride *= counts_[a];
  }
  const std::size_t cells = cell_count();
  forward_start_.reserve(cells + 1);
  forward_start_.push_back(0);
  std::uint32_t around[27];
  for (std::size_t c = 0; c < cells; ++c) {
    const std::size_t count = adjacent(c, around);
    for (std::size_t a = 0; a < count; ++a) {
      if (around[a] > c) forward_.push_back(around[a]);
    }
    forward_start_.push_back(static_cast<std::uint32_t>(forward_.size()));
  }
}

std::size_t LinkCells::adjacent(std::size_t cell, std::uint32_t (&out)[27]) const noexcept {
  std::size_t c[3];
  const std::size_t f = fastest_first_[0], m = fastest_first_[1], s = fastest_first_[2];
  const std::size_t rest = cell / counts_[f];
  c[f] = cell % counts_[f];
  c[m] = rest % counts_[m];
  c[s] = rest / counts_[m];
  // Each axis' neighbouring indices (periodic images wrapped, closed edges dropped),
  // then every combination: z outer, y, x inner.
  std::size_t along[3][3], count_along[3] = {0, 0, 0};
  for (std::size_t a = 0; a < 3; ++a) {
    const long n = static_cast<long>(counts_[a]);
    for (int d = -1; d <= 1; ++d) {
      long v = static_cast<long>(c[a]) + d;
      if (v < 0 || v >= n) {
        if (!box_.periodic[a]) continue;
        v = (v + n) % n;
      }
      along[a][count_along[a]++] = static_cast<std::size_t>(v) * stride_[a];
    }
  }
  std::size_t count = 0;
  for (std::size_t kz = 0; kz < count_along[2]; ++kz) {
    for (std::size_t ky = 0; ky < count_along[1]; ++ky) {
      for (std::size_t kx = 0; kx < count_along[0]; ++kx) {
        out[count++] = static_cast<std::uint32_t>(along[2][kz] + along[1][ky] + along[0][kx]);
      }
    }
  }
  if (!dedupe_) return count;
  std::sort(out, out + count);
  return static_cast<std::size_t>(std::unique(out, out + count) - out);
}

void LinkCells::bin(const double* x, const double* y, const double* z, std::size_t n,
                    std::vector<std::size_t>& order, std::vector<std::size_t>& start) {
  count_block(x, y, z, 0, n, whole_);
  BinBlock* const one[] = {&whole_};
  offsets(one, n, order, start);
  place_block(0, n, whole_, order);
}

void LinkCells::count_block(const double* x, const double* y, const double* z, std::size_t first,
                            std::size_t last, BinBlock& block) const {
  block.cell.resize(last - first);
  block.next.assign(cell_count(), 0);
  for (std::size_t i = first; i < last; ++i) {
    const std::size_t c = cell_of(x[i], y[i], z[i]);
    block.cell[i - first] = c;
    ++block.next[c];
  }
}

void LinkCells::offsets(std::span<BinBlock* const> blocks, std::size_t n, std::vector<std::size_t>& order,
                        std::vector<std::size_t>& start) const {
  start.resize(cell_count() + 1);
  order.resize(n);
  for (std::size_t b = 0; b < blocks.size(); ++b) sum_cells(blocks, b);
  for (std::size_t b = 0; b < blocks.size(); ++b) start_cells(blocks, b, start);
}

void LinkCells::sum_cells(std::span<BinBlock* const> blocks, std::size_t block) const noexcept {
  const auto [first, last] = cell_share(cell_count(), blocks.size(), block);
  std::size_t count = 0;
  for (const BinBlock* b : blocks) {
    for (std::size_t c = first; c < last; ++c) count += b->next[c];
  }
  blocks[block]->share_count = count;
}

void LinkCells::start_cells(std::span<BinBlock* const> blocks, std::size_t block,
                            std::vector<std::size_t>& start) const noexcept {
  const std::size_t cells = cell_count();
  const auto [first, last] = cell_share(cells, blocks.size(), block);
  std::size_t at = 0;  // the spheres in the cells below this share
  for (std::size_t b = 0; b < block; ++b) at += blocks[b]->share_count;
  for (std::size_t c = first; c < last; ++c) {
    start[c] = at;
    for (BinBlock* b : blocks) {
      const std::size_t count = b->next[c];
      b->next[c] = at;  // the block's first slot in cell c
      at += count;
    }
  }
  if (block + 1 == blocks.size()) start[cells] = at;
}

void LinkCells::place_block(std::size_t first, std::size_t last, BinBlock& block,
                            std::vector<std::size_t>& order) {
  block.slot.resize(last - first);
  for (std::size_t i = first; i < last; ++i) {
    const std::size_t k = block.next[block.cell[i - first]]++;
    order[k] = i;
    block.slot[i - first] = k;
  }
}

}  // namespace shakebox::neighbor
