// Time integration schemes (thesis 3.5.1).
// VelocityVerlet: v += dt/2 a; x += dt v; forces; v += dt/2 a, for translation and
//   rotation; the force laws see the half-step velocities (as LAMMPS does).
// Thesis: position Verlet for translation (eq. 3.26), which moves particles exactly as
//   leapfrog with v_{n+1/2} = (x_{n+1} - x_n)/dt; the laws see the velocity of eq. 3.27,
//   (x_{n+1} - x_{n-1})/(2 dt) + dt a_n = v_{n+1/2} + dt/2 a_n; rotation by explicit Euler
//   (eq. 3.22/3.23), w_{n+1} = w_n + dt alpha_n. Started as eq. 3.26's backward Euler step.
#pragma once

#include <string>

namespace shakebox::integrate {

enum class Scheme { VelocityVerlet, Thesis };

[[nodiscard]] inline std::string to_string(Scheme s) {
  return s == Scheme::Thesis ? "thesis" : "velocity-verlet";
}

}  // namespace shakebox::integrate
