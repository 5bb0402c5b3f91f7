// Read-only view of the particle state the force kernels need. The velocities are those
// the force laws see, which the thesis' scheme extrapolates (integrate/kick_drift.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "shakebox/core/vec3.hpp"

namespace shakebox::contact {

struct KinematicsView {
  const double *x, *y, *z;
  const double *vx, *vy, *vz;
  const double *wx, *wy, *wz;
  const double* radius;
  const std::int32_t* material;
};

struct ForceView {
  double *fx, *fy, *fz;
  double *tx, *ty, *tz;
  // Particle i's slot is [i - base]: a chunk's own buffer holds particles base, base + 1, ...
  std::size_t base = 0;
  // Adds a contact's force and torque to particle i's.
  void add(std::size_t i, const core::Vec3& force, const core::Vec3& torque) const noexcept {
    const std::size_t k = i - base;
    fx[k] += force.x;
    fy[k] += force.y;
    fz[k] += force.z;
    tx[k] += torque.x;
    ty[k] += torque.y;
    tz[k] += torque.z;
  }
};

// Largest overlaps met by a kernel: relative to the smaller radius, and absolute [m].
struct OverlapStats {
  double max_fraction = 0.0;
  double max_overlap = 0.0;
  void include(double overlap, double radius) noexcept {
    max_overlap = overlap > max_overlap ? overlap : max_overlap;
    const double f = overlap / radius;
    max_fraction = f > max_fraction ? f : max_fraction;
  }
  void merge(const OverlapStats& o) noexcept {
    max_overlap = o.max_overlap > max_overlap ? o.max_overlap : max_overlap;
    max_fraction = o.max_fraction > max_fraction ? o.max_fraction : max_fraction;
  }
};

}  // namespace shakebox::contact
