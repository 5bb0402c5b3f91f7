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
    double size = l / static_cast<double>(n);
    if (a == 2 && n > kMaxLayers) {
      n = kMaxLayers;
      size = min_cell_size;  // the top cell reaches to infinity by clamping
    }
    counts_[a] = n;
    inv_size_[a] = 1.0 / size;
    dedupe_ = dedupe_ || (box.periodic[a] && n < 3);
  }
}

std::size_t LinkCells::adjacent(std::size_t cell, std::uint32_t (&out)[27]) const noexcept {
  const std::size_t cx = cell % counts_[0];
  const std::size_t cy = cell / counts_[0] % counts_[1];
  if (counts_[2] == 1 && !box_.periodic[2] && !dedupe_) {
    // The usual grid, one layer high: the 3 x 3 cells around, in the order of the general
    // loop below (y outer, x inner).
    const std::size_t nx = counts_[0], ny = counts_[1];
    std::size_t xs[3], count_x = 0, count = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      const long v = static_cast<long>(cx) + dx;
      if (v >= 0 && v < static_cast<long>(nx)) xs[count_x++] = static_cast<std::size_t>(v);
      else if (box_.periodic[0]) xs[count_x++] = static_cast<std::size_t>((v + static_cast<long>(nx)) % static_cast<long>(nx));
    }
    for (int dy = -1; dy <= 1; ++dy) {
      long v = static_cast<long>(cy) + dy;
      if (v < 0 || v >= static_cast<long>(ny)) {
        if (!box_.periodic[1]) continue;
        v = (v + static_cast<long>(ny)) % static_cast<long>(ny);
      }
      for (std::size_t k = 0; k < count_x; ++k) {
        out[count++] = static_cast<std::uint32_t>(static_cast<std::size_t>(v) * nx + xs[k]);
      }
    }
    return count;
  }
  const std::size_t cz = cell / (counts_[0] * counts_[1]);
  const std::size_t c[3] = {cx, cy, cz};
  std::size_t count = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int d[3] = {dx, dy, dz};
        std::size_t o[3] = {};
        bool inside = true;
        for (int a = 0; a < 3 && inside; ++a) {
          long v = static_cast<long>(c[a]) + d[a];
          const long n = static_cast<long>(counts_[a]);
          if (v < 0 || v >= n) {
            if (!box_.periodic[a]) inside = false;
            v = (v + n) % n;
          }
          o[a] = static_cast<std::size_t>(v);
        }
        if (inside) out[count++] = static_cast<std::uint32_t>((o[2] * counts_[1] + o[1]) * counts_[0] + o[0]);
      }
    }
  }
  if (!dedupe_) return count;
  std::sort(out, out + count);
  return static_cast<std::size_t>(std::unique(out, out + count) - out);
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
                    std::vector<std::size_t>& order, std::vector<std::size_t>& start) {
  const std::size_t cells = cell_count();
  start.assign(cells + 1, 0);
  std::vector<std::size_t>& cell = cell_scratch_;
  cell.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(x[i], y[i], z[i]);
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  order.resize(n);
  std::vector<std::size_t>& fill = fill_scratch_;
  fill.assign(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[cell[i]]++] = i;
}

}  // namespace shakebox::neighbor
