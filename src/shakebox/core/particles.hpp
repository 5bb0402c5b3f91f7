// Particle store in structure-of-arrays form: each per-particle quantity is one
// contiguous array, walked in order by the kernels. Spheres (thesis 3.2): position,
// velocity, angular velocity, force, torque, radius, mass, moment of inertia 2/5 m R^2.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shakebox/core/particle_array.hpp"

namespace shakebox::core {

struct Particles {
  ParticleArray<double> x, y, z;     // position [m]
  ParticleArray<double> vx, vy, vz;  // velocity [m/s]
  ParticleArray<double> wx, wy, wz;  // angular velocity [rad/s]
  ParticleArray<double> fx, fy, fz;  // force of the current step [N]
  ParticleArray<double> tx, ty, tz;  // torque of the current step [N m]
  ParticleArray<double> radius;      // [m]
  ParticleArray<double> inv_mass;    // [1/kg]
  ParticleArray<double> inv_inertia; // [1/(kg m^2)]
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
