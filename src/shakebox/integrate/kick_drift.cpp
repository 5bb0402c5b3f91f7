#include "shakebox/integrate/kick_drift.hpp"

#include <cmath>

namespace shakebox::integrate {

void kick_drift(core::Particles& p, const KickDrift& k, std::size_t first, std::size_t last,
                const core::Box& box, const double* x_ref, const double* y_ref,
                const double* z_ref, neighbor::DisplacementBounds& moved) noexcept {
  kick_drift(p, k, first, last, box, x_ref, y_ref, z_ref, moved, NoLocalForce{});
}

void kick(core::Particles& p, double fraction_dt, double rotation_fraction_dt, const core::Vec3& g,
          std::size_t first, std::size_t last) noexcept {
  for (std::size_t i = first; i < last; ++i) {
    p.vx[i] += fraction_dt * (p.fx[i] * p.inv_mass[i] + g.x);
    p.vy[i] += fraction_dt * (p.fy[i] * p.inv_mass[i] + g.y);
    p.vz[i] += fraction_dt * (p.fz[i] * p.inv_mass[i] + g.z);
    p.wx[i] += rotation_fraction_dt * p.tx[i] * p.inv_inertia[i];
    p.wy[i] += rotation_fraction_dt * p.ty[i] * p.inv_inertia[i];
    p.wz[i] += rotation_fraction_dt * p.tz[i] * p.inv_inertia[i];
  }
}

}  // namespace shakebox::integrate
