// Viscoelastic Hertz normal force, thesis eq. 3.8 (Brilliantov et al., PRE 53, 5382, 1996):
// F_n = rho_el (xi^3/2 + c A sqrt(xi) dxi/dt), rho_el = 2 Y sqrt(R_eff) / (3 (1 - nu^2)).
// c = 1 as eq. 3.8 writes it, c = 3/2 as eq. 4.25 and the original paper. The force is
// never attractive: it is clamped at zero, and a collision ends when it returns to zero.
#pragma once

#include <cmath>

#include "shakebox/contact/contact_geometry.hpp"

namespace shakebox::contact {

struct NormalHertzViscoelastic {
  double elastic_constant = 0.0;    // 2 Y / (3 (1 - nu^2)), so rho_el = this * sqrt(R_eff) [Pa]
  double dissipation = 0.0;         // A [s]
  double dissipation_factor = 1.0;  // c: 1 (eq. 3.8) or 3/2 (eq. 4.25)

  [[nodiscard]] double force(const ContactGeometry& g) const noexcept {
    // rho_el sqrt(xi) (xi + c A dxi/dt) with one square root for both factors.
    const double f = elastic_constant * std::sqrt(g.effective_radius * g.overlap) *
                     (g.overlap + dissipation_factor * dissipation * g.overlap_rate);
    return f > 0.0 ? f : 0.0;
  }
};

}  // namespace shakebox::contact
