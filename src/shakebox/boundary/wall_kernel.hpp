// The loop over particle-wall contacts: the particles of a block against every plane,
// with the same contact law as pairs (R_eff = R, m_eff = m; eq. 3.17/3.18). Nearly every
// sphere touches the floor at every step, so the floor's loop runs over all particles;
// a side wall's runs over the spheres listed near it (neighbor/plane_candidates.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shakebox/boundary/plane.hpp"
#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/kinematics_view.hpp"
#include "shakebox/contact/law.hpp"

namespace shakebox::boundary {

// Where a plane is at the step's time (its sine and cosine taken once per step), and
// which particles of the block it can touch: sorted indices in [candidates,
// candidates_end), or every particle when candidates is null.
struct PlaneAt {
  Vec3 origin;    // [m]
  Vec3 velocity;  // [m/s]
  const std::uint32_t* candidates = nullptr;
  const std::uint32_t* candidates_end = nullptr;
  // A dense plane whose forces the caller adds in the update pass (DenseWallContact):
  // wall_forces then only records its overlaps.
  bool forces_in_update_pass = false;
  // A plane with contact springs evaluated for every particle by the dense loop
  // (may_take_dense_springs), candidates null.
  bool dense_springs = false;
};

[[nodiscard]] inline PlaneAt plane_at(const Plane& plane, double time) noexcept {
  return {plane.origin_at(time), plane.velocity_at(time), nullptr, nullptr, false, false};
}

// The same plane with its candidates narrowed to particles [first, last).
[[nodiscard]] inline PlaneAt restricted(PlaneAt at, std::size_t first, std::size_t last) noexcept {
  if (at.candidates == nullptr) return at;
  at.candidates = std::lower_bound(at.candidates, at.candidates_end, first);
  at.candidates_end = std::lower_bound(at.candidates, at.candidates_end, last);
  return at;
}

// chunk, a copy of block narrowed to the previous chunk, narrowed in place to the next
// one, which ends at particle last: its candidates start where the previous chunk's
// ended. In place, since a fresh PlaneAt per chunk and plane, written and read back
// as a whole, stalled store-to-load forwarding (3 % of a step on the first shaken steps).
inline void advance_chunk(PlaneAt& chunk, const PlaneAt& block, std::size_t last) noexcept {
  if (block.candidates == nullptr) return;
  chunk.candidates = chunk.candidates_end;
  chunk.candidates_end = std::lower_bound(chunk.candidates, block.candidates_end, last);
}

// Whether wall_forces evaluates the plane for every particle without a branch.
[[nodiscard]] inline bool takes_dense_loop(const Plane& plane, bool law_has_history,
                                           std::size_t particle_material_count) noexcept {
  return plane.mostly_in_contact && !law_has_history && particle_material_count == 1;
}

// Whether the dense loop may take the plane's contacts with their springs (a law with
// history; PlaneAt::dense_springs). Through the general path, one sphere at a time with
// its branches, the floor's Cundall-Strack contact cost 45 ns a touching sphere on the
// settled tray (86 % of its step: its square roots and divisions in one chain); the
// dense loop evaluates every sphere in some 9-12 ns, touching or not. So the dense loop
// pays while at least a quarter of the spheres touch the plane: a settled layer, not a
// layer bouncing with the tray (an eighth touching the floor at the stripe state's
// turning point). The simulation decides at each list build (touching_count).
[[nodiscard]] inline bool may_take_dense_springs(const Plane& plane, bool law_has_history,
                                                 std::size_t particle_material_count) noexcept {
  return plane.mostly_in_contact && law_has_history && particle_material_count == 1;
}

// The spheres of [first, last) that touch a plane through origin with unit normal n.
[[nodiscard]] inline std::size_t touching_count(const Vec3& origin, const Vec3& n, const double* x,
                                                const double* y, const double* z, const double* radius,
                                                std::size_t first, std::size_t last) noexcept {
  std::size_t count = 0;
  for (std::size_t i = first; i < last; ++i) {
    const double height = (x[i] - origin.x) * n.x + (y[i] - origin.y) * n.y + (z[i] - origin.z) * n.z;
    count += height < radius[i] ? 1 : 0;
  }
  return count;
}

// Whether the plane's normal is +z exactly, so that its contacts can be evaluated with
// contact::UnitZ (floor_contact).
[[nodiscard]] inline bool faces_up(const Plane& plane) noexcept {
  return plane.normal.x == 0.0 && plane.normal.y == 0.0 && plane.normal.z == 1.0;
}

// One plane's contact law on one particle, masked to zero where the sphere does not
// touch, from scalars only: the body of dense_wall_loop, and the local force the fused
// update pass (integrate/update_pass.hpp) adds before its kick (laws without history).
// Normal: Vec3, or contact::UnitZ for a floor (floor_contact): the same contact in fewer
// operations.
template <class Law, class Normal = Vec3>
struct DenseWallContact {
  static constexpr bool kActive = true;
  Law law;
  double ox, oy, oz;  // the plane's origin now [m]
  Normal normal;      // its unit normal
  double ux, uy, uz;  // its velocity now [m/s]
  double timestep;    // [s]

