#include "shakebox/integrate/kick_drift.hpp"

namespace shakebox::integrate {

void kick_drift(core::Particles& p, const KickDrift& k, std::size_t first, std::size_t last,
                const core::Box& box, const double* x_ref, const double* y_ref,
                const double* z_ref, neighbor::DisplacementBounds& moved) noexcept {
  const double dt = k.timestep;
  const double kt = k.kick_translation * dt;
  const double kr = k.kick_rotation * dt;
  double* __restrict x = p.x.data();
  double* __restrict y = p.y.data();
  double* __restrict z = p.z.data();
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict vz = p.vz.data();
  double* __restrict wx = p.wx.data();
  double* __restrict wy = p.wy.data();
  double* __restrict wz = p.wz.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict fz = p.fz.data();
  const double* __restrict tx = p.tx.data();
  const double* __restrict ty = p.ty.data();
  const double* __restrict tz = p.tz.data();
  const double* __restrict im = p.inv_mass.data();
  const double* __restrict ii = p.inv_inertia.data();
  for (std::size_t i = first; i < last; ++i) {
    vx[i] += kt * fx[i] * im[i];
    vy[i] += kt * fy[i] * im[i];
    vz[i] += kt * fz[i] * im[i];
    wx[i] += kr * tx[i] * ii[i];
    wy[i] += kr * ty[i] * ii[i];
    wz[i] += kr * tz[i] * ii[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    z[i] += dt * vz[i];
  }
  if (k.law_vx != nullptr) {
    const double h = 0.5 * dt;
    for (std::size_t i = first; i < last; ++i) {
      k.law_vx[i] = vx[i] + h * fx[i] * im[i];
      k.law_vy[i] = vy[i] + h * fy[i] * im[i];
      k.law_vz[i] = vz[i] + h * fz[i] * im[i];
    }
  }
  if (k.confine_to_floor) {
    const double* r = p.radius.data();
    for (std::size_t i = first; i < last; ++i) z[i] = z[i] < r[i] ? z[i] : r[i];
  }
  // Wrap along periodic axes and track displacements since the last list build.
  for (int a = 0; a < 3; ++a) {
    if (!box.periodic[a]) continue;
    double* c = a == 0 ? x : (a == 1 ? y : z);
    const double l = box.length[a];
    for (std::size_t i = first; i < last; ++i) {
      c[i] = c[i] < 0.0 ? c[i] + l : (c[i] >= l ? c[i] - l : c[i]);
    }
  }
  for (std::size_t i = first; i < last; ++i) {
    moved.include(box.minimum_image(x[i] - x_ref[i], 0), box.minimum_image(y[i] - y_ref[i], 1),
                  z[i] - z_ref[i]);
  }
}

void kick(core::Particles& p, double fraction_dt, double rotation_fraction_dt, std::size_t first,
          std::size_t last) noexcept {
  for (std::size_t i = first; i < last; ++i) {
    p.vx[i] += fraction_dt * p.fx[i] * p.inv_mass[i];
    p.vy[i] += fraction_dt * p.fy[i] * p.inv_mass[i];
    p.vz[i] += fraction_dt * p.fz[i] * p.inv_mass[i];
    p.wx[i] += rotation_fraction_dt * p.tx[i] * p.inv_inertia[i];
    p.wy[i] += rotation_fraction_dt * p.ty[i] * p.inv_inertia[i];
    p.wz[i] += rotation_fraction_dt * p.tz[i] * p.inv_inertia[i];
  }
}

}  // namespace shakebox::integrate
