// Smooth contact: no tangential force (frictionless spheres, thesis chapter 4.2-4.4).
#pragma once

#include "shakebox/contact/contact_geometry.hpp"

namespace shakebox::contact {

struct TangentialNone {
  struct State {};
  [[nodiscard]] Vec3 force(const ContactGeometry&, double, State&) const noexcept { return {}; }
};

}  // namespace shakebox::contact
