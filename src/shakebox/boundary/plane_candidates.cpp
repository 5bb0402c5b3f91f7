#include "shakebox/boundary/plane_candidates.hpp"

#include <algorithm>
#include <cmath>

namespace shakebox::boundary {

namespace {

// How far a plane has moved along its normal's direction: zero, exactly, for one moving
// within itself (so the floor and side walls are decided as they always were).
core::Vec3 normal_shift(const boundary::Plane& plane, double time) noexcept {
  if (dot(plane.motion.direction, plane.normal) == 0.0) return {0.0, 0.0, 0.0};
  return plane.motion.direction * plane.motion.displacement(time);
}

}  // namespace

bool PlaneCandidates::can_track(const boundary::Plane& plane) noexcept {
  using Kind = boundary::Motion::Kind;
  if (plane.motion.kind == Kind::Fixed || plane.motion.kind == Kind::Sinusoidal ||
      plane.motion.kind == Kind::Schedule) {
    return true;
  }
  return dot(plane.motion.direction, plane.normal) == 0.0;
}

void PlaneCandidates::build(const boundary::Plane* planes, std::size_t plane_count,
                            const std::vector<bool>& tracked, const double* x, const double* y,
                            const double* z, const double* radius, std::size_t n, double skin, double time) {
  collect(planes, plane_count, tracked, x, y, z, radius, 0, n, skin, time, whole_);
  const CandidateBlock* const one[] = {&whole_};
  gather(planes, plane_count, tracked, one, skin, time);
}

void PlaneCandidates::collect(const boundary::Plane* planes, std::size_t plane_count,
                              const std::vector<bool>& tracked, const double* x, const double* y,
                              const double* z, const double* radius, std::size_t first, std::size_t last,
                              double skin, double time, CandidateBlock& out) {
  out.of.resize(plane_count);
  for (std::size_t w = 0; w < plane_count; ++w) {
    std::vector<std::uint32_t>& c = out.of[w];
    c.clear();
    if (w >= tracked.size() || !tracked[w]) continue;
    const core::Vec3 o = planes[w].origin + normal_shift(planes[w], time), nn = planes[w].normal;
    for (std::size_t i = first; i < last; ++i) {
      const double height = (x[i] - o.x) * nn.x + (y[i] - o.y) * nn.y + (z[i] - o.z) * nn.z;
      if (height < radius[i] + skin) c.push_back(static_cast<std::uint32_t>(i));
    }
  }
}

void PlaneCandidates::gather(const boundary::Plane* planes, std::size_t plane_count,
                             const std::vector<bool>& tracked, std::span<const CandidateBlock* const> blocks,
                             double skin, double time) {
  lists_.resize(plane_count);
  tracked_ = tracked;
  tracked_.resize(plane_count, false);
  normals_.resize(plane_count);
  shifts_.resize(plane_count);
  skin_ = skin;
  for (std::size_t w = 0; w < plane_count; ++w) {
    normals_[w] = planes[w].normal;
    shifts_[w] = normal_shift(planes[w], time);
    std::vector<std::uint32_t>& list = lists_[w];
    list.clear();
    for (const CandidateBlock* b : blocks) list.insert(list.end(), b->of[w].begin(), b->of[w].end());
  }
}

bool PlaneCandidates::exhausted(const neighbor::DisplacementBounds& moved, const boundary::Plane* planes,
                                double time) const noexcept {
  if (moved.hi[0] < moved.lo[0]) return false;  // nothing moved
  for (std::size_t w = 0; w < tracked_.size(); ++w) {
    if (!tracked_[w]) continue;
    const core::Vec3 nn = normals_[w];
    // The plane's own displacement since the build; a sphere's approach to it is its
    // displacement less the plane's.
    const core::Vec3 s = normal_shift(planes[w], time) - shifts_[w];
    const double shift[3] = {s.x, s.y, s.z};
    double reach[3];
    for (int a = 0; a < 3; ++a) reach[a] = std::max(std::fabs(moved.lo[a] - shift[a]), std::fabs(moved.hi[a] - shift[a]));
    // The largest displacement relative to the plane along its normal any sphere can have.
    const double along = std::fabs(nn.x) * reach[0] + std::fabs(nn.y) * reach[1] + std::fabs(nn.z) * reach[2];
    if (along >= skin_) return true;
  }
  return false;
}

}  // namespace shakebox::boundary
