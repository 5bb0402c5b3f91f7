// Rolling friction torque, thesis eq. 3.15 (Brilliantov & Poeschel, Europhys. Lett. 42,
// 511, 1998): M_i = -mu_r v_omega F_n e_omega_i, with v_omega = |w_i x R_i - w_j x R_j| the
// relative surface speed due to rotation and e_omega_i = w_i / |w_i|. mu_r is in seconds;
// the torque grows with the rolling speed, so its deceleration of a sphere scales as 1/R.
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/contact_parameters.hpp"

namespace shakebox::contact {

struct RollingBrilliantovPoschel {
  static constexpr std::string_view name = "brilliantov-poschel";
  static constexpr std::string_view title = "Brilliantov-Poschel";
  static constexpr std::array<LawParameter, 1> parameters{{
      {"rolling_friction", "rolling-friction", "mu_r", "s", Requirement::non_negative,
       [](const Material& m, const LawOptions&) { return m.rolling_friction; }},
  }};

  double coefficient = 0.0;  // mu_r [s]

  [[nodiscard]] static RollingBrilliantovPoschel from(const ContactParameters& p, const LawOptions&) noexcept {
    return {p.rolling_friction};
  }

  template <class Geometry>
  [[nodiscard]] Vec3 torque(const Geometry& g, double normal_force) const noexcept {
    const double rolling_speed = norm(cross(g.spin_i * g.radius_i + g.spin_j * g.radius_j, g.normal));
    const double spin = norm(g.spin_i);
    const double s = spin > 0.0 ? coefficient * rolling_speed * normal_force / spin : 0.0;
    return g.spin_i * (-s);
  }
  // The torques on both spheres: v_omega is the pair's, e_omega each sphere's own spin.
  struct Pair {
    Vec3 on_i, on_j;
  };
  [[nodiscard]] Pair torques(const ContactGeometry& g, double normal_force) const noexcept {
    const double rolling_speed = norm(cross(g.spin_i * g.radius_i + g.spin_j * g.radius_j, g.normal));
    const double c = coefficient * rolling_speed * normal_force;
    const double spin_i = norm(g.spin_i), spin_j = norm(g.spin_j);
    const double s_i = spin_i > 0.0 ? c / spin_i : 0.0;
    const double s_j = spin_j > 0.0 ? c / spin_j : 0.0;
    return {g.spin_i * (-s_i), g.spin_j * (-s_j)};
  }
};

struct RollingNone {
  static constexpr std::string_view name = "none";
  static constexpr std::string_view title = "";
  static constexpr std::array<LawParameter, 0> parameters{};
  [[nodiscard]] static RollingNone from(const ContactParameters&, const LawOptions&) noexcept { return {}; }
  struct Pair {
    Vec3 on_i, on_j;
  };
  template <class Geometry>
  [[nodiscard]] Vec3 torque(const Geometry&, double) const noexcept { return {}; }
  [[nodiscard]] Pair torques(const ContactGeometry&, double) const noexcept { return {}; }
};

}  // namespace shakebox::contact
