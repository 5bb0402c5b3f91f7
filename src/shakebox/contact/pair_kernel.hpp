// The one loop over particle pairs: for each particle of a block, its weight plus the
// sum over its Verlet-list partners of the contact law (inlined, one law per material
// pair), written over the previous step's force. Each particle accumulates only its own
// force and torque, in list order, so the sums do not depend on how particles are shared
// among threads.
#pragma once

#include <cmath>
#include <cstddef>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/kinematics_view.hpp"
#include "shakebox/contact/law.hpp"
#include "shakebox/core/box.hpp"
#include "shakebox/neighbor/verlet_list.hpp"

namespace shakebox::contact {

template <class Law>
void pair_forces(const Law* laws, std::size_t material_count, const KinematicsView& k,
                 const core::Box& box, const neighbor::VerletList& list,
                 typename Law::State* history, double timestep, const double* inv_mass,
                 const Vec3& gravity, std::size_t first, std::size_t last, const ForceView& out,
                 OverlapStats& stats) noexcept {
  // Minimum images by multiplication: along a closed axis both factors are zero.
  double len[3], inv[3];
  for (int a = 0; a < 3; ++a) {
    len[a] = box.periodic[a] ? box.length[a] : 0.0;
    inv[a] = box.periodic[a] ? 1.0 / box.length[a] : 0.0;
  }
  for (std::size_t i = first; i < last; ++i) {
    Vec3 force = gravity * (1.0 / inv_mass[i]);
    Vec3 torque{};
    const Vec3 vi{k.vx[i], k.vy[i], k.vz[i]};
    const Vec3 wi{k.wx[i], k.wy[i], k.wz[i]};
    const double ri = k.radius[i];
    const Law* row = laws + static_cast<std::size_t>(k.material[i]) * material_count;
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const std::size_t j = list.neighbor(e);
      double dx = k.x[i] - k.x[j], dy = k.y[i] - k.y[j], dz = k.z[i] - k.z[j];
      dx -= len[0] * std::nearbyint(dx * inv[0]);
      dy -= len[1] * std::nearbyint(dy * inv[1]);
      dz -= len[2] * std::nearbyint(dz * inv[2]);
      const Vec3 d{dx, dy, dz};
      const double range = ri + k.radius[j];
      const double r2 = dot(d, d);
      if (r2 >= range * range) {
        if constexpr (Law::has_history) history[e] = {};
        continue;
      }
      const double distance = std::sqrt(r2);
      const ContactGeometry g = pair_geometry(d, distance, ri, k.radius[j], vi,
                                              {k.vx[j], k.vy[j], k.vz[j]}, wi,
                                              {k.wx[j], k.wy[j], k.wz[j]}, timestep);
      typename Law::State scratch{};
      typename Law::State& state = [&]() -> typename Law::State& {
        if constexpr (Law::has_history) return history[e]; else return scratch;
      }();
      const ContactForce c = row[k.material[j]].evaluate(g, state);
      force += c.force;
      torque += c.torque;
      stats.include(g.overlap, ri < k.radius[j] ? ri : k.radius[j]);
    }
    out.fx[i] = force.x;
    out.fy[i] = force.y;
    out.fz[i] = force.z;
    out.tx[i] = torque.x;
    out.ty[i] = torque.y;
    out.tz[i] = torque.z;
  }
}

}  // namespace shakebox::contact
