#include "shakebox/contact/pair_kernel.hpp"

namespace shakebox::contact {

std::size_t touching_entries(const double* __restrict x, const double* __restrict y,
                             const double* __restrict z, const double* __restrict radius,
                             const std::uint32_t* __restrict owner,
                             const std::uint32_t* __restrict neighbor, const core::Box& box,
                             std::size_t first, std::size_t last,
                             std::uint32_t* __restrict touching) noexcept {
  double len[3], inv[3];
  for (int a = 0; a < 3; ++a) {
    len[a] = box.periodic[a] ? box.length[a] : 0.0;
    inv[a] = box.periodic[a] ? 1.0 / box.length[a] : 0.0;
  }
  std::size_t count = 0;
  for (std::size_t e = first; e < last; ++e) {
    const std::uint32_t i = owner[e], j = neighbor[e];
    double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
    dx -= len[0] * std::nearbyint(dx * inv[0]);
    dy -= len[1] * std::nearbyint(dy * inv[1]);
    dz -= len[2] * std::nearbyint(dz * inv[2]);
    const double range = radius[i] + radius[j];
    touching[count] = static_cast<std::uint32_t>(e);
    count += dx * dx + dy * dy + dz * dz < range * range ? 1 : 0;
  }
  return count;
}

}  // namespace shakebox::contact
