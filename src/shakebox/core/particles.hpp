// Particle store in structure-of-arrays form: each per-particle quantity is one
// contiguous array, walked in order by the kernels. Spheres (thesis 3.2): position,
// velocity, angular velocity, force, torque, radius, mass, moment of inertia 2/5 m R^2.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace shakebox::core {

struct Particles {
  std::vector<double> x, y, z;     // position [m]
  std::vector<double> vx, vy, vz;  // velocity [m/s]
  std::vector<double> wx, wy, wz;  // angular velocity [rad/s]
  std::vector<double> fx, fy, fz;  // force of the current step [N]
  std::vector<double> tx, ty, tz;  // torque of the current step [N m]
  std::vector<double> radius;      // [m]
  std::vector<double> inv_mass;    // [1/kg]
  std::vector<double> inv_inertia; // [1/(kg m^2)]
  std::vector<std::int64_t> id;    // stable identity; storage order changes on spatial sorts
  std::vector<std::int32_t> material;

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
  void resize(std::size_t n);
  // Adds a sphere of uniform density [kg/m^3] at rest; returns its storage index.
  std::size_t add_sphere(double px, double py, double pz, double r, double density, std::int32_t mat = 0);
  // Reorders all arrays so that new index k holds old index order[k].
  void permute(std::span<const std::size_t> order);
  [[nodiscard]] double mass(std::size_t i) const noexcept { return 1.0 / inv_mass[i]; }
};

}  // namespace shakebox::core