  [[nodiscard, gnu::always_inline]] double height_of(double x, double y, double z) const noexcept {
    return dot(Vec3{x - ox, y - oy, z - oz}, normal);
  }

  // Always inlined: a call would keep the loops scalar, and GCC's inlining budget runs
  // out over the loops' instantiations (two normals, eight laws).
  [[nodiscard, gnu::always_inline]] contact::ContactForce operator()(double x, double y, double z, double vx,
                                                                     double vy, double vz, double wx, double wy,
                                                                     double wz, double r) const noexcept {
    typename Law::State none{};
    return (*this)(x, y, z, vx, vy, vz, wx, wy, wz, r, none);
  }
  // With the contact's state (a law with history), as the law leaves it: where the
  // sphere does not touch, the law sees no overlap and no normal force, and
  // dense_wall_loop then clears the state, as plane_contact does.
  [[nodiscard, gnu::always_inline]] contact::ContactForce operator()(double x, double y, double z, double vx,
                                                                     double vy, double vz, double wx, double wy,
                                                                     double wz, double r,
                                                                     typename Law::State& state) const noexcept {
    const double height = height_of(x, y, z);
    const double touching = height < r ? 1.0 : 0.0;
    const auto g = contact::wall_geometry(normal, height < r ? height : r, r, {vx, vy, vz}, {wx, wy, wz},
                                          {ux, uy, uz}, timestep);
    const contact::ContactForce c = law.evaluate(g, state);
    return {c.force * touching, c.torque * touching, c.normal_force * touching};
  }
};

template <class Law>
[[nodiscard]] DenseWallContact<Law> dense_wall_contact(const Law& law, const Plane& plane, const PlaneAt& at,
                                                       double timestep) noexcept {
  return {law, at.origin.x, at.origin.y, at.origin.z, plane.normal, at.velocity.x, at.velocity.y, at.velocity.z,
          timestep};
}

// The same for a plane that faces_up.
template <class Law>
[[nodiscard]] DenseWallContact<Law, contact::UnitZ> floor_contact(const Law& law, const PlaneAt& at,
                                                                  double timestep) noexcept {
  return {law, at.origin.x, at.origin.y, at.origin.z, {}, at.velocity.x, at.velocity.y, at.velocity.z, timestep};
}

// The branch-free loop itself. Restrict-qualified parameters: GCC honours restrict on
// parameters, and without it the loop would not vectorise. history: the plane's contact
// states, one per particle, for a law with history (else unused).
template <class Law, class Normal>
[[gnu::noinline]] void dense_wall_loop(const DenseWallContact<Law, Normal> contact,
                                       typename Law::State* __restrict history, const double* __restrict x,
                                       const double* __restrict y, const double* __restrict z,
                                       const double* __restrict vx, const double* __restrict vy,
                                       const double* __restrict vz, const double* __restrict wx,
                                       const double* __restrict wy, const double* __restrict wz,
                                       const double* __restrict radius, double* __restrict fx,
                                       double* __restrict fy, double* __restrict fz,
                                       double* __restrict tx, double* __restrict ty,
                                       double* __restrict tz, std::size_t first,
                                       std::size_t last) noexcept {
  for (std::size_t i = first; i < last; ++i) {
    contact::ContactForce c;
    if constexpr (Law::has_history) {
      c = contact(x[i], y[i], z[i], vx[i], vy[i], vz[i], wx[i], wy[i], wz[i], radius[i], history[i]);
    } else {
      c = contact(x[i], y[i], z[i], vx[i], vy[i], vz[i], wx[i], wy[i], wz[i], radius[i]);
    }
    fx[i] += c.force.x;
    fy[i] += c.force.y;
    fz[i] += c.force.z;
    tx[i] += c.torque.x;
    ty[i] += c.torque.y;
    tz[i] += c.torque.z;
  }
  if constexpr (Law::has_history) {
    // In a loop of its own: a state copied or cleared as a whole keeps GCC from
    // vectorising the loop above (8 of its 18 instantiations stayed scalar).
    for (std::size_t i = first; i < last; ++i) {
      if (!(contact.height_of(x[i], y[i], z[i]) < radius[i])) history[i] = {};
    }
  }
}

// Largest overlap with a plane, absolute and relative to R, over a block: a pass of its
// own, since a max reduction in the force loop keeps it from vectorising (even an
// explicit `omp simd reduction` there makes the loop three times slower). Normal: Vec3,
// or contact::UnitZ for a floor, whose record then reads only z and R (the same numbers).
// The fractions' divisions bound the loop (one vdivpd per 8 spheres was most of its
// time), and after a call's first step they rarely set a record: the first loop asks
// only whether a sphere may, by the sign of overlap - record R (one fused multiply-add,
// exact in sign: overlap / R > record, rounded, needs overlap > record R), and the
// second, with the divisions, runs only then. Maxima are exact in any order, so the
// record is the one the divisions alone would give.
template <class Normal>
[[gnu::noinline]] void wall_overlap_stats(Vec3 origin, Normal normal, const double* __restrict x,
                                          const double* __restrict y, const double* __restrict z,
                                          const double* __restrict radius, std::size_t first,
                                          std::size_t last, contact::OverlapStats& stats) noexcept {
  auto overlap_of = [&](std::size_t i) {
    return radius[i] - dot(Vec3{x[i] - origin.x, y[i] - origin.y, z[i] - origin.z}, normal);
  };
  const double record = stats.max_fraction;
  double max_overlap = stats.max_overlap, above_record = -1.0;
#pragma omp simd reduction(max : max_overlap, above_record)
  for (std::size_t i = first; i < last; ++i) {
    const double overlap = overlap_of(i);
    max_overlap = overlap > max_overlap ? overlap : max_overlap;
    const double excess = std::fma(-record, radius[i], overlap);
    above_record = excess > above_record ? excess : above_record;
  }
  stats.max_overlap = max_overlap;
  if (!(above_record >= 0.0)) return;
  double max_fraction = record;
#pragma omp simd reduction(max : max_fraction)
  for (std::size_t i = first; i < last; ++i) {
    const double fraction = overlap_of(i) / radius[i];
    max_fraction = fraction > max_fraction ? fraction : max_fraction;
  }
  stats.max_fraction = max_fraction;
}

// The record of a dense plane, with the floor's normal as a type where it faces_up.
inline void dense_overlap_stats(const Plane& plane, const PlaneAt& at, const contact::KinematicsView& k,
                                std::size_t first, std::size_t last, contact::OverlapStats& stats) noexcept {
  if (faces_up(plane)) wall_overlap_stats(at.origin, contact::UnitZ{}, k.x, k.y, k.z, k.radius, first, last, stats);
  else wall_overlap_stats(at.origin, plane.normal, k.x, k.y, k.z, k.radius, first, last, stats);
}

// A plane touched by nearly every particle, all of one material: every particle is
// evaluated, with its overlap clamped at zero and the result masked, so the loop has
// no branch and vectorises. history: the plane's contact states (laws with history).
template <class Law>
void dense_wall_forces(const Law* laws, const Plane& plane, const PlaneAt& at,
                       const contact::KinematicsView& k, typename Law::State* history, double timestep,
                       std::size_t first, std::size_t last, const contact::ForceView& out,
                       contact::OverlapStats& stats) noexcept {
  dense_overlap_stats(plane, at, k, first, last, stats);
  const Law& law = laws[static_cast<std::size_t>(plane.material)];
  auto loop = [&](const auto& contact) {
    dense_wall_loop(contact, history, k.x, k.y, k.z, k.vx, k.vy, k.vz, k.wx, k.wy, k.wz, k.radius, out.fx, out.fy, out.fz,
                    out.tx, out.ty, out.tz, first, last);
  };
  // A floor as the update pass evaluates it (the step's first forces, a resumed run's),
  // so that both give the same bits.
  if (faces_up(plane)) loop(floor_contact(law, at, timestep));
  else loop(dense_wall_contact(law, plane, at, timestep));
}

// One particle against one plane, through the general (branching) path.
template <class Law>
inline void plane_contact(const Law* laws, std::size_t wall_material_count, const Plane& plane,
                          const PlaneAt& at, const contact::KinematicsView& k,
                          typename Law::State* history, double timestep, std::size_t i,
                          const contact::ForceView& out, contact::OverlapStats& stats) noexcept {
  const Vec3 n = plane.normal;
  const double height =
      (k.x[i] - at.origin.x) * n.x + (k.y[i] - at.origin.y) * n.y + (k.z[i] - at.origin.z) * n.z;
  const double r = k.radius[i];
  if (height >= r) {
    if constexpr (Law::has_history) history[i] = {};
    return;
  }
  const contact::ContactGeometry g = contact::wall_geometry(
      n, height, r, {k.vx[i], k.vy[i], k.vz[i]}, {k.wx[i], k.wy[i], k.wz[i]}, at.velocity, timestep);
  typename Law::State scratch{};
  typename Law::State& state = [&]() -> typename Law::State& {
    if constexpr (Law::has_history) return history[i]; else return scratch;
  }();
  const Law& law = laws[static_cast<std::size_t>(k.material[i]) * wall_material_count +
                        static_cast<std::size_t>(plane.material)];
  const contact::ContactForce c = law.evaluate(g, state);
  out.add(i, c.force, c.torque);
  stats.include(g.overlap, r);
}

// Adds the planes' contacts to the forces of particles [first, last). at[w] says where
// plane w is and which particles it can touch (candidates within [first, last)).
template <class Law>
void wall_forces(const Law* laws, std::size_t particle_material_count,
                 std::size_t wall_material_count, const Plane* planes, const PlaneAt* at,
                 std::size_t plane_count, const contact::KinematicsView& k,
                 typename Law::State* history, std::size_t particle_count, double timestep,
                 std::size_t first, std::size_t last, const contact::ForceView& out,
                 contact::OverlapStats& stats) noexcept {
  for (std::size_t w = 0; w < plane_count; ++w) {
    const Plane& plane = planes[w];
    typename Law::State* plane_history = nullptr;
    if constexpr (Law::has_history) plane_history = history + w * particle_count;
    if (takes_dense_loop(plane, Law::has_history, particle_material_count)) {
      if (at[w].forces_in_update_pass) {
        dense_overlap_stats(plane, at[w], k, first, last, stats);
      } else {
        dense_wall_forces(laws, plane, at[w], k, plane_history, timestep, first, last, out, stats);
      }
      continue;
    }
    if (at[w].dense_springs) {
      dense_wall_forces(laws, plane, at[w], k, plane_history, timestep, first, last, out, stats);
      continue;
    }
    if (at[w].candidates != nullptr) {
      for (const std::uint32_t* c = at[w].candidates; c != at[w].candidates_end; ++c) {
        plane_contact(laws, wall_material_count, plane, at[w], k, plane_history, timestep, *c, out, stats);
      }
    } else {
      for (std::size_t i = first; i < last; ++i) {
        plane_contact(laws, wall_material_count, plane, at[w], k, plane_history, timestep, i, out, stats);
      }
    }
  }
}

// The same with every particle visited and the planes placed at `time`.
template <class Law>
void wall_forces(const Law* laws, std::size_t particle_material_count,
                 std::size_t wall_material_count, const Plane* planes,
                 std::size_t plane_count, double time, const contact::KinematicsView& k,
                 typename Law::State* history, std::size_t particle_count, double timestep,
                 std::size_t first, std::size_t last, const contact::ForceView& out,
                 contact::OverlapStats& stats) {
  std::vector<PlaneAt> at;
  for (std::size_t w = 0; w < plane_count; ++w) at.push_back(plane_at(planes[w], time));
  wall_forces(laws, particle_material_count, wall_material_count, planes, at.data(), plane_count, k,
              history, particle_count, timestep, first, last, out, stats);
}

}  // namespace shakebox::boundary
