// Statistics of the mean-square displacement series D(t): the least-squares fit of a
// constant D = a over a time window (thesis table 3.5, a1 and a2) and the autocorrelation
// C(t') = sum_t D(t) D(t + t') of eq. 3.32, raw as in the thesis and, because the raw sum
// is dominated by the mean and the shrinking overlap, also mean-removed and normalised.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace shakebox::analysis {

struct PlateauFit {
  double t_begin = 0.0, t_end = 0.0;  // [s] the window asked for
  double value = 0.0;                 // a, the best constant: the mean of D in the window [m^2]
  double error = 0.0;                 // standard error of that mean, sigma / sqrt(n) [m^2]
  double deviation = 0.0;             // sigma, the spread of D around a [m^2]
  std::size_t samples = 0;
};

// Samples with t_begin <= t <= t_end take part; none if the window holds no sample.
[[nodiscard]] std::optional<PlateauFit> fit_plateau(std::span<const double> time, std::span<const double> d,
                                                    double t_begin, double t_end);

// C[k] = sum_{j=0}^{n-1-k} d[j] d[j+k], k = 0 .. n-1 (eq. 3.32).
[[nodiscard]] std::vector<double> autocorrelation(std::span<const double> d);

// c[k] = sum (d[j] - m)(d[j+k] - m) / sum (d[j] - m)^2, so c[0] = 1 (biased estimator).
[[nodiscard]] std::vector<double> autocorrelation_normalised(std::span<const double> d);

}  // namespace shakebox::analysis
