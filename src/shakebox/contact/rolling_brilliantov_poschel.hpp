// Rolling friction torque, thesis eq. 3.15 (Brilliantov & Poeschel, Europhys. Lett. 42,
// 511, 1998): M_i = -mu_r v_omega F_n e_omega_i, with v_omega = |w_i x R_i - w_j x R_j| the
// relative surface speed due to rotation and e_omega_i = w_i / |w_i|. mu_r is in seconds;
// the torque grows with the rolling speed, so its deceleration of a sphere scales as 1/R.
#pragma once

#include <cmath>

#include "shakebox/contact/contact_geometry.hpp"

namespace shakebox::contact {

struct RollingBrilliantovPoschel {
  double coefficient = 0.0;  // mu_r [s]

  [[nodiscard]] Vec3 torque(const ContactGeometry& g, double normal_force) const noexcept {
    const double rolling_speed = norm(cross(g.spin_i * g.radius_i + g.spin_j * g.radius_j, g.normal));
    const double spin = norm(g.spin_i);
    const double s = spin > 0.0 ? coefficient * rolling_speed * normal_force / spin : 0.0;
    return g.spin_i * (-s);
  }
};

struct RollingNone {
  [[nodiscard]] Vec3 torque(const ContactGeometry&, double) const noexcept { return {}; }
};

}  // namespace shakebox::contact
