// Smooth plane wall (thesis 3.2.4): an origin, a unit normal pointing into the box and a
// prescribed motion; a sphere touches it when its centre is closer than R (eq. 3.17).
// It acts with the same contact law as a particle pair, with R_eff = R and m_eff = m.
#pragma once

#include <cstdint>
#include <string>

#include "shakebox/boundary/motion.hpp"

namespace shakebox::boundary {

struct Plane {
  std::string name;   // "floor", "wall_y0", ... for logs and errors
  Vec3 origin;        // a point of the plane at t = 0 [m]
  Vec3 normal;        // unit, pointing into the box
  Motion motion;
  std::int32_t material = 0;  // index into the wall materials
  // Nearly every particle touches it at every step (the floor under a monolayer): its
  // contacts are evaluated without a branch, in a loop the compiler vectorises.
  bool mostly_in_contact = false;

  [[nodiscard]] Vec3 origin_at(double t) const noexcept {
    return origin + motion.direction * motion.displacement(t);
  }
  [[nodiscard]] Vec3 velocity_at(double t) const noexcept {
    return motion.direction * motion.velocity(t);
  }
};

}  // namespace shakebox::boundary
