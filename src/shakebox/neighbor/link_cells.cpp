#include "shakebox/neighbor/link_cells.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shakebox::neighbor {

LinkCells::LinkCells(const core::Box& box, double min_cell_size) : box_(box) {
  if (!(min_cell_size > 0.0)) throw std::invalid_argument("link cells: cell size must be positive");
  for (int a = 0; a < 3; ++a) {
    const double l = box.length[a];
    std::size_t n = static_cast<std::size_t>(std::floor(l / min_cell_size));
    n = std::max<std::size_t>(n, 1);
    // Cap the grid: a very tall open box needs no fine cells far above the floor.
    n = std::min<std::size_t>(n, 4096);
    counts_[a] = n;
    inv_size_[a] = static_cast<double>(n) / l;
  }
  const std::size_t total = cell_count();
  adjacent_.resize(total);
  for (std::size_t cz = 0; cz < counts_[2]; ++cz) {
    for (std::size_t cy = 0; cy < counts_[1]; ++cy) {
      for (std::size_t cx = 0; cx < counts_[0]; ++cx) {
        auto& adj = adjacent_[(cz * counts_[1] + cy) * counts_[0] + cx];
        const std::array<std::size_t, 3> c{cx, cy, cz};
        for (int dz = -1; dz <= 1; ++dz) {
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const std::array<int, 3> d{dx, dy, dz};
              std::array<std::size_t, 3> o{};
              bool inside = true;
              for (int a = 0; a < 3; ++a) {
                long v = static_cast<long>(c[a]) + d[a];
                const long n = static_cast<long>(counts_[a]);
                if (v < 0 || v >= n) {
                  if (!box.periodic[a]) { inside = false; break; }
                  v = (v + n) % n;
                }
                o[a] = static_cast<std::size_t>(v);
              }
              if (!inside) continue;
              adj.push_back(static_cast<std::uint32_t>((o[2] * counts_[1] + o[1]) * counts_[0] + o[0]));
            }
          }
        }
        // With fewer than three cells along a periodic axis a neighbour cell recurs.
        std::sort(adj.begin(), adj.end());
        adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
      }
    }
  }
}

std::size_t LinkCells::axis_index(double c, int axis) const noexcept {
  if (box_.periodic[axis]) c = box_.wrap(c, axis);
  const double f = c * inv_size_[axis];
  const long n = static_cast<long>(counts_[axis]);
  long i = f > 0.0 ? static_cast<long>(f) : 0;  // NaN and negatives land in cell 0
  return static_cast<std::size_t>(std::min(i, n - 1));
}

std::size_t LinkCells::cell_of(double x, double y, double z) const noexcept {
  return (axis_index(z, 2) * counts_[1] + axis_index(y, 1)) * counts_[0] + axis_index(x, 0);
}

void LinkCells::bin(const double* x, const double* y, const double* z, std::size_t n,
                    std::vector<std::size_t>& order, std::vector<std::size_t>& start) const {
  const std::size_t cells = cell_count();
  start.assign(cells + 1, 0);
  std::vector<std::size_t> cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(x[i], y[i], z[i]);
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  order.resize(n);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[cell[i]]++] = i;
}

}  // namespace shakebox::neighbor
