// The figures of one analysis, queued and then drawn by several gnuplot processes at
// once: a figure's time is mostly gnuplot's start-up, so drawing them side by side keeps
// `shakebox analyze` of a 64-period run to seconds (the budget, thesis 3.5.4).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "shakebox/analysis/particle_view.hpp"
#include "shakebox/io/figure.hpp"

namespace shakebox::analysis {

class FigureQueue {
 public:
  void lines(std::string name, io::LinePlot plot);
  void map(std::string name, io::HeatMap map);
  void view(std::string name, ParticleView view);

  // Draws every figure into out_dir; returns the names drawn, in the order queued, and
  // appends "figure NAME not drawn: why" to warnings for the others.
  std::vector<std::string> run(const std::filesystem::path& out_dir, std::vector<std::string>& warnings);

 private:
  struct Task {
    std::string name;
    std::function<void(const std::filesystem::path&)> plot;
  };
  std::vector<Task> tasks_;
};

}  // namespace shakebox::analysis
