#include "shakebox/analysis/tracer.hpp"

#include "shakebox/io/csv.hpp"

namespace shakebox::analysis {

void write_tracer_csv(const std::filesystem::path& file, const std::vector<TracerPoint>& path) {
  std::vector<std::vector<double>> c(8);
  for (const TracerPoint& p : path) {
    const double values[8] = {p.time, p.x, p.x_unwrapped, p.y, p.z, p.vx, p.vy, p.vz};
    for (std::size_t k = 0; k < 8; ++k) c[k].push_back(values[k]);
  }
  io::write_csv_columns(file, {"time_s", "x_m", "x_unwrapped_m", "y_m", "z_m", "vx_m_per_s", "vy_m_per_s", "vz_m_per_s"},
                        c);
}

}  // namespace shakebox::analysis
