// Haff-Werner tangential force, thesis eq. 3.12 (Haff & Werner, Powder Technol. 48, 239,
// 1986): F_t = -min(gamma_t |v_t|, mu F_n) v_t / |v_t|, a viscous shear force capped by
// Coulomb friction (eq. 3.13). gamma_t is a constant [N s/m], deliberately not scaled by
// the particles' masses: that size dependence is part of the thesis' model.
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/contact_parameters.hpp"

namespace shakebox::contact {

struct TangentialHaffWerner {
  static constexpr std::string_view name = "haff-werner";
  static constexpr std::string_view title = "Haff-Werner";
  static constexpr std::array<LawParameter, 2> parameters{{
      {"tangential_damping", "tangential-damping", "gamma_t", "N s/m", Requirement::non_negative,
       [](const Material& m, const LawOptions&) { return m.tangential_damping; }},
      {"friction", "friction", "mu", "", Requirement::non_negative,
       [](const Material& m, const LawOptions&) { return m.friction; }},
  }};

  double damping = 0.0;   // gamma_t [N s/m]
  double friction = 0.0;  // Coulomb coefficient mu

  struct State {};

  template <class Geometry>
  [[nodiscard]] Vec3 force(const Geometry& g, double normal_force, State&) const noexcept {
    const Vec3 vt = tangential_velocity(g);
    const double speed = norm(vt);
    const double cap = friction * normal_force;
    // Written so that speed == 0 needs no division: the viscous branch gives zero force.
    const double coefficient = damping * speed > cap ? cap / speed : damping;
    return vt * (-coefficient);
  }

  [[nodiscard]] static TangentialHaffWerner from(const ContactParameters& p, const LawOptions&) noexcept {
    return {p.tangential_damping, p.friction};
  }
};

}  // namespace shakebox::contact
