// Drawing queued figures with a few gnuplot processes side by side.
#include "shakebox/analysis/figure_queue.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <utility>

namespace shakebox::analysis {

void FigureQueue::lines(std::string name, io::LinePlot plot) {
  tasks_.push_back({std::move(name), [p = std::move(plot)](const std::filesystem::path& png) { io::plot_lines(p, png); }});
}

void FigureQueue::map(std::string name, io::HeatMap map) {
  tasks_.push_back({std::move(name), [m = std::move(map)](const std::filesystem::path& png) { io::plot_heatmap(m, png); }});
}

void FigureQueue::view(std::string name, ParticleView view) {
  tasks_.push_back({std::move(name), [v = std::move(view)](const std::filesystem::path& png) { plot_particles(v, png); }});
}

std::vector<std::string> FigureQueue::run(const std::filesystem::path& out_dir, std::vector<std::string>& warnings) {
  std::vector<std::string> errors(tasks_.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < tasks_.size(); i = next++) {
      try {
        tasks_[i].plot(out_dir / tasks_[i].name);
      } catch (const std::exception& e) {
        errors[i] = e.what();
        if (errors[i].empty()) errors[i] = "unknown error";
      }
    }
  };
  // Each task is a separate process, so a few threads suffice and share no state.
  const unsigned workers = std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  std::vector<std::string> drawn;
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    if (errors[i].empty()) {
      drawn.push_back(tasks_[i].name);
    } else {
      warnings.push_back("figure " + tasks_[i].name + " not drawn: " + errors[i]);
    }
  }
  return drawn;
}

}  // namespace shakebox::analysis
