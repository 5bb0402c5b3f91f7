// Hertz-Mindlin tangential spring with history: Mindlin & Deresiewicz' no-slip stiffness
// (J. Appl. Mech. 20, 327, 1953) k_t = 8 G* a, a = sqrt(R_eff xi) the Hertz contact
// radius, 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j (contact::mixed_shear_modulus), on the
// spring-slider of Cundall-Strack: F_t = -k_t(xi) zeta - gamma_t v_t, capped at mu F_n with
// the spring shortened to the cap, zeta kept in the tangent plane. This is the form of
// LAMMPS' `pair_style granular ... tangential mindlin NULL` (docs.lammps.org/pair_granular:
// the stored displacement times k_t a, the stiffness following the current contact radius,
// no rescaling of the history on unloading, which is `mindlin_rescale`), of LIGGGHTS'
// `model hertz tangential history` (k_t = 8 G* sqrt(R* delta_n)) and of YADE's
// Law2_ScGeom_MindlinPhys_Mindlin (ks = 8 G* a). Their viscous parts scale with the normal
// damping or the restitution; here gamma_t is the material's constant `tangential_damping`.
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/contact_parameters.hpp"
#include "shakebox/contact/tangential_cundall_strack.hpp"

namespace shakebox::contact {

struct TangentialMindlin {
  static constexpr std::string_view name = "mindlin";
  static constexpr std::string_view title = "Hertz-Mindlin";
  static constexpr std::array<LawParameter, 4> parameters{{
      {"youngs_modulus", "youngs-modulus", "Y", "Pa", Requirement::positive,
       [](const Material& m, const LawOptions&) { return m.youngs_modulus; }},
      {"poisson_ratio", "poisson-ratio", "nu", "", Requirement::poisson_ratio,
       [](const Material& m, const LawOptions&) { return m.poisson_ratio; }},
      {"friction", "friction", "mu", "", Requirement::non_negative,
       [](const Material& m, const LawOptions&) { return m.friction; }},
      {"tangential_damping", "tangential-damping", "gamma_t", "N s/m", Requirement::non_negative,
       [](const Material& m, const LawOptions&) { return m.tangential_damping; }},
  }};

  double shear_modulus = 0.0;  // G* [Pa]
  double friction = 0.0;       // Coulomb coefficient mu
  double damping = 0.0;        // gamma_t [N s/m], optional viscous part

  // The spring is Cundall-Strack's: the engine and the checkpoint keep it as theirs.
  using State = TangentialCundallStrack::State;

  // k_t = 8 G* sqrt(R_eff xi) [N/m], zero out of contact.
  template <class Geometry>
  [[nodiscard]] double stiffness(const Geometry& g) const noexcept {
    return g.overlap > 0.0 ? 8.0 * shear_modulus * std::sqrt(g.effective_radius * g.overlap) : 0.0;
  }

  template <class Geometry>
  [[nodiscard]] Vec3 force(const Geometry& g, double normal_force, State& s) const noexcept {
    return spring_slider_force(g, stiffness(g), damping, friction * normal_force, s.displacement);
  }

  [[nodiscard]] static TangentialMindlin from(const ContactParameters& p, const LawOptions&) noexcept {
    return {p.shear_modulus, p.friction, p.tangential_damping};
  }
};

}  // namespace shakebox::contact
