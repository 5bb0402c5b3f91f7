#include "shakebox/neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shakebox::neighbor {

namespace {
// The first row of block b.
std::size_t first_row(std::span<VerletRows* const> blocks, std::size_t block) noexcept {
  std::size_t first = 0;
  for (std::size_t b = 0; b < block; ++b) first += blocks[b]->row_end.size();
  return first;
}
}  // namespace

void VerletList::size_cells(std::size_t n) {
  cell_of_particle_.resize(n);
  slot_of_particle_.resize(n);
  upper_count_.resize(n);
  lower_count_.resize(n);
  offsets_.resize(n + 1);
  upper_offsets_.resize(n + 1);
}

void VerletList::index_block(std::size_t first, const BinBlock& block) noexcept {
  std::copy(block.cell.begin(), block.cell.end(), cell_of_particle_.begin() + static_cast<std::ptrdiff_t>(first));
  std::copy(block.slot.begin(), block.slot.end(), slot_of_particle_.begin() + static_cast<std::ptrdiff_t>(first));
}

void VerletList::index_cells(const std::vector<std::size_t>& order, const std::vector<std::size_t>& start,
                             std::size_t n) {
  size_cells(n);
  for (std::size_t c = 0; c + 1 < start.size(); ++c) {
    for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
      cell_of_particle_[order[k]] = c;
      slot_of_particle_[order[k]] = k;
    }
  }
}

void VerletList::collect_rows(const LinkCells& cells, const core::Box& box, const double* x,
                              const double* y, const double* z, const double* radius, double skin,
                              const std::vector<std::size_t>& order,
                              const std::vector<std::size_t>& start, std::size_t first,
                              std::size_t last, VerletRows& out) const {
  core::with_periodic_axes(box, [&]<bool kX, bool kY, bool kZ>() {
    collect_rows_in<kX, kY, kZ>(cells, box, x, y, z, radius, skin, order, start, first, last, out);
  });
}

template <bool kPeriodicX, bool kPeriodicY, bool kPeriodicZ>
void VerletList::collect_rows_in(const LinkCells& cells, const core::Box& box, const double* x,
                                 const double* y, const double* z, const double* radius, double skin,
                                 const std::vector<std::size_t>& order,
                                 const std::vector<std::size_t>& start, std::size_t first,
                                 std::size_t last, VerletRows& out) const {
  out.row_end.resize(last - first);
  out.partner_count.assign(cell_of_particle_.size(), 0);
  std::size_t count_in_block = 0;  // out.neighbors is grown ahead and only its head used
  // Minimum images only along periodic axes: the corrections along closed ones were a
  // third of the candidate loop's arithmetic.
  const double lx = box.length[0], ly = box.length[1], lz = box.length[2];
  const double inv_lx = 1.0 / lx, inv_ly = 1.0 / ly, inv_lz = 1.0 / lz;
  // Particles are visited in index order so the list, and every force sum, is the same
  // whatever the binning history. Each pair is tested once, from the particle that
  // comes first in the order of the cells and, within a cell, of the indices (a half
  // stencil): from i, the rest of its own cell and the adjacent cells of higher index.
  for (std::size_t i = first; i < last; ++i) {
    const std::size_t cell = cell_of_particle_[i];
    const std::span<const std::uint32_t> stencil = cells.forward(cell);
    const std::uint32_t* forward = stencil.data();
    const std::size_t count = stencil.size();
    const std::size_t own_begin = slot_of_particle_[i] + 1, own_end = start[cell + 1];
    std::size_t candidates = own_end - own_begin;
    for (std::size_t a = 0; a < count; ++a) candidates += start[forward[a] + 1] - start[forward[a]];
    if (out.neighbors.size() < count_in_block + candidates) out.neighbors.resize(2 * (count_in_block + candidates));
    const double xi = x[i], yi = y[i], zi = z[i], ri = radius[i];
    auto test = [&](std::size_t k) {
      const std::size_t j = order[k];
      double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
      if constexpr (kPeriodicX) dx -= lx * std::nearbyint(dx * inv_lx);
      if constexpr (kPeriodicY) dy -= ly * std::nearbyint(dy * inv_ly);
      if constexpr (kPeriodicZ) dz -= lz * std::nearbyint(dz * inv_lz);
      const double range = ri + radius[j] + skin;
      // Branch-free append: a branch on the distance would be mispredicted often.
      out.neighbors[count_in_block] = static_cast<std::uint32_t>(j);
      const std::size_t in_range = dx * dx + dy * dy + dz * dz < range * range ? 1 : 0;
      count_in_block += in_range;
      out.partner_count[j] += static_cast<std::uint32_t>(in_range);
    };
    for (std::size_t k = own_begin; k < own_end; ++k) test(k);
    for (std::size_t a = 0; a < count; ++a) {
      for (std::size_t k = start[forward[a]]; k < start[forward[a] + 1]; ++k) test(k);
    }
    out.row_end[i - first] = count_in_block;
  }
}

