#include "shakebox/neighbor/verlet_list.hpp"

namespace shakebox::neighbor {

void VerletList::build(const LinkCells& cells, const core::Box& box, const double* x,
                       const double* y, const double* z, const double* radius, std::size_t n,
                       double skin, const std::vector<std::size_t>& order,
                       const std::vector<std::size_t>& start) {
  offsets_.assign(n + 1, 0);
  neighbors_.clear();
  owners_.clear();
  // Particles are visited in index order so the list, and every force sum, is the same
  // whatever the binning history.
  cell_of_particle_.resize(n);
  for (std::size_t c = 0; c + 1 < start.size(); ++c) {
    for (std::size_t k = start[c]; k < start[c + 1]; ++k) cell_of_particle_[order[k]] = c;
  }
  std::uint32_t adjacent[27];
  std::size_t count = 0;
  std::size_t last_cell = static_cast<std::size_t>(-1);
  for (std::size_t i = 0; i < n; ++i) {
    // Particles sorted by cell come in runs of the same cell: reuse its neighbourhood.
    if (cell_of_particle_[i] != last_cell) {
      last_cell = cell_of_particle_[i];
      count = cells.adjacent(last_cell, adjacent);
    }
    for (std::size_t a = 0; a < count; ++a) {
      const std::uint32_t c = adjacent[a];
      for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
        const std::size_t j = order[k];
        if (j == i) continue;
        const double dx = box.minimum_image(x[i] - x[j], 0);
        const double dy = box.minimum_image(y[i] - y[j], 1);
        const double dz = box.minimum_image(z[i] - z[j], 2);
        const double range = radius[i] + radius[j] + skin;
        if (dx * dx + dy * dy + dz * dz < range * range) {
          neighbors_.push_back(static_cast<std::uint32_t>(j));
          owners_.push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
    offsets_[i + 1] = neighbors_.size();
  }
}

}  // namespace shakebox::neighbor
