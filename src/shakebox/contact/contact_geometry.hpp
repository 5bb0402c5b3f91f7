// Kinematics of one contact, shared by every force law: overlap xi (eq. 3.5/3.17), its
// rate (eq. 3.18), and the relative surface velocity at the contact point including both
// spins (eq. 3.11 generalised to 3D). A wall is body j with infinite radius and mass.
#pragma once

#include <cmath>

#include "shakebox/core/vec3.hpp"

namespace shakebox::contact {

using core::Vec3;

// The floor's normal, +z, as a type of its own. With it the algebra of a contact picks
// components where the general Vec3 algebra multiplies by 0 and 1: dot(v, UnitZ) = v.z
// where dot(v, {0, 0, 1}) = v.x 0 + v.y 0 + v.z 1. For finite values each operation gives
// the same number (up to the sign of a zero), but the compiler may not fold x * 0.0 itself
// (x could be a NaN or -0): the floor, evaluated for every sphere at every step, paid 46
// of the update loop's 173 instructions per four spheres (x86-64-v3) and three vector
// registers for zeros. A contact differs from the general plane's by round-off only
// (tests/boundary/wall_kernel_test.cpp): where a product meets a sum the compiler may fuse
// them into one multiply-add here and not there.
struct UnitZ {};
// s times the floor's normal, (0, 0, s).
struct AlongZ {
  double z;
};
constexpr double dot(const Vec3& a, UnitZ) noexcept { return a.z; }
constexpr Vec3 cross(const Vec3& a, UnitZ) noexcept { return {a.y, -a.x, 0.0}; }
constexpr AlongZ operator*(UnitZ, double s) noexcept { return {s}; }
constexpr Vec3 cross(AlongZ a, const Vec3& b) noexcept { return {-(a.z * b.y), a.z * b.x, 0.0}; }
constexpr Vec3 operator+(AlongZ a, const Vec3& b) noexcept { return {b.x, b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, AlongZ b) noexcept { return {a.x, a.y, a.z - b.z}; }

// The velocity of a sphere's surface against a plane's at the contact point, dv - (w R) x n.
inline Vec3 surface_velocity(const Vec3& dv, const Vec3& spin, double radius, const Vec3& normal) noexcept {
  return dv - cross(spin * radius, normal);
}
// On the floor the products w R meet the subtraction directly, and GCC fused them in a
// loop's vector body but not in its scalar remainder: the bits of a sphere depended on
// where its block began (a resumed run starts from even blocks, the run it continues had
// moved them). Fused explicitly, both give the same.
inline Vec3 surface_velocity(const Vec3& dv, const Vec3& spin, double radius, UnitZ) noexcept {
  return {std::fma(-spin.y, radius, dv.x), std::fma(spin.x, radius, dv.y), dv.z};
}

// Normal: Vec3 for any contact, UnitZ for the floor's.
template <class Normal>
struct BasicContactGeometry {
  Normal normal;                  // unit vector from body j towards body i
  double overlap = 0.0;           // xi [m], positive in contact
  double overlap_rate = 0.0;      // d xi / dt [m/s], positive while approaching
  double effective_radius = 0.0;  // R_i R_j / (R_i + R_j), or R_i on a wall [m]
  double radius_i = 0.0;          // lever arm from i's centre to the contact point [m]
  double radius_j = 0.0;          // the same for j; 0 for a wall [m]
  Vec3 spin_i, spin_j;            // angular velocities [rad/s]; a wall does not spin
  Vec3 surface_velocity;          // velocity of i's surface relative to j's at the contact [m/s]
  double timestep = 0.0;          // [s], for laws with history
};
using ContactGeometry = BasicContactGeometry<Vec3>;
using FloorGeometry = BasicContactGeometry<UnitZ>;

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
template <class Normal = Vec3>  // the default for a normal written {x, y, z}
inline BasicContactGeometry<Normal> wall_geometry(const Normal& normal, double height, double radius,
                                                  const Vec3& velocity, const Vec3& spin,
                                                  const Vec3& wall_velocity, double timestep) noexcept {
  BasicContactGeometry<Normal> g;
  g.normal = normal;
  g.overlap = radius - height;
  const Vec3 dv = velocity - wall_velocity;
  g.overlap_rate = -dot(dv, normal);
  g.effective_radius = radius;
  g.radius_i = radius;
  g.spin_i = spin;
  g.surface_velocity = surface_velocity(dv, spin, radius, normal);
  g.timestep = timestep;
  return g;
}

// The tangential part of the surface velocity, v_t = v - (v . n) n.
template <class Geometry>
inline Vec3 tangential_velocity(const Geometry& g) noexcept {
  return g.surface_velocity - g.normal * dot(g.surface_velocity, g.normal);
}

}  // namespace shakebox::contact
