// Top-down and side views of a snapshot (thesis figs. 3.22-3.23): every sphere drawn as a
// disc of its true radius in data units, with equal scale on both axes, coloured by a
// per-particle value (height, speed). Long trays are cut into panels stacked vertically.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace shakebox::analysis {

struct ParticleView {
  std::string title, xlabel, ylabel, colorbar_label;
  std::vector<double> u, v, radius;  // [m] horizontal and vertical position, radius
  std::vector<double> colour;        // colour-bar quantity, one per particle
  std::vector<std::pair<double, double>> panels;  // [m] horizontal ranges, top to bottom
  double v_min = 0.0, v_max = 0.0;   // [m] vertical range of every panel
  double colour_min = 0.0, colour_max = 0.0;  // colour-bar range; equal: the data's range
  int width_px = 1600;
};

// Drawn by gnuplot ('with circles'); throws std::runtime_error if gnuplot is missing or fails.
void plot_particles(const ParticleView& view, const std::filesystem::path& png);

}  // namespace shakebox::analysis
