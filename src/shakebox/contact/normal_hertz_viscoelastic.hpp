// Viscoelastic Hertz normal force, thesis eq. 3.8 (Brilliantov et al., PRE 53, 5382, 1996):
// F_n = rho_el (xi^3/2 + c A sqrt(xi) dxi/dt), rho_el = 2 Y sqrt(R_eff) / (3 (1 - nu^2)).
// c = 1 as eq. 3.8 writes it, c = 3/2 as eq. 4.25 and the original paper. The force is
// never attractive: it is clamped at zero, and a collision ends when it returns to zero.
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include "shakebox/contact/collision_duration.hpp"
#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/contact_parameters.hpp"

namespace shakebox::contact {

struct NormalHertzViscoelastic {
  static constexpr std::string_view name = "viscoelastic";
  static constexpr std::string_view title = "viscoelastic";
  static constexpr std::array<LawParameter, 4> parameters{{
      {"youngs_modulus", "youngs-modulus", "Y", "Pa", Requirement::positive,
       [](const Material& m, const LawOptions&) { return m.youngs_modulus; }},
      {"poisson_ratio", "poisson-ratio", "nu", "", Requirement::poisson_ratio,
       [](const Material& m, const LawOptions&) { return m.poisson_ratio; }},
      {"dissipation", "dissipation", "A", "s", Requirement::non_negative,
       [](const Material& m, const LawOptions&) { return m.dissipation; }},
      {"dissipation_factor", "dissipation-factor", "c", "", Requirement::positive,
       [](const Material&, const LawOptions& o) { return o.dissipation_factor; }},
  }};

  double elastic_constant = 0.0;    // 2 Y / (3 (1 - nu^2)), so rho_el = this * sqrt(R_eff) [Pa]
  double dissipation = 0.0;         // A [s]
  double dissipation_factor = 1.0;  // c: 1 (eq. 3.8) or 3/2 (eq. 4.25)

  template <class Geometry>
  [[nodiscard]] double force(const Geometry& g) const noexcept {
    // rho_el sqrt(xi) (xi + c A dxi/dt) with one square root for both factors.
    const double f = elastic_constant * std::sqrt(g.effective_radius * g.overlap) *
                     (g.overlap + dissipation_factor * dissipation * g.overlap_rate);
    return f > 0.0 ? f : 0.0;
  }

  [[nodiscard]] static NormalHertzViscoelastic from(const ContactParameters& p, const LawOptions& o) noexcept {
    return {p.elastic_constant, p.dissipation, o.dissipation_factor};
  }
  // Overlap under a steady load [N] (a sphere resting under its weight): rho_el xi^3/2 = F.
  [[nodiscard]] double static_overlap(double load, double effective_radius) const noexcept {
    return std::pow(load / (elastic_constant * std::sqrt(effective_radius)), 2.0 / 3.0);
  }
  // Eq. 3.19: the duration of the elastic collision at normal impact speed v [s].
  [[nodiscard]] double elastic_contact_duration(double effective_mass, double effective_radius,
                                                double speed) const noexcept {
    return hertz_contact_duration(elastic_constant * std::sqrt(effective_radius), effective_mass, speed);
  }
};

}  // namespace shakebox::contact
