// The contact laws selectable by configuration, as a std::variant of concrete
// ContactLaw types: the choice is visited once per batch of steps, outside the loops.
#pragma once

#include <string>
#include <variant>

#include "shakebox/contact/law.hpp"
#include "shakebox/contact/material.hpp"

namespace shakebox::contact {

enum class NormalKind { Viscoelastic, Linear };
enum class TangentialKind { None, HaffWerner, CundallStrack };
enum class RollingKind { None, BrilliantovPoschel };

struct LawSelection {
  NormalKind normal = NormalKind::Viscoelastic;
  TangentialKind tangential = TangentialKind::HaffWerner;
  RollingKind rolling = RollingKind::BrilliantovPoschel;
  double dissipation_factor = 1.0;  // c in eq. 3.8 (1) / eq. 4.25 (3/2)
};

// What a contact between two bodies uses, after mixing their materials. For a wall the
// wall's friction, tangential damping and rolling coefficient apply (mu_pw of table 3.3).
struct ContactParameters {
  double elastic_constant = 0.0;  // [Pa]
  double dissipation = 0.0;       // A [s]
  double friction = 0.0;
  double tangential_damping = 0.0;    // [N s/m]
  double tangential_stiffness = 0.0;  // [N/m]
  double rolling_friction = 0.0;      // [s]
  double normal_stiffness = 0.0;      // [N/m]
  double normal_damping = 0.0;        // [kg/s]
};

ContactParameters particle_pair_parameters(const Material& a, const Material& b);
ContactParameters particle_wall_parameters(const Material& particle, const Material& wall);

using NormalHertz = NormalHertzViscoelastic;
using AnyLaw = std::variant<
    ContactLaw<NormalHertz, TangentialNone, RollingNone>,
    ContactLaw<NormalHertz, TangentialNone, RollingBrilliantovPoschel>,
    ContactLaw<NormalHertz, TangentialHaffWerner, RollingNone>,
    ContactLaw<NormalHertz, TangentialHaffWerner, RollingBrilliantovPoschel>,
    ContactLaw<NormalHertz, TangentialCundallStrack, RollingNone>,
    ContactLaw<NormalHertz, TangentialCundallStrack, RollingBrilliantovPoschel>,
    ContactLaw<NormalLinearDashpot, TangentialNone, RollingNone>,
    ContactLaw<NormalLinearDashpot, TangentialNone, RollingBrilliantovPoschel>,
    ContactLaw<NormalLinearDashpot, TangentialHaffWerner, RollingNone>,
    ContactLaw<NormalLinearDashpot, TangentialHaffWerner, RollingBrilliantovPoschel>,
    ContactLaw<NormalLinearDashpot, TangentialCundallStrack, RollingNone>,
    ContactLaw<NormalLinearDashpot, TangentialCundallStrack, RollingBrilliantovPoschel>>;

// The law of the selected kinds with the given parameters.
AnyLaw make_law(const LawSelection& selection, const ContactParameters& p);

// Builds a concrete law type from parameters (used when the type is already known).
template <class Law>
Law law_from_parameters(const LawSelection& s, const ContactParameters& p) {
  Law law{};
  if constexpr (std::is_same_v<typename Law::Normal, NormalHertzViscoelastic>) {
    law.normal = {p.elastic_constant, p.dissipation, s.dissipation_factor};
  } else {
    law.normal = {p.normal_stiffness, p.normal_damping};
  }
  if constexpr (std::is_same_v<typename Law::Tangential, TangentialHaffWerner>) {
    law.tangential = {p.tangential_damping, p.friction};
  } else if constexpr (std::is_same_v<typename Law::Tangential, TangentialCundallStrack>) {
    law.tangential = {p.tangential_stiffness, p.friction, 0.0};
  }
  if constexpr (std::is_same_v<typename Law::Rolling, RollingBrilliantovPoschel>) {
    law.rolling = {p.rolling_friction};
  }
  return law;
}

[[nodiscard]] std::string to_string(NormalKind k);
[[nodiscard]] std::string to_string(TangentialKind k);
[[nodiscard]] std::string to_string(RollingKind k);

}  // namespace shakebox::contact
