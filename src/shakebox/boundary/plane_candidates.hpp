// The particles a plane can reach before the next list build, found with the list. A
// plane that moves only within itself (the tray's side walls and floor, shaken along x)
// changes no sphere's height: a sphere farther than R + skin from it at the build must
// first move more than the skin along its normal. So a side wall is visited for the
// spheres near it, not for all 4000 at every step. A plane shaken along its normal (a
// closed tray's end walls) is tracked the same way with heights taken from where it
// stands at the build and its own displacement since then counted against the skin: the
// layer moves with the tray, so a wall and the spheres near it move nearly together and
// the list lasts. Planes moving without bound (a pushing block) are visited for every
// particle, as are planes the dense loop takes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shakebox/boundary/plane.hpp"
#include "shakebox/neighbor/verlet_list.hpp"

namespace shakebox::boundary {

// A block of spheres' candidates of every plane (PlaneCandidates::collect).
struct CandidateBlock {
  std::vector<std::vector<std::uint32_t>> of;  // per plane, ascending
};

class PlaneCandidates {
 public:
  // tracked[w]: whether plane w is visited through candidates (see can_track); x, y, z:
  // the positions of the build at `time` [s], i.e. those displacements are measured from.
  void build(const boundary::Plane* planes, std::size_t plane_count, const std::vector<bool>& tracked,
             const double* x, const double* y, const double* z, const double* radius,
             std::size_t n, double skin, double time);
  // build() in parts, so that threads share it: collect for blocks [first, last) covering
  // 0..n in order, in parallel; gather once, with the blocks in that order. On one thread,
  // while the others waited, the twin's four walls' candidates were 1 % of its two-thread step.
  static void collect(const boundary::Plane* planes, std::size_t plane_count, const std::vector<bool>& tracked,
                      const double* x, const double* y, const double* z, const double* radius,
                      std::size_t first, std::size_t last, double skin, double time, CandidateBlock& out);
  void gather(const boundary::Plane* planes, std::size_t plane_count, const std::vector<bool>& tracked,
              std::span<const CandidateBlock* const> blocks, double skin, double time);

  // At rest, moving within itself, or shaken (a bounded motion along any direction).
  [[nodiscard]] static bool can_track(const boundary::Plane& plane) noexcept;

  [[nodiscard]] bool tracked(std::size_t w) const noexcept { return w < tracked_.size() && tracked_[w]; }
  // Candidates of plane w, ascending.
  [[nodiscard]] const std::vector<std::uint32_t>& of(std::size_t w) const noexcept { return lists_[w]; }

  // Whether displacements bounded by `moved`, with the planes placed at `time`, may have
  // carried a sphere that is no candidate into a tracked plane's reach: then the list
  // must be rebuilt.
  [[nodiscard]] bool exhausted(const neighbor::DisplacementBounds& moved, const boundary::Plane* planes,
                               double time) const noexcept;

 private:
  std::vector<std::vector<std::uint32_t>> lists_;
  std::vector<bool> tracked_;
  std::vector<core::Vec3> normals_;
  std::vector<core::Vec3> shifts_;  // a plane moving along its normal: its displacement at the build [m]
  double skin_ = 0.0;
  CandidateBlock whole_;  // build()'s one block, reused: no allocation per build
};

}  // namespace shakebox::boundary
