// The simulation box [0, lx] x [0, ly] x [0, lz] (metres) and its periodic axes
// (thesis 3.2.4: periodic along x, optionally y; the floor and, without periodic y,
// the side walls close the others).
#pragma once

#include <array>
#include <cmath>

namespace shakebox::core {

struct Box {
  std::array<double, 3> length{0.4, 0.02, 0.1};  // [m]
  std::array<bool, 3> periodic{true, false, false};

  // Minimum-image separation along one axis; exact for |d| < 1.5 L.
  [[nodiscard]] double minimum_image(double d, int axis) const noexcept {
    if (!periodic[axis]) return d;
    const double l = length[axis];
    return d - l * std::nearbyint(d / l);
  }
  // Wraps a coordinate into [0, L) along a periodic axis.
  [[nodiscard]] double wrap(double c, int axis) const noexcept {
    if (!periodic[axis]) return c;
    const double l = length[axis];
    c -= l * std::floor(c / l);
    return c >= l ? c - l : c;
  }
};

}  // namespace shakebox::core
