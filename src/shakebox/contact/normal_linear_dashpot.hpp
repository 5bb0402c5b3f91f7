// Linear spring-dashpot normal force, thesis eq. 4.21: F_n = k xi + gamma dxi/dt,
// clamped at zero so that it is never attractive (Schwager & Poeschel, Granular Matter 9,
// 465, 2007: the collision ends when the force, not the overlap, vanishes).
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/contact_parameters.hpp"

namespace shakebox::contact {

struct NormalLinearDashpot {
  static constexpr std::string_view name = "linear";
  static constexpr std::string_view title = "linear";
  static constexpr std::array<LawParameter, 2> parameters{{
      {"normal_stiffness", "stiffness", "k", "N/m", Requirement::positive,
       [](const Material& m, const LawOptions&) { return m.normal_stiffness; }},
      {"normal_damping", "damping", "gamma", "kg/s", Requirement::non_negative,
       [](const Material& m, const LawOptions&) { return m.normal_damping; }},
  }};

  double stiffness = 0.0;  // k [N/m]
  double damping = 0.0;    // gamma [kg/s]

  template <class Geometry>
  [[nodiscard]] double force(const Geometry& g) const noexcept {
    const double f = stiffness * g.overlap + damping * g.overlap_rate;
    return f > 0.0 ? f : 0.0;
  }

  [[nodiscard]] static NormalLinearDashpot from(const ContactParameters& p, const LawOptions&) noexcept {
    return {p.normal_stiffness, p.normal_damping};
  }
  // Overlap under a steady load [N]: k xi = F (zero without a spring).
  [[nodiscard]] double static_overlap(double load, double /*effective_radius*/) const noexcept {
    return stiffness > 0.0 ? load / stiffness : 0.0;
  }
  // Half a period of the undamped spring, pi sqrt(m_eff / k), whatever the speed [s].
  [[nodiscard]] double elastic_contact_duration(double effective_mass, double /*effective_radius*/,
                                                double /*speed*/) const noexcept {
    return std::numbers::pi * std::sqrt(effective_mass / stiffness);
  }
};

}  // namespace shakebox::contact
