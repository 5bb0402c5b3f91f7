// Cundall-Strack tangential spring with history, thesis eq. 4.32-4.34 (Cundall & Strack,
// Geotechnique 29, 47, 1979): the spring stretches by the integrated tangential surface
// displacement zeta, F_t = -k_t zeta - gamma_t v_t, capped at mu F_n. In 3D the spring is
// kept in the tangent plane as the normal turns (length preserved), and on sliding it is
// shortened to the Coulomb limit so that it does not store more than friction allows.
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/contact_parameters.hpp"

namespace shakebox::contact {

// The spring-slider of every spring law (Cundall-Strack, Hertz-Mindlin), given the
// stiffness k_t [N/m] at this step, gamma_t [N s/m] and the Coulomb cap mu F_n [N]:
// zeta turned into the current tangent plane (length kept), zeta += v_t dt,
// F_t = -k_t zeta - gamma_t v_t, and beyond the cap F_t scaled to it with zeta shortened
// so that the spring holds no more than friction allows.
// Geometry: ContactGeometry, or FloorGeometry for the floor's dense loop.
template <class Geometry>
[[nodiscard, gnu::always_inline]] inline Vec3 spring_slider_force(const Geometry& g, double stiffness, double damping,
                                              double cap, Vec3& displacement) noexcept {
  const Vec3 vt = tangential_velocity(g);
  Vec3 zeta = displacement;
  const double length = norm(zeta);
  if (length > 0.0) {
    zeta = zeta - g.normal * dot(zeta, g.normal);
    const double projected = norm(zeta);
    zeta = projected > 0.0 ? zeta * (length / projected) : Vec3{};
  }
  zeta += vt * g.timestep;
  Vec3 f = zeta * (-stiffness) - vt * damping;
  const double magnitude = norm(f);
  if (magnitude > cap) {
    f = magnitude > 0.0 ? f * (cap / magnitude) : Vec3{};
    zeta = stiffness > 0.0 ? (f + vt * damping) * (-1.0 / stiffness) : Vec3{};
  }
  displacement = zeta;
  return f;
}

struct TangentialCundallStrack {
  static constexpr std::string_view name = "cundall-strack";
  static constexpr std::string_view title = "Cundall-Strack";
  static constexpr std::array<LawParameter, 2> parameters{{
      {"tangential_stiffness", "tangential-stiffness", "k_t", "N/m", Requirement::positive,
       [](const Material& m, const LawOptions&) { return m.tangential_stiffness; }},
      {"friction", "friction", "mu", "", Requirement::non_negative,
       [](const Material& m, const LawOptions&) { return m.friction; }},
  }};

  double stiffness = 0.0;  // k_t [N/m]
  double friction = 0.0;   // Coulomb coefficient mu
  double damping = 0.0;    // gamma_t [N s/m], optional viscous part

  struct State {
    Vec3 displacement;  // zeta [m]
  };

  template <class Geometry>
  [[nodiscard]] Vec3 force(const Geometry& g, double normal_force, State& s) const noexcept {
    return spring_slider_force(g, stiffness, damping, friction * normal_force, s.displacement);
  }

  // The optional viscous part is not configurable: gamma_t belongs to Haff-Werner.
  [[nodiscard]] static TangentialCundallStrack from(const ContactParameters& p, const LawOptions&) noexcept {
    return {p.tangential_stiffness, p.friction, 0.0};
  }
};

}  // namespace shakebox::contact
