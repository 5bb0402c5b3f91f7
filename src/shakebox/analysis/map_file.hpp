// Space-time maps (thesis figs. 3.27-3.37: x along the tray, one row per snapshot) stored
// as HDF5, where a long run's map is too large for CSV: /time [s], /x [m] cell centres,
// and one float32 dataset (time, x) per map, each with "unit" and "description" attributes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shakebox::analysis {

struct MapDataset {
  std::string name, unit, description;
  const std::vector<float>* values = nullptr;  // row-major, time.size() * x.size(), NaN = no snapshot
};

// Written atomically; throws std::runtime_error naming the file on failure.
void write_space_time_maps(const std::filesystem::path& file, const std::vector<double>& time,
                           const std::vector<double>& x, const std::vector<MapDataset>& maps);

}  // namespace shakebox::analysis
