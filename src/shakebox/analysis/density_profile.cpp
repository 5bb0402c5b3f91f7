// Binning-free density profile (thesis appendix A): a sweep over the +1/-1 events at the
// particle extents [x - R, x + R], periodic wrap included; and the covered-width profile,
// the chord 2 sqrt(R^2 - (x - x_i)^2) of each disc divided by the tray width ly.
#include "shakebox/analysis/density_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace shakebox::analysis {

double StepProfile::at(double x) const {
  if (values.empty() || x < 0.0 || x > length) return 0.0;
  // upper_bound finds the first edge beyond x; the cell holding x starts one before it.
  const auto it = std::upper_bound(edges.begin(), edges.end(), x);
  const auto k = static_cast<std::size_t>(std::distance(edges.begin(), it));
  return values[std::min(k == 0 ? 0 : k - 1, values.size() - 1)];
}

std::vector<double> StepProfile::cell_average(std::size_t n) const {
  std::vector<double> out(n, 0.0);
  if (n == 0 || values.empty() || length <= 0.0) return out;
  const double h = length / static_cast<double>(n);
  // Integrate each constant piece into the cells it overlaps; pieces and cells are both
  // ascending, so one merged walk is exact and O(pieces + cells).
  std::size_t cell = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double a = edges[k], b = edges[k + 1];
    if (b <= a || values[k] == 0.0) continue;
    cell = std::min(static_cast<std::size_t>(a / h), n - 1);
    while (cell < n) {
      const double lo = std::max(a, static_cast<double>(cell) * h);
      const double hi = std::min(b, static_cast<double>(cell + 1) * h);
      if (hi > lo) out[cell] += values[k] * (hi - lo);
      if (static_cast<double>(cell + 1) * h >= b) break;
      ++cell;
    }
  }
  for (double& v : out) v /= h;
  return out;
}

StepProfile count_profile(std::span<const double> x, std::span<const double> radius, double length,
                          bool periodic) {
  if (x.size() != radius.size()) throw std::invalid_argument("count_profile: x and radius differ in length");
  if (!(length > 0.0)) throw std::invalid_argument("count_profile: length must be positive");
  // (position [m], +1 at a particle's start, -1 at its end)
  std::vector<std::pair<double, int>> events;
  events.reserve(4 * x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = radius[i];
    if (!(r > 0.0)) continue;
    if (periodic) {
      // A sphere wider than the box would cover it more than once; it cannot occur in a
      // tray, so the extent is capped at the whole box rather than counted twice.
      const double extent = std::min(2.0 * r, length);
      double lo = std::fmod(x[i] - r, length);
      if (lo < 0.0) lo += length;
      if (lo >= length) lo -= length;
      const double hi = lo + extent;
      events.emplace_back(lo, +1);
      if (hi <= length) {
        events.emplace_back(hi, -1);
      } else {  // the extent crosses the periodic edge: the rest starts again at 0
        events.emplace_back(length, -1);
        events.emplace_back(0.0, +1);
        events.emplace_back(hi - length, -1);
      }
    } else {
      const double lo = std::max(0.0, x[i] - r), hi = std::min(length, x[i] + r);
      if (hi <= lo) continue;
      events.emplace_back(lo, +1);
      events.emplace_back(hi, -1);
    }
  }
  std::sort(events.begin(), events.end());

  StepProfile p;
  p.length = length;
  p.edges.push_back(0.0);
  double sum = 0.0;
  std::size_t i = 0;
  while (i < events.size() && events[i].first <= 0.0) sum += events[i++].second;
  while (i < events.size() && events[i].first < length) {
    const double at = events[i].first;
    double next = sum;
    while (i < events.size() && events[i].first == at) next += events[i++].second;
    if (next == sum) continue;  // a start and an end at the same point: no step here
    p.values.push_back(sum);
    p.edges.push_back(at);
    sum = next;
  }
  p.values.push_back(sum);
  p.edges.push_back(length);
  return p;
}

std::vector<double> covered_fraction(std::span<const double> x, std::span<const double> radius,
                                     double length, double width, bool periodic, std::size_t n) {
  if (x.size() != radius.size()) throw std::invalid_argument("covered_fraction: x and radius differ in length");
  if (!(length > 0.0) || !(width > 0.0)) throw std::invalid_argument("covered_fraction: length and width must be positive");
  std::vector<double> out(n, 0.0);
  if (n == 0) return out;
  const double h = length / static_cast<double>(n);
  const auto cells = static_cast<long long>(n);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = radius[i];
    if (!(r > 0.0)) continue;
    // Cell centres c_j = (j + 1/2) h strictly inside the disc's extent, in unwrapped j.
    const auto first = static_cast<long long>(std::ceil((x[i] - r) / h - 0.5));
    const auto last = static_cast<long long>(std::floor((x[i] + r) / h - 0.5));
    for (long long j = first; j <= last; ++j) {
      long long k = j;
      if (periodic) {
        k %= cells;
        if (k < 0) k += cells;
      } else if (k < 0 || k >= cells) {
        continue;
      }
      const double d = (static_cast<double>(j) + 0.5) * h - x[i];
      const double chord2 = r * r - d * d;
      if (chord2 > 0.0) out[static_cast<std::size_t>(k)] += 2.0 * std::sqrt(chord2) / width;
    }
  }
  return out;
}

}  // namespace shakebox::analysis