void VerletList::resize(std::size_t n, std::size_t entries) {
  offsets_.resize(n + 1);
  upper_offsets_.resize(n + 1);
  resize_entries(entries);
}

void VerletList::resize_entries(std::size_t entries) {
  offsets_.back() = entries;
  neighbors_.resize(entries);
  owners_.resize(entries);
  mirror_.resize(entries);
  // Each pair has one upper and one lower entry.
  upper_offsets_.back() = entries / 2;
  upper_.resize(entries / 2);
  lower_.resize(entries / 2);
  upper_gap_.resize(entries / 2);
}

void VerletList::arrange(std::span<VerletRows* const> blocks) {
  for (std::size_t b = 0; b < blocks.size(); ++b) count_rows(blocks, b);
  for (std::size_t b = 0; b < blocks.size(); ++b) offset_rows(blocks, b);
  size_entries(blocks);
}

void VerletList::count_rows(std::span<VerletRows* const> blocks, std::size_t block) {
  // Row lengths: the upper entries the block collected for its rows, and the lower
  // entries every block's upper entries make in them.
  VerletRows& own = *blocks[block];
  const std::size_t first = first_row(blocks, block), rows = own.row_end.size();
  std::size_t* __restrict upper = upper_count_.data() + first;
  std::size_t* __restrict lower = lower_count_.data() + first;
  for (std::size_t k = 0; k < rows; ++k) upper[k] = own.row_end[k] - (k == 0 ? 0 : own.row_end[k - 1]);
  std::fill(lower, lower + rows, std::size_t{0});
  for (const VerletRows* b : blocks) {
    const std::uint32_t* partners = b->partner_count.data() + first;
    for (std::size_t k = 0; k < rows; ++k) lower[k] += partners[k];
  }
  own.row_uppers = own.entries();
  own.row_entries = own.row_uppers;
  for (std::size_t k = 0; k < rows; ++k) own.row_entries += lower[k];
  own.lower_next.resize(own.partner_count.size());  // written by every block (offset_rows)
}

void VerletList::offset_rows(std::span<VerletRows* const> blocks, std::size_t block) noexcept {
  const std::size_t first = first_row(blocks, block), last = first + blocks[block]->row_end.size();
  std::size_t e = 0, u = 0;  // the entries of the rows below this block's, all and upper
  for (std::size_t b = 0; b < block; ++b) {
    e += blocks[b]->row_entries;
    u += blocks[b]->row_uppers;
  }
  for (std::size_t r = first; r < last; ++r) {
    offsets_[r] = e;
    upper_offsets_[r] = u;
    // Within row r's lower part, the blocks' entries in block order: ascending partners.
    std::size_t next = e + upper_count_[r];
    for (VerletRows* b : blocks) {
      b->lower_next[r] = next;
      next += b->partner_count[r];
    }
    e += upper_count_[r] + lower_count_[r];
    u += upper_count_[r];
  }
}

void VerletList::size_entries(std::span<VerletRows* const> blocks) {
  std::size_t entries = 0;
  for (const VerletRows* b : blocks) entries += b->row_entries;
  resize_entries(entries);
}

void VerletList::place_rows(VerletRows& rows, std::size_t first) noexcept {
  std::size_t k = 0;
  for (std::size_t r = 0; r < rows.row_end.size(); ++r) {
    const auto i = static_cast<std::uint32_t>(first + r);
    std::size_t e = offsets_[i], u = upper_offsets_[i];
    for (; k < rows.row_end[r]; ++k, ++e, ++u) {
      const std::uint32_t j = rows.neighbors[k];
      neighbors_[e] = j;
      owners_[e] = i;
      // The mirror, (j, i), in j's lower part; its position among the lower entries is
      // its offset there, counted from the end of j's upper entries.
      const std::size_t f = rows.lower_next[j]++;
      neighbors_[f] = i;
      owners_[f] = j;
      mirror_[e] = static_cast<std::uint32_t>(f);
      mirror_[f] = static_cast<std::uint32_t>(e);
      const std::size_t l = f - upper_offsets_[j + 1];
      upper_.entry[u] = static_cast<std::uint32_t>(e);
      upper_.owner[u] = i;
      upper_.neighbor[u] = j;
      upper_.other[u] = static_cast<std::uint32_t>(f);
      lower_.entry[l] = static_cast<std::uint32_t>(f);
      lower_.owner[l] = j;
      lower_.neighbor[l] = i;
      lower_.other[l] = static_cast<std::uint32_t>(u);
    }
  }
}

