// The loops over particle pairs of a block of particles. First a branch-free pass over
// the block's Verlet-list entries picks those in contact (most entries are only within
// the skin, and a branch per entry would be mispredicted half the time); then the contact
// law (inlined, one per material pair) runs on those alone. Each particle accumulates
// only its own force and torque, in an order fixed by the list, so the sums do not
// depend on how particles are shared among threads.
//
// pair_forces evaluates every entry, both (i, j) and (j, i): laws with a spring keep one
// per entry. pair_forces_once, for laws without history, tests and evaluates each pair
// once, from its upper entry (see VerletList), and hands the lower sphere's share to its
// mirror entry.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/kinematics_view.hpp"
#include "shakebox/contact/law.hpp"
#include "shakebox/contact/pair_scratch.hpp"
#include "shakebox/core/box.hpp"
#include "shakebox/neighbor/verlet_list.hpp"

namespace shakebox::contact {

// Entries e in [first, last) with overlapping spheres, written to touching; returns their
// number. Minimum images only along the box's periodic axes (one loop per combination).
std::size_t touching_entries(const double* __restrict x, const double* __restrict y,
                             const double* __restrict z, const double* __restrict radius,
                             const std::uint32_t* __restrict owner,
                             const std::uint32_t* __restrict neighbor, const core::Box& box,
                             std::size_t first, std::size_t last,
                             std::uint32_t* __restrict touching) noexcept;

// Positions u0 .. u1 of the list's upper entries in contact, written to touching (their
// number returned); flags[u - u0] says for each whether it touches.
std::size_t touching_upper(const double* __restrict x, const double* __restrict y,
                           const double* __restrict z, const double* __restrict radius,
                           const neighbor::VerletList& list, const core::Box& box, std::size_t u0,
                           std::size_t u1, std::uint8_t* __restrict flags,
                           std::uint32_t* __restrict touching) noexcept;

// The same over the selected positions near[0 .. count) only (select_near), whose flags
// it writes; the others' flags stay as the selection left them, zero.
std::size_t touching_upper_near(const double* __restrict x, const double* __restrict y,
                                const double* __restrict z, const double* __restrict radius,
                                const neighbor::VerletList& list, const core::Box& box, std::size_t u0,
                                const std::uint32_t* __restrict near, std::size_t count,
                                std::uint8_t* __restrict flags, std::uint32_t* __restrict touching) noexcept;

// Selects the entries of rows [first, last) whose pair's gap at the list build
// (VerletList::measure_gaps) is at most threshold, upper ones into scratch.near and lower
// ones into scratch.near_lower, and zeroes the block's flags. A pair whose gap exceeds the
// largest relative displacement since the build cannot touch: its test would say so, so
// the selection changes no result.
void select_near(const neighbor::VerletList& list, std::size_t first, std::size_t last, double threshold,
                 std::int64_t build, PairScratch& scratch);

// Positions l0 .. l1 of the lower entries of rows [first, last) in contact: for partners
// in [first, last) from the flags touching_upper left for their upper entries (u0: the
// position of the rows' first upper entry), else tested.
std::size_t touching_lower(const double* __restrict x, const double* __restrict y,
                           const double* __restrict z, const double* __restrict radius,
                           const neighbor::VerletList& list, const core::Box& box, std::size_t first,
                           std::size_t last, std::size_t l0, std::size_t l1,
                           const std::uint8_t* __restrict flags, std::size_t u0,
                           std::uint32_t* __restrict touching) noexcept;

// The same over the selected lower positions near[0 .. count) only (select_near).
std::size_t touching_lower_near(const double* __restrict x, const double* __restrict y,
                                const double* __restrict z, const double* __restrict radius,
                                const neighbor::VerletList& list, const core::Box& box, std::size_t first,
                                std::size_t last, const std::uint32_t* __restrict near, std::size_t count,
                                const std::uint8_t* __restrict flags, std::size_t u0,
                                std::uint32_t* __restrict touching) noexcept;

inline void clear_forces(const ForceView& out, std::size_t first, std::size_t last) noexcept {
  for (std::size_t i = first; i < last; ++i) {
    out.fx[i] = 0.0;
    out.fy[i] = 0.0;
    out.fz[i] = 0.0;
    out.tx[i] = 0.0;
    out.ty[i] = 0.0;
    out.tz[i] = 0.0;
  }
}

// The contact of spheres i and j seen from i (minimum image). Forced inline: GCC kept
// it as a call in both kernels (2 % of a step with stripes).
[[gnu::always_inline]] inline ContactGeometry pair_geometry_of(const KinematicsView& k, const core::Box& box,
                                                              std::size_t i, std::size_t j,
                                                              double timestep) noexcept {
  const Vec3 d{box.minimum_image(k.x[i] - k.x[j], 0), box.minimum_image(k.y[i] - k.y[j], 1),
               box.minimum_image(k.z[i] - k.z[j], 2)};
  const double distance = std::sqrt(dot(d, d));
  return pair_geometry(d, distance, k.radius[i], k.radius[j], {k.vx[i], k.vy[i], k.vz[i]},
                       {k.vx[j], k.vy[j], k.vz[j]}, {k.wx[i], k.wy[i], k.wz[i]}, {k.wx[j], k.wy[j], k.wz[j]},
                       timestep);
}

// Sets the block's forces and torques to the sum of its pair contacts, or adds that sum
// to them (accumulate: the update pass left them at zero). touching is scratch space,
// grown only when the list grows.
template <class Law>
void pair_forces(const Law* laws, std::size_t material_count, const KinematicsView& k,
                 const core::Box& box, const neighbor::VerletList& list,
                 typename Law::State* history, double timestep, std::size_t first,
                 std::size_t last, std::vector<std::uint32_t>& touching, const ForceView& out,
                 OverlapStats& stats, bool accumulate = false) {
  if (!accumulate) clear_forces(out, first, last);
  if (first >= last) return;
  const std::size_t e0 = list.begin(first), e1 = list.end(last - 1);
  if (touching.size() < e1 - e0) touching.resize(e1 - e0);
  const std::size_t count = touching_entries(k.x, k.y, k.z, k.radius, list.owner_data(), list.neighbor_data(),
                                             box, e0, e1, touching.data());
  if constexpr (Law::has_history) {
    // A spring lives only while its contact does.
    std::size_t c = 0;
    for (std::size_t e = e0; e < e1; ++e) {
      if (c < count && touching[c] == e) ++c; else history[e] = {};
    }
  }
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t e = touching[c];
    const std::size_t i = list.owner(e);
    const std::size_t j = list.neighbor(e);
    const ContactGeometry g = pair_geometry_of(k, box, i, j, timestep);
    typename Law::State scratch{};
    typename Law::State& state = [&]() -> typename Law::State& {
      if constexpr (Law::has_history) return history[e]; else return scratch;
    }();
    const ContactForce f =
        laws[static_cast<std::size_t>(k.material[i]) * material_count + static_cast<std::size_t>(k.material[j])]
            .evaluate(g, state);
    out.add(i, f.force, f.torque);
    stats.include(g.overlap, k.radius[i] < k.radius[j] ? k.radius[i] : k.radius[j]);
  }
}

