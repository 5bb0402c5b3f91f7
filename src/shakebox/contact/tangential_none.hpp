// Smooth contact: no tangential force (frictionless spheres, thesis chapter 4.2-4.4).
#pragma once

#include <array>
#include <string_view>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/contact_parameters.hpp"

namespace shakebox::contact {

struct TangentialNone {
  static constexpr std::string_view name = "none";
  static constexpr std::string_view title = "";
  static constexpr std::array<LawParameter, 0> parameters{};
  struct State {};
  template <class Geometry>
  [[nodiscard]] Vec3 force(const Geometry&, double, State&) const noexcept { return {}; }
  [[nodiscard]] static TangentialNone from(const ContactParameters&, const LawOptions&) noexcept { return {}; }
};

}  // namespace shakebox::contact
