#include "shakebox/integrate/kick_drift.hpp"

#include <cmath>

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
  // Periodic wrapping and minimum images without branches: along a closed axis the
  // inverse length is zero and the correction vanishes.
  double len[3], inv[3];
  for (int a = 0; a < 3; ++a) {
    len[a] = box.periodic[a] ? box.length[a] : 0.0;
    inv[a] = box.periodic[a] ? 1.0 / box.length[a] : 0.0;
  }
  const double* __restrict r = p.radius.data();
  const bool confine = k.confine_to_floor;
  double lo0 = moved.lo[0], lo1 = moved.lo[1], lo2 = moved.lo[2];
  double hi0 = moved.hi[0], hi1 = moved.hi[1], hi2 = moved.hi[2];
#pragma omp simd reduction(min : lo0, lo1, lo2) reduction(max : hi0, hi1, hi2)
  for (std::size_t i = first; i < last; ++i) {
    vx[i] += kt * fx[i] * im[i];
    vy[i] += kt * fy[i] * im[i];
    vz[i] += kt * fz[i] * im[i];
    wx[i] += kr * tx[i] * ii[i];
    wy[i] += kr * ty[i] * ii[i];
    wz[i] += kr * tz[i] * ii[i];
    double xn = x[i] + dt * vx[i];
    double yn = y[i] + dt * vy[i];
    double zn = z[i] + dt * vz[i];
    xn -= len[0] * std::floor(xn * inv[0]);
    yn -= len[1] * std::floor(yn * inv[1]);
    zn = confine && zn > r[i] ? r[i] : zn;
    x[i] = xn;
    y[i] = yn;
    z[i] = zn;
    double dx = xn - x_ref[i], dy = yn - y_ref[i];
    const double dz = zn - z_ref[i];
    dx -= len[0] * std::nearbyint(dx * inv[0]);
    dy -= len[1] * std::nearbyint(dy * inv[1]);
    lo0 = dx < lo0 ? dx : lo0;
    lo1 = dy < lo1 ? dy : lo1;
    lo2 = dz < lo2 ? dz : lo2;
    hi0 = dx > hi0 ? dx : hi0;
    hi1 = dy > hi1 ? dy : hi1;
    hi2 = dz > hi2 ? dz : hi2;
  }
  moved.lo[0] = lo0; moved.lo[1] = lo1; moved.lo[2] = lo2;
  moved.hi[0] = hi0; moved.hi[1] = hi1; moved.hi[2] = hi2;
  if (k.law_vx != nullptr) {
    const double h = 0.5 * dt;
    for (std::size_t i = first; i < last; ++i) {
      k.law_vx[i] = vx[i] + h * fx[i] * im[i];
      k.law_vy[i] = vy[i] + h * fy[i] * im[i];
      k.law_vz[i] = vz[i] + h * fz[i] * im[i];
    }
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
