// Binning-free one-dimensional density profile (thesis appendix A): each particle
// contributes +1 at x - R and -1 at x + R; the running sum is a step function that is
// exact at its step points. The covered-width profile weights each particle by its
// chord 2 sqrt(R^2 - (x - x_i)^2) / ly instead: the fraction of the tray width covered.
#pragma once

#include <span>
#include <vector>

namespace shakebox::analysis {

// Piecewise-constant profile on [0, length): values[k] holds on [edges[k], edges[k+1]).
struct StepProfile {
  double length = 0.0;          // [m]
  std::vector<double> edges;    // ascending, edges.front() == 0, edges.back() == length
  std::vector<double> values;   // edges.size() - 1 entries
  [[nodiscard]] double at(double x) const;
  // Mean value over each cell of a uniform grid of n cells (exact cell averages).
  [[nodiscard]] std::vector<double> cell_average(std::size_t n) const;
};

// Particle count at each x. periodic: extents crossing 0 or length wrap around.
[[nodiscard]] StepProfile count_profile(std::span<const double> x, std::span<const double> radius,
                                        double length, bool periodic);

// Covered fraction of the width ly at each x, sampled at n uniform cell centres.
[[nodiscard]] std::vector<double> covered_fraction(std::span<const double> x,
                                                   std::span<const double> radius, double length,
                                                   double width, bool periodic, std::size_t n);

}  // namespace shakebox::analysis
