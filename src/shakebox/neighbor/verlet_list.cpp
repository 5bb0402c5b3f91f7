#include "shakebox/neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>

namespace shakebox::neighbor {

void VerletList::index_cells(const std::vector<std::size_t>& order, const std::vector<std::size_t>& start,
                             std::size_t n) {
  cell_of_particle_.resize(n);
  for (std::size_t c = 0; c + 1 < start.size(); ++c) {
    for (std::size_t k = start[c]; k < start[c + 1]; ++k) cell_of_particle_[order[k]] = c;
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
  std::size_t count_in_block = 0;  // out.neighbors is grown ahead and only its head used
  std::size_t upper = 0;
  // Minimum images only along periodic axes: the corrections along closed ones were a
  // third of the candidate loop's arithmetic.
  const double lx = box.length[0], ly = box.length[1], lz = box.length[2];
  const double inv_lx = 1.0 / lx, inv_ly = 1.0 / ly, inv_lz = 1.0 / lz;
  // Particles are visited in index order so the list, and every force sum, is the same
  // whatever the binning history.
  std::uint32_t adjacent[27];
  std::size_t count = 0;
  std::size_t last_cell = static_cast<std::size_t>(-1);
  for (std::size_t i = first; i < last; ++i) {
    // Particles sorted by cell come in runs of the same cell: reuse its neighbourhood.
    if (cell_of_particle_[i] != last_cell) {
      last_cell = cell_of_particle_[i];
      count = cells.adjacent(last_cell, adjacent);
    }
    std::size_t candidates = 0;
    for (std::size_t a = 0; a < count; ++a) candidates += start[adjacent[a] + 1] - start[adjacent[a]];
    if (out.neighbors.size() < count_in_block + candidates) out.neighbors.resize(2 * (count_in_block + candidates));
    const double xi = x[i], yi = y[i], zi = z[i], ri = radius[i];
    for (std::size_t a = 0; a < count; ++a) {
      const std::uint32_t c = adjacent[a];
      for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
        const std::size_t j = order[k];
        if (j == i) continue;
        double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
        if constexpr (kPeriodicX) dx -= lx * std::nearbyint(dx * inv_lx);
        if constexpr (kPeriodicY) dy -= ly * std::nearbyint(dy * inv_ly);
        if constexpr (kPeriodicZ) dz -= lz * std::nearbyint(dz * inv_lz);
        // (R_i + R_j) + skin, in this order, is the same for (j, i): the list is symmetric.
        const double range = ri + radius[j] + skin;
        // Branch-free append: about half the candidates are in range, a branch on it
        // would be mispredicted as often.
        out.neighbors[count_in_block] = static_cast<std::uint32_t>(j);
        const std::size_t in_range = dx * dx + dy * dy + dz * dz < range * range ? 1 : 0;
        count_in_block += in_range;
        upper += in_range & (j > i ? 1 : 0);
      }
    }
    out.row_end[i - first] = count_in_block;
  }
  out.upper = upper;
}

void VerletList::resize(std::size_t n, std::size_t entries) {
  offsets_.resize(n + 1);
  offsets_[n] = entries;
  neighbors_.resize(entries);
  owners_.resize(entries);
  mirror_.resize(entries);
  // Each pair has one upper and one lower entry.
  upper_offsets_.resize(n + 1);
  upper_offsets_[n] = entries / 2;
  upper_.resize(entries / 2);
  lower_.resize(entries / 2);
  upper_position_.resize(entries);
}

void VerletList::place_rows(const VerletRows& rows, std::size_t first, std::size_t base,
                            std::size_t upper_base) noexcept {
  const std::size_t used = rows.entries();
  std::copy(rows.neighbors.begin(), rows.neighbors.begin() + static_cast<std::ptrdiff_t>(used),
            neighbors_.begin() + static_cast<std::ptrdiff_t>(base));
  // Only the block's own slots are written (its rows' beginnings, not the end of its last
  // row, which is where the next block begins), so blocks can be placed at the same time.
  std::size_t e = base, u = upper_base, l = base - upper_base;
  for (std::size_t k = 0; k < rows.row_end.size(); ++k) {
    const auto i = static_cast<std::uint32_t>(first + k);
    offsets_[i] = e;
    upper_offsets_[i] = u;
    const std::size_t end = base + rows.row_end[k];
    for (; e < end; ++e) {
      owners_[e] = i;
      const std::uint32_t j = neighbors_[e];
      ListHalf& half = j > i ? upper_ : lower_;
      std::size_t& next = j > i ? u : l;
      if (j > i) upper_position_[e] = static_cast<std::uint32_t>(u);
      half.entry[next] = static_cast<std::uint32_t>(e);
      half.owner[next] = i;
      half.neighbor[next] = j;
      ++next;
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
  // Other rows' upper positions were written when their blocks were placed.
  for (std::size_t u = upper_offsets_[first]; u < upper_offsets_[last]; ++u) {
    upper_.other[u] = mirror_[upper_.entry[u]];
  }
  for (std::size_t l = lower_begin(first); l < lower_begin(last); ++l) {
    lower_.other[l] = upper_position_[mirror_[lower_.entry[l]]];
  }
}

void VerletList::assign(std::vector<std::size_t> offsets, std::vector<std::uint32_t> neighbors) {
  const std::size_t n = offsets.size() - 1;
  VerletRows rows;
  rows.neighbors = std::move(neighbors);
  rows.row_end.assign(offsets.begin() + 1, offsets.end());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t e = offsets[i]; e < offsets[i + 1]; ++e) rows.upper += rows.neighbors[e] > i ? 1 : 0;
  }
  resize(n, rows.entries());
  place_rows(rows, 0, 0, 0);
  link_mirrors(0, n);
}

void VerletList::build(const LinkCells& cells, const core::Box& box, const double* x, const double* y,
                       const double* z, const double* radius, std::size_t n, double skin,
                       const std::vector<std::size_t>& order, const std::vector<std::size_t>& start) {
  index_cells(order, start, n);
  VerletRows rows;
  collect_rows(cells, box, x, y, z, radius, skin, order, start, 0, n, rows);
  resize(n, rows.entries());
  place_rows(rows, 0, 0, 0);
  link_mirrors(0, n);
}

}  // namespace shakebox::neighbor
