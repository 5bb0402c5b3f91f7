// The reference tray's particle contact parameters (thesis table 3.3: Y = 1 MPa, nu =
// 0.25, A = 8.5e-6 s, mu = 0.7, gamma_t = 0.007 N s/m, mu_r = 8.5e-6 s), for kernel tests.
#pragma once

#include "shakebox/contact/law_choice.hpp"

namespace shakebox::test {

inline contact::ContactParameters reference_contact_parameters() {
  contact::ContactParameters p;
  p.elastic_constant = 2.0 * 1e6 / (3.0 * (1.0 - 0.0625));
  p.dissipation = 8.5e-6;
  p.friction = 0.7;
  p.tangential_damping = 0.007;
  p.rolling_friction = 8.5e-6;
  return p;
}

}  // namespace shakebox::test
