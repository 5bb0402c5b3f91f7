// A contact law is the composition of a normal, a tangential and a rolling sub-model
// (thesis 3.2.2-3.2.3), each a small value type; the kernels take the law as a template
// parameter so that everything inlines and no call per contact is virtual.
#pragma once

#include <concepts>
#include <type_traits>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/normal_hertz_viscoelastic.hpp"
#include "shakebox/contact/normal_linear_dashpot.hpp"
#include "shakebox/contact/rolling_brilliantov_poschel.hpp"
#include "shakebox/contact/tangential_cundall_strack.hpp"
#include "shakebox/contact/tangential_haff_werner.hpp"
#include "shakebox/contact/tangential_mindlin.hpp"
#include "shakebox/contact/tangential_none.hpp"

namespace shakebox::contact {

template <class N>
concept NormalModel = requires(const N n, const ContactGeometry& g) {
  { n.force(g) } -> std::convertible_to<double>;
};

template <class T>
concept TangentialModel = requires(const T t, const ContactGeometry& g, double fn, typename T::State& s) {
  { t.force(g, fn, s) } -> std::same_as<Vec3>;
};

template <class R>
concept RollingModel = requires(const R r, const ContactGeometry& g, double fn) {
  { r.torque(g, fn) } -> std::same_as<Vec3>;
  r.torques(g, fn);  // {on_i, on_j}: both spheres of a pair at once
};

// What a contact does to body i: force, torque about i's centre, and the normal force.
struct ContactForce {
  Vec3 force;           // [N]
  Vec3 torque;          // [N m]
  double normal_force;  // F_n >= 0 [N]
};

// What a contact between two spheres does to both: body j gets -force and torque_j.
struct PairContactForce {
  Vec3 force;           // on i [N]
  Vec3 torque_i;        // about i's centre [N m]
  Vec3 torque_j;        // about j's centre [N m]
  double normal_force;  // F_n >= 0 [N]
};

template <NormalModel N, TangentialModel T, RollingModel R = RollingNone>
struct ContactLaw {
  using Normal = N;
  using Tangential = T;
  using Rolling = R;
  using State = typename T::State;
  static constexpr bool has_history = !std::is_empty_v<State>;
  // The engine carries states across list rebuilds and stores them in checkpoints as bytes.
  static_assert(std::is_trivially_copyable_v<State>, "a contact law's State must be trivially copyable");

  N normal;
  T tangential;
  R rolling;

  // Geometry: ContactGeometry, or FloorGeometry for the floor's dense loop (the sub-models
  // take either).
  template <class Geometry>
  [[nodiscard]] ContactForce evaluate(const Geometry& g, State& state) const noexcept {
    const double fn = normal.force(g);
    const Vec3 ft = tangential.force(g, fn, state);
    // The tangential force acts at the contact point, -R_i n from i's centre.
    const Vec3 torque = cross(g.normal * (-g.radius_i), ft) + rolling.torque(g, fn);
    return {g.normal * fn + ft, torque, fn};
  }

  // Both spheres at once, each law evaluated once per pair. j's tangential force, -F_t,
  // acts at the contact point +R_j n from j's centre. A law with history is evaluated with
  // the pair's one state, i's view of the spring (j's is its opposite).
  [[nodiscard]] PairContactForce evaluate_pair(const ContactGeometry& g, State& state) const noexcept {
    const double fn = normal.force(g);
    const Vec3 ft = tangential.force(g, fn, state);
    const auto roll = rolling.torques(g, fn);
    return {g.normal * fn + ft, cross(g.normal * (-g.radius_i), ft) + roll.on_i,
            cross(g.normal * (-g.radius_j), ft) + roll.on_j, fn};
  }
  // The kernels' form for laws without history, whose pairs keep no state.
  [[nodiscard]] PairContactForce evaluate_pair(const ContactGeometry& g) const noexcept
    requires(!has_history)
  {
    State none{};
    return evaluate_pair(g, none);
  }
};

}  // namespace shakebox::contact
