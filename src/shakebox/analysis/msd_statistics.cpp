// Plateau fits D = a (thesis table 3.5) and the autocorrelation of D (eq. 3.32).
#include "shakebox/analysis/msd_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace shakebox::analysis {

std::optional<PlateauFit> fit_plateau(std::span<const double> time, std::span<const double> d, double t_begin,
                                      double t_end) {
  // Minimising sum (D_j - a)^2 gives a = mean(D_j); its uncertainty is the standard error.
  PlateauFit fit;
  fit.t_begin = t_begin;
  fit.t_end = t_end;
  double sum = 0.0;
  const std::size_t n = std::min(time.size(), d.size());
  for (std::size_t j = 0; j < n; ++j) {
    if (time[j] < t_begin || time[j] > t_end || !std::isfinite(d[j])) continue;
    sum += d[j];
    ++fit.samples;
  }
  if (fit.samples == 0) return std::nullopt;
  fit.value = sum / static_cast<double>(fit.samples);
  double squares = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    if (time[j] < t_begin || time[j] > t_end || !std::isfinite(d[j])) continue;
    squares += (d[j] - fit.value) * (d[j] - fit.value);
  }
  if (fit.samples > 1) {
    fit.deviation = std::sqrt(squares / static_cast<double>(fit.samples - 1));
    fit.error = fit.deviation / std::sqrt(static_cast<double>(fit.samples));
  }
  return fit;
}

std::vector<double> autocorrelation(std::span<const double> d) {
  const std::size_t n = d.size();
  std::vector<double> c(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j + k < n; ++j) c[k] += d[j] * d[j + k];
  }
  return c;
}

std::vector<double> autocorrelation_normalised(std::span<const double> d) {
  const std::size_t n = d.size();
  if (n == 0) return {};
  double mean = 0.0;
  for (double v : d) mean += v;
  mean /= static_cast<double>(n);
  std::vector<double> centred(n);
  for (std::size_t j = 0; j < n; ++j) centred[j] = d[j] - mean;
  std::vector<double> c = autocorrelation(centred);
  const double c0 = c[0];
  for (double& v : c) v = c0 > 0.0 ? v / c0 : 0.0;
  if (c0 <= 0.0) c[0] = 1.0;  // a constant series correlates perfectly with itself only at lag 0
  return c;
}

}  // namespace shakebox::analysis
