// Linear spring-dashpot normal force, thesis eq. 4.21: F_n = k xi + gamma dxi/dt,
// clamped at zero so that it is never attractive (Schwager & Poeschel, Granular Matter 9,
// 465, 2007: the collision ends when the force, not the overlap, vanishes).
#pragma once

#include "shakebox/contact/contact_geometry.hpp"

namespace shakebox::contact {

struct NormalLinearDashpot {
  double stiffness = 0.0;  // k [N/m]
  double damping = 0.0;    // gamma [kg/s]

  [[nodiscard]] double force(const ContactGeometry& g) const noexcept {
    const double f = stiffness * g.overlap + damping * g.overlap_rate;
    return f > 0.0 ? f : 0.0;
  }
};

}  // namespace shakebox::contact