// The same for laws without history, each pair evaluated once, in two parts: the
// shares of the block's pairs, then their sums onto the forces of any range of the
// block's particles (the whole block, or chunk by chunk in the update pass, each
// chunk's forces then staying in the core's nearest cache). shares has one slot per list
// entry, shared by the threads, each writing only its own rows' slots; the flags are the
// thread's own (PairScratch::upper_flags). Sphere i sums its upper entries' shares, then
// its lower entries', in row order: the same order whatever the blocks, and every share
// comes from the one evaluation loop below, so the sums are bit-identical for any thread
// count.
// reach: how far the spheres may have come closer since the list build; with a finite
// one only the entries that may touch are tested (select_near), the same result.
template <class Law>
void pair_shares_once(const Law* laws, std::size_t material_count, const KinematicsView& k,
                      const core::Box& box, const neighbor::VerletList& list, double timestep,
                      std::size_t first, std::size_t last, PairShare* shares, PairScratch& scratch,
                      OverlapStats& stats, const ListReach& reach = {}) {
  scratch.upper_count = scratch.lower_count = 0;
  if (first >= last) return;
  const std::size_t u0 = list.upper_begin(first), u1 = list.upper_begin(last);
  const std::size_t l0 = list.lower_begin(first), l1 = list.lower_begin(last);
  if (scratch.upper_touching.size() < u1 - u0) scratch.upper_touching.resize(u1 - u0);
  if (scratch.lower_touching.size() < l1 - l0) scratch.lower_touching.resize(l1 - l0);
  if (scratch.upper_flags.size() < u1 - u0) scratch.upper_flags.resize(u1 - u0);
  std::uint8_t* flags = scratch.upper_flags.data();
  std::size_t nu = 0, nl = 0;
  if (reach.reach < std::numeric_limits<double>::infinity()) {
    if (scratch.near_build != reach.build || scratch.near_first != first || scratch.near_last != last ||
        reach.reach > scratch.near_threshold) {
      select_near(list, first, last, reach.reach + reach.slack, reach.build, scratch);
    }
    nu = touching_upper_near(k.x, k.y, k.z, k.radius, list, box, u0, scratch.near.data(), scratch.near_count,
                             flags, scratch.upper_touching.data());
    nl = touching_lower_near(k.x, k.y, k.z, k.radius, list, box, first, last, scratch.near_lower.data(),
                             scratch.near_lower_count, flags, u0, scratch.lower_touching.data());
  } else {
    nu = touching_upper(k.x, k.y, k.z, k.radius, list, box, u0, u1, flags, scratch.upper_touching.data());
    nl = touching_lower(k.x, k.y, k.z, k.radius, list, box, first, last, l0, l1, flags, u0,
                        scratch.lower_touching.data());
    scratch.near_build = -1;  // every flag written: a selection must start again
  }
  scratch.upper_count = nu;
  scratch.lower_count = nl;
  // The pairs to evaluate, each from its upper entry, with where its two shares go:
  // the block's touching upper entries (j's share to the mirror, if j is in the block),
  // and for each touching lower entry whose partner is outside the block, that partner's
  // upper entry (in another thread's rows; only this block's sphere's share is kept).
  const neighbor::ListHalf& upper = list.upper();
  const neighbor::ListHalf& lower = list.lower();
  scratch.evaluated.clear();
  for (std::size_t c = 0; c < nu; ++c) {
    const std::uint32_t u = scratch.upper_touching[c];
    const std::uint32_t j = upper.neighbor[u];
    const std::uint32_t share_j = j >= first && j < last ? upper.other[u] : PairScratch::kNone;
    scratch.evaluated.push_back({u, upper.entry[u], share_j});
  }
  for (std::size_t c = 0; c < nl; ++c) {
    const std::uint32_t l = scratch.lower_touching[c];
    if (lower.neighbor[l] < first || lower.neighbor[l] >= last) {
      scratch.evaluated.push_back({lower.other[l], PairScratch::kNone, lower.entry[l]});
    }
  }
  for (const auto& pair : scratch.evaluated) {
    const std::size_t i = upper.owner[pair.upper];
    const std::size_t j = upper.neighbor[pair.upper];
    const ContactGeometry g = pair_geometry_of(k, box, i, j, timestep);
    const PairContactForce f =
        laws[static_cast<std::size_t>(k.material[i]) * material_count + static_cast<std::size_t>(k.material[j])]
            .evaluate_pair(g);
    if (pair.share_i != PairScratch::kNone) shares[pair.share_i] = {f.force, f.torque_i};
    if (pair.share_j != PairScratch::kNone) shares[pair.share_j] = {-f.force, f.torque_j};
    stats.include(g.overlap, k.radius[i] < k.radius[j] ? k.radius[i] : k.radius[j]);
  }
}

// Adds the shares pair_shares_once found to the forces of particles [first, last), a
// range of its block.
void add_pair_shares(const neighbor::VerletList& list, const PairShare* shares, const PairScratch& scratch,
                     std::size_t first, std::size_t last, const ForceView& out) noexcept;

template <class Law>
void pair_forces_once(const Law* laws, std::size_t material_count, const KinematicsView& k,
                      const core::Box& box, const neighbor::VerletList& list, double timestep,
                      std::size_t first, std::size_t last, PairShare* shares, PairScratch& scratch,
                      const ForceView& out, OverlapStats& stats, bool accumulate, const ListReach& reach = {}) {
  if (!accumulate) clear_forces(out, first, last);
  pair_shares_once(laws, material_count, k, box, list, timestep, first, last, shares, scratch, stats, reach);
  if (first < last) add_pair_shares(list, shares, scratch, first, last, out);
}

}  // namespace shakebox::contact
