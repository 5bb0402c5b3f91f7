// Kinematics of one contact, shared by every force law: overlap xi (eq. 3.5/3.17), its
// rate (eq. 3.18), and the relative surface velocity at the contact point including both
// spins (eq. 3.11 generalised to 3D). A wall is body j with infinite radius and mass.
#pragma once

#include "shakebox/core/vec3.hpp"

namespace shakebox::contact {

using core::Vec3;

struct ContactGeometry {
  Vec3 normal;                    // unit vector from body j towards body i
  double overlap = 0.0;           // xi [m], positive in contact
  double overlap_rate = 0.0;      // d xi / dt [m/s], positive while approaching
  double effective_radius = 0.0;  // R_i R_j / (R_i + R_j), or R_i on a wall [m]
  double radius_i = 0.0;          // lever arm from i's centre to the contact point [m]
  double radius_j = 0.0;          // the same for j; 0 for a wall [m]
  Vec3 spin_i, spin_j;            // angular velocities [rad/s]; a wall does not spin
  Vec3 surface_velocity;          // velocity of i's surface relative to j's at the contact [m/s]
  double timestep = 0.0;          // [s], for laws with history
};

// Two spheres; d = r_i - r_j (minimum image), distance = |d| > 0.
inline ContactGeometry pair_geometry(const Vec3& d, double distance, double radius_i,
                                     double radius_j, const Vec3& velocity_i,
                                     const Vec3& velocity_j, const Vec3& spin_i,
                                     const Vec3& spin_j, double timestep) noexcept {
  ContactGeometry g;
  g.normal = d * (1.0 / distance);
  g.overlap = radius_i + radius_j - distance;
  const Vec3 dv = velocity_i - velocity_j;
  g.overlap_rate = -dot(dv, g.normal);
  g.effective_radius = radius_i * radius_j / (radius_i + radius_j);
  g.radius_i = radius_i;
  g.radius_j = radius_j;
  g.spin_i = spin_i;
  g.spin_j = spin_j;
  // Contact point at -R_i n from i and +R_j n from j: v_i + w_i x (-R_i n) - v_j - w_j x (R_j n).
  g.surface_velocity = dv - cross(spin_i * radius_i + spin_j * radius_j, g.normal);
  g.timestep = timestep;
  return g;
}

// Sphere of radius R at height h = (r - r_wall) . n above a smooth plane moving at
// wall_velocity (eq. 3.17, 3.18): R_eff = R.
inline ContactGeometry wall_geometry(const Vec3& normal, double height, double radius,
                                     const Vec3& velocity, const Vec3& spin,
                                     const Vec3& wall_velocity, double timestep) noexcept {
  ContactGeometry g;
  g.normal = normal;
  g.overlap = radius - height;
  const Vec3 dv = velocity - wall_velocity;
  g.overlap_rate = -dot(dv, normal);
  g.effective_radius = radius;
  g.radius_i = radius;
  g.spin_i = spin;
  g.surface_velocity = dv - cross(spin * radius, normal);
  g.timestep = timestep;
  return g;
}

// The tangential part of the surface velocity, v_t = v - (v . n) n.
inline Vec3 tangential_velocity(const ContactGeometry& g) noexcept {
  return g.surface_velocity - g.normal * dot(g.surface_velocity, g.normal);
}

}  // namespace shakebox::contact
