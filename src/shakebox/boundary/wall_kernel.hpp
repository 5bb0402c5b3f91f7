// The loop over particle-wall contacts: every particle of a block against every plane,
// with the same contact law as pairs (R_eff = R, m_eff = m; eq. 3.17/3.18). Nearly every
// sphere touches the floor at every step, so this loop runs over all particles.
#pragma once

#include <cstddef>

#include "shakebox/boundary/plane.hpp"
#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/kinematics_view.hpp"
#include "shakebox/contact/law.hpp"

namespace shakebox::boundary {

// laws[material * wall_material_count + plane.material]; history: one slot per particle
// per plane, plane-major (history[w * n + i]), used only by laws with history.
template <class Law>
void wall_forces(const Law* laws, std::size_t wall_material_count, const Plane* planes,
                 std::size_t plane_count, double time, const contact::KinematicsView& k,
                 typename Law::State* history, std::size_t particle_count, double timestep,
                 std::size_t first, std::size_t last, const contact::ForceView& out,
                 contact::OverlapStats& stats) noexcept {
  for (std::size_t w = 0; w < plane_count; ++w) {
    const Plane& plane = planes[w];
    const Vec3 origin = plane.origin_at(time);
    const Vec3 wall_velocity = plane.velocity_at(time);
    const Vec3 n = plane.normal;
    for (std::size_t i = first; i < last; ++i) {
      const double height =
          (k.x[i] - origin.x) * n.x + (k.y[i] - origin.y) * n.y + (k.z[i] - origin.z) * n.z;
      const double r = k.radius[i];
      if (height >= r) {
        if constexpr (Law::has_history) history[w * particle_count + i] = {};
        continue;
      }
      const contact::ContactGeometry g = contact::wall_geometry(
          n, height, r, {k.vx[i], k.vy[i], k.vz[i]}, {k.wx[i], k.wy[i], k.wz[i]}, wall_velocity,
          timestep);
      typename Law::State scratch{};
      typename Law::State& state = [&]() -> typename Law::State& {
        if constexpr (Law::has_history) return history[w * particle_count + i]; else return scratch;
      }();
      const Law& law = laws[static_cast<std::size_t>(k.material[i]) * wall_material_count +
                            static_cast<std::size_t>(plane.material)];
      const contact::ContactForce c = law.evaluate(g, state);
      out.fx[i] += c.force.x;
      out.fy[i] += c.force.y;
      out.fz[i] += c.force.z;
      out.tx[i] += c.torque.x;
      out.ty[i] += c.torque.y;
      out.tz[i] += c.torque.z;
      stats.include(g.overlap, r);
    }
  }
}

}  // namespace shakebox::boundary