void VerletList::measure_gaps(const core::Box& box, const double* x, const double* y, const double* z,
                              const double* radius, std::size_t first, std::size_t last) noexcept {
  for (std::size_t i = first; i < last; ++i) {
    for (std::size_t u = upper_offsets_[i]; u < upper_offsets_[i + 1]; ++u) {
      const std::uint32_t j = upper_.neighbor[u];
      const double dx = box.minimum_image(x[i] - x[j], 0), dy = box.minimum_image(y[i] - y[j], 1),
                   dz = box.minimum_image(z[i] - z[j], 2);
      const double contact = radius[i] + radius[j];
      const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) - contact - 1e-6 * contact;
      upper_gap_[u] = std::nextafter(static_cast<float>(gap), -std::numeric_limits<float>::infinity());
    }
  }
}

void VerletList::link_mirrors(std::size_t first, std::size_t last) noexcept {
  for (std::size_t i = first; i < last; ++i) {
    for (std::size_t e = offsets_[i]; e < offsets_[i + 1]; ++e) {
      const std::uint32_t j = neighbors_[e];
      std::size_t f = offsets_[j];
      while (neighbors_[f] != i) ++f;  // the list is symmetric: (j, i) is in row j
      mirror_[e] = static_cast<std::uint32_t>(f);
    }
  }
  // Every row's upper positions are set (assign) before any mirror is linked.
  for (std::size_t u = upper_offsets_[first]; u < upper_offsets_[last]; ++u) {
    upper_.other[u] = mirror_[upper_.entry[u]];
  }
  for (std::size_t l = lower_begin(first); l < lower_begin(last); ++l) {
    lower_.other[l] = upper_position_[mirror_[lower_.entry[l]]];
  }
}

void VerletList::assign(std::vector<std::size_t> offsets, std::vector<std::uint32_t> neighbors,
                        std::vector<std::size_t> upper_offsets) {
  const std::size_t n = offsets.size() - 1;
  resize(n, neighbors.size());
  upper_position_.resize(neighbors.size());
  offsets_ = std::move(offsets);
  neighbors_ = std::move(neighbors);
  const bool saved_halves = upper_offsets.size() == n + 1;
  std::size_t u = 0, l = 0;
  for (std::size_t i = 0; i < n; ++i) {
    upper_offsets_[i] = u;
    const std::size_t uppers = saved_halves ? upper_offsets[i + 1] - upper_offsets[i] : 0;
    for (std::size_t e = offsets_[i]; e < offsets_[i + 1]; ++e) {
      const std::uint32_t j = neighbors_[e];
      owners_[e] = static_cast<std::uint32_t>(i);
      const bool upper = saved_halves ? e - offsets_[i] < uppers : j > i;
      ListHalf& half = upper ? upper_ : lower_;
      std::size_t& next = upper ? u : l;
      if (upper) upper_position_[e] = static_cast<std::uint32_t>(u);
      half.entry[next] = static_cast<std::uint32_t>(e);
      half.owner[next] = static_cast<std::uint32_t>(i);
      half.neighbor[next] = j;
      ++next;
    }
  }
  link_mirrors(0, n);
  std::fill(upper_gap_.begin(), upper_gap_.end(), -std::numeric_limits<float>::infinity());
}

void VerletList::build(const LinkCells& cells, const core::Box& box, const double* x, const double* y,
                       const double* z, const double* radius, std::size_t n, double skin,
                       const std::vector<std::size_t>& order, const std::vector<std::size_t>& start) {
  index_cells(order, start, n);
  VerletRows rows;
  collect_rows(cells, box, x, y, z, radius, skin, order, start, 0, n, rows);
  VerletRows* const one[] = {&rows};
  arrange(one);
  place_rows(rows, 0);
  measure_gaps(box, x, y, z, radius, 0, n);
}

}  // namespace shakebox::neighbor
