#include "shakebox/contact/law_choice.hpp"

namespace shakebox::contact {

ContactParameters particle_pair_parameters(const Material& a, const Material& b) {
  ContactParameters p;
  p.elastic_constant = mixed_elastic_constant(a, b);
  p.dissipation = mixed_dissipation(a, b);
  // The thesis gives one value per material pair class; unlike materials take the mean.
  p.friction = 0.5 * (a.friction + b.friction);
  p.tangential_damping = 0.5 * (a.tangential_damping + b.tangential_damping);
  p.tangential_stiffness = 0.5 * (a.tangential_stiffness + b.tangential_stiffness);
  p.rolling_friction = 0.5 * (a.rolling_friction + b.rolling_friction);
  p.normal_stiffness = 0.5 * (a.normal_stiffness + b.normal_stiffness);
  p.normal_damping = 0.5 * (a.normal_damping + b.normal_damping);
  return p;
}

ContactParameters particle_wall_parameters(const Material& particle, const Material& wall) {
  ContactParameters p = particle_pair_parameters(particle, wall);
  p.friction = wall.friction;
  p.tangential_damping = wall.tangential_damping;
  p.tangential_stiffness = wall.tangential_stiffness;
  p.rolling_friction = wall.rolling_friction;
  p.normal_stiffness = wall.normal_stiffness;
  p.normal_damping = wall.normal_damping;
  return p;
}

namespace {
template <class N, class T>
AnyLaw with_rolling(const LawSelection& s, const ContactParameters& p) {
  if (s.rolling == RollingKind::BrilliantovPoschel) {
    return law_from_parameters<ContactLaw<N, T, RollingBrilliantovPoschel>>(s, p);
  }
  return law_from_parameters<ContactLaw<N, T, RollingNone>>(s, p);
}
template <class N>
AnyLaw with_tangential(const LawSelection& s, const ContactParameters& p) {
  switch (s.tangential) {
    case TangentialKind::None: return with_rolling<N, TangentialNone>(s, p);
    case TangentialKind::HaffWerner: return with_rolling<N, TangentialHaffWerner>(s, p);
    case TangentialKind::CundallStrack: return with_rolling<N, TangentialCundallStrack>(s, p);
  }
  return with_rolling<N, TangentialNone>(s, p);
}
}  // namespace

AnyLaw make_law(const LawSelection& s, const ContactParameters& p) {
  if (s.normal == NormalKind::Linear) return with_tangential<NormalLinearDashpot>(s, p);
  return with_tangential<NormalHertzViscoelastic>(s, p);
}

std::string to_string(NormalKind k) { return k == NormalKind::Linear ? "linear" : "viscoelastic"; }
std::string to_string(TangentialKind k) {
  switch (k) {
    case TangentialKind::None: return "none";
    case TangentialKind::HaffWerner: return "haff-werner";
    case TangentialKind::CundallStrack: return "cundall-strack";
  }
  return "none";
}
std::string to_string(RollingKind k) {
  return k == RollingKind::BrilliantovPoschel ? "brilliantov-poschel" : "none";
}

}  // namespace shakebox::contact
