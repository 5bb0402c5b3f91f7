// Reading a space-time map back (thesis figs. 3.27, 3.43, 3.45): the HDF5 file that
// `shakebox analyze` writes (density_map.h5) and the sweep's small maps, laid out by
// map_file.hpp as /time [s], /x [m] and float32 datasets of shape (time, x).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace shakebox::analysis {

struct SpaceTimeMap {
  std::vector<double> time, x;  // [s], [m] cell centres
  std::vector<float> value;     // row-major (time, x); NaN where no snapshot was
  [[nodiscard]] std::size_t rows() const noexcept { return time.size(); }
  [[nodiscard]] std::size_t cells() const noexcept { return x.size(); }
  [[nodiscard]] float at(std::size_t row, std::size_t cell) const noexcept { return value[row * x.size() + cell]; }
};

// Throws std::runtime_error naming the file and dataset when it cannot be read.
[[nodiscard]] SpaceTimeMap read_space_time_map(const std::filesystem::path& file,
                                               const std::string& dataset = "density_fraction");

}  // namespace shakebox::analysis
