#include "shakebox/contact/pair_kernel.hpp"

namespace shakebox::contact {

namespace {

// One loop per combination of periodic axes: a closed axis needs no minimum image, and
// the three image corrections were a third of the loop's arithmetic.
template <bool kPeriodicX, bool kPeriodicY, bool kPeriodicZ>
std::size_t touching_in(const double* __restrict x, const double* __restrict y,
                        const double* __restrict z, const double* __restrict radius,
                        const std::uint32_t* __restrict owner, const std::uint32_t* __restrict neighbor,
                        const double* len, std::size_t first, std::size_t last,
                        std::uint32_t* __restrict touching) noexcept {
  const double lx = len[0], ly = len[1], lz = len[2];
  const double inv_lx = 1.0 / lx, inv_ly = 1.0 / ly, inv_lz = 1.0 / lz;
  std::size_t count = 0;
  for (std::size_t e = first; e < last; ++e) {
    const std::uint32_t i = owner[e], j = neighbor[e];
    double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
    if constexpr (kPeriodicX) dx -= lx * std::nearbyint(dx * inv_lx);
    if constexpr (kPeriodicY) dy -= ly * std::nearbyint(dy * inv_ly);
    if constexpr (kPeriodicZ) dz -= lz * std::nearbyint(dz * inv_lz);
    const double range = radius[i] + radius[j];
    touching[count] = static_cast<std::uint32_t>(e);
    count += dx * dx + dy * dy + dz * dz < range * range ? 1 : 0;
  }
  return count;
}

}  // namespace

std::size_t touching_entries(const double* __restrict x, const double* __restrict y,
                             const double* __restrict z, const double* __restrict radius,
                             const std::uint32_t* __restrict owner,
                             const std::uint32_t* __restrict neighbor, const core::Box& box,
                             std::size_t first, std::size_t last,
                             std::uint32_t* __restrict touching) noexcept {
  return core::with_periodic_axes(box, [&]<bool kX, bool kY, bool kZ>() {
    return touching_in<kX, kY, kZ>(x, y, z, radius, owner, neighbor, box.length.data(), first, last, touching);
  });
}

}  // namespace shakebox::contact
