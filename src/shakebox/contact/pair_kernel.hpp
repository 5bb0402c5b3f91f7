// The one loop over particle pairs of a block of particles. First a branch-free pass over
// the block's Verlet-list entries picks those in contact (most entries are only within
// the skin, and a branch per entry would be mispredicted half the time); then the contact
// law (inlined, one per material pair) runs on those alone. Each particle accumulates
// only its own force and torque, in list order, so the sums do not depend on how
// particles are shared among threads.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shakebox/contact/contact_geometry.hpp"
#include "shakebox/contact/kinematics_view.hpp"
#include "shakebox/contact/law.hpp"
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

// Sets the block's forces and torques to the sum of its pair contacts, or adds that sum
// to them (accumulate: the update pass left them at zero). touching is scratch space,
// grown only when the list grows.
template <class Law>
void pair_forces(const Law* laws, std::size_t material_count, const KinematicsView& k,
                 const core::Box& box, const neighbor::VerletList& list,
                 typename Law::State* history, double timestep, std::size_t first,
                 std::size_t last, std::vector<std::uint32_t>& touching, const ForceView& out,
                 OverlapStats& stats, bool accumulate = false) {
  if (!accumulate) {
    for (std::size_t i = first; i < last; ++i) {
      out.fx[i] = 0.0;
      out.fy[i] = 0.0;
      out.fz[i] = 0.0;
      out.tx[i] = 0.0;
      out.ty[i] = 0.0;
      out.tz[i] = 0.0;
    }
  }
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
    const Vec3 d{box.minimum_image(k.x[i] - k.x[j], 0), box.minimum_image(k.y[i] - k.y[j], 1),
                 box.minimum_image(k.z[i] - k.z[j], 2)};
    const double distance = std::sqrt(dot(d, d));
    const ContactGeometry g = pair_geometry(d, distance, k.radius[i], k.radius[j], {k.vx[i], k.vy[i], k.vz[i]},
                                            {k.vx[j], k.vy[j], k.vz[j]}, {k.wx[i], k.wy[i], k.wz[i]},
                                            {k.wx[j], k.wy[j], k.wz[j]}, timestep);
    typename Law::State scratch{};
    typename Law::State& state = [&]() -> typename Law::State& {
      if constexpr (Law::has_history) return history[e]; else return scratch;
    }();
    const ContactForce f =
        laws[static_cast<std::size_t>(k.material[i]) * material_count + static_cast<std::size_t>(k.material[j])]
            .evaluate(g, state);
    out.fx[i] += f.force.x;
    out.fy[i] += f.force.y;
    out.fz[i] += f.force.z;
    out.tx[i] += f.torque.x;
    out.ty[i] += f.torque.y;
    out.tz[i] += f.torque.z;
    stats.include(g.overlap, k.radius[i] < k.radius[j] ? k.radius[i] : k.radius[j]);
  }
}

}  // namespace shakebox::contact
