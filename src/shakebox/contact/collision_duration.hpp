// Duration of an undamped Hertz collision, thesis eq. 3.19 (Schwager & Poeschel 2008):
// t_c = tau_c^0 (m_eff / rho_el)^(2/5) v^(-1/5), tau_c^0 = 2 x 1.609 = 3.218 in reduced
// units. The run reports it at start, since the timestep must resolve it (1/20-1/15).
#pragma once

#include <cmath>

namespace shakebox::contact {

inline constexpr double kReducedHertzDuration = 3.218065;  // tau_c^0

// rho_el [N/m^1.5], effective mass [kg], impact speed [m/s] -> duration [s].
[[nodiscard]] inline double hertz_contact_duration(double rho_el, double effective_mass,
                                                   double impact_speed) noexcept {
  return kReducedHertzDuration * std::pow(effective_mass / rho_el, 0.4) * std::pow(impact_speed, -0.2);
}

}  // namespace shakebox::contact
