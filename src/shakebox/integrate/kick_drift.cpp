#include "shakebox/integrate/kick_drift.hpp"

#include <cmath>

namespace shakebox::integrate {

namespace {

struct Periodic {
  double len[3];  // box length along a periodic axis, 0 along a closed one
  double inv[3];  // its inverse, 0 along a closed axis
};

// The pass itself, over restrict-qualified parameters: GCC honours restrict on parameters
// (not on locals), and without it the twenty arrays defeat its alias checks and the loop
// runs scalar. Periodic wrapping and minimum images have no branch: along a closed axis
// the correction is multiplied by zero. kLawVelocity: also write the thesis scheme's law
// velocity; kClearForces: zero the forces once used (see KickDrift::clear_forces).
template <bool kLawVelocity, bool kClearForces>
[[gnu::noinline]] void update_block(
    double* __restrict x, double* __restrict y, double* __restrict z, double* __restrict vx,
    double* __restrict vy, double* __restrict vz, double* __restrict wx, double* __restrict wy,
    double* __restrict wz, double* __restrict fx, double* __restrict fy,
    double* __restrict fz, double* __restrict tx, double* __restrict ty,
    double* __restrict tz, double* __restrict law_vx, double* __restrict law_vy,
    double* __restrict law_vz, const double* __restrict im, const double* __restrict ii,
    const double* __restrict r, const double* __restrict x_ref, const double* __restrict y_ref,
    const double* __restrict z_ref, double dt, double kt, double kr, double gx, double gy, double gz, bool confine,
    const Periodic pb, std::size_t first, std::size_t last, double* lo, double* hi) noexcept {
  const double z_cap = confine ? 0.0 : 1e300;  // eq. 3.28 as min(z, R + z_cap)
  double lo0 = lo[0], lo1 = lo[1], lo2 = lo[2];
  double hi0 = hi[0], hi1 = hi[1], hi2 = hi[2];
  const double h = 0.5 * dt;
#pragma omp simd reduction(min : lo0, lo1, lo2) reduction(max : hi0, hi1, hi2)
  for (std::size_t i = first; i < last; ++i) {
    const double vxn = vx[i] + kt * (fx[i] * im[i] + gx);
    const double vyn = vy[i] + kt * (fy[i] * im[i] + gy);
    const double vzn = vz[i] + kt * (fz[i] * im[i] + gz);
    vx[i] = vxn;
    vy[i] = vyn;
    vz[i] = vzn;
    wx[i] += kr * tx[i] * ii[i];
    wy[i] += kr * ty[i] * ii[i];
    wz[i] += kr * tz[i] * ii[i];
    if constexpr (kLawVelocity) {
      law_vx[i] = vxn + h * (fx[i] * im[i] + gx);
      law_vy[i] = vyn + h * (fy[i] * im[i] + gy);
      law_vz[i] = vzn + h * (fz[i] * im[i] + gz);
    }
    if constexpr (kClearForces) {
      fx[i] = 0.0; fy[i] = 0.0; fz[i] = 0.0;
      tx[i] = 0.0; ty[i] = 0.0; tz[i] = 0.0;
    }
    double xn = x[i] + dt * vxn;
    double yn = y[i] + dt * vyn;
    double zn = z[i] + dt * vzn;
    xn -= pb.len[0] * std::floor(xn * pb.inv[0]);
    yn -= pb.len[1] * std::floor(yn * pb.inv[1]);
    const double cap = r[i] + z_cap;
    zn = zn > cap ? cap : zn;
    x[i] = xn;
    y[i] = yn;
    z[i] = zn;
    double dx = xn - x_ref[i], dy = yn - y_ref[i];
    const double dz = zn - z_ref[i];
    dx -= pb.len[0] * std::nearbyint(dx * pb.inv[0]);
    dy -= pb.len[1] * std::nearbyint(dy * pb.inv[1]);
    lo0 = dx < lo0 ? dx : lo0;
    lo1 = dy < lo1 ? dy : lo1;
    lo2 = dz < lo2 ? dz : lo2;
    hi0 = dx > hi0 ? dx : hi0;
    hi1 = dy > hi1 ? dy : hi1;
    hi2 = dz > hi2 ? dz : hi2;
  }
  lo[0] = lo0; lo[1] = lo1; lo[2] = lo2;
  hi[0] = hi0; hi[1] = hi1; hi[2] = hi2;
}

}  // namespace

void kick_drift(core::Particles& p, const KickDrift& k, std::size_t first, std::size_t last,
                const core::Box& box, const double* x_ref, const double* y_ref,
                const double* z_ref, neighbor::DisplacementBounds& moved) noexcept {
  const double dt = k.timestep;
  Periodic pb{};
  for (int a = 0; a < 3; ++a) {
    pb.len[a] = box.periodic[a] ? box.length[a] : 0.0;
    pb.inv[a] = box.periodic[a] ? 1.0 / box.length[a] : 0.0;
  }
  auto pass = [&](auto update) {
    update(p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(), p.wx.data(),
           p.wy.data(), p.wz.data(), p.fx.data(), p.fy.data(), p.fz.data(), p.tx.data(), p.ty.data(),
           p.tz.data(), k.law_vx, k.law_vy, k.law_vz, p.inv_mass.data(), p.inv_inertia.data(),
           p.radius.data(), x_ref, y_ref, z_ref, dt, k.kick_translation * dt, k.kick_rotation * dt,
           k.gravity.x, k.gravity.y, k.gravity.z, k.confine_to_floor, pb, first, last, moved.lo,
           moved.hi);
  };
  const bool law_velocity = k.law_vx != nullptr;
  if (law_velocity && k.clear_forces) pass(update_block<true, true>);
  else if (law_velocity) pass(update_block<true, false>);
  else if (k.clear_forces) pass(update_block<false, true>);
  else pass(update_block<false, false>);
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
