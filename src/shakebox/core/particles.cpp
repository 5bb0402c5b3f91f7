#include "shakebox/core/particles.hpp"

#include <numbers>

namespace shakebox::core {

namespace {
template <class Array>
void apply_order(Array& a, std::span<const std::size_t> order, Array& scratch) {
  scratch.resize(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = a[order[k]];
  a.swap(scratch);
}
}  // namespace

void Particles::resize(std::size_t n) {
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &inv_mass, &inv_inertia}) {
    a->resize(n, 0.0);
  }
  id.resize(n, 0);
  material.resize(n, 0);
}

std::size_t Particles::add_sphere(double px, double py, double pz, double r, double density,
                                  std::int32_t mat) {
  const std::size_t i = size();
  resize(i + 1);
  x[i] = px;
  y[i] = py;
  z[i] = pz;
  radius[i] = r;
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  inv_mass[i] = 1.0 / m;
  inv_inertia[i] = 1.0 / (0.4 * m * r * r);
  id[i] = static_cast<std::int64_t>(i);
  material[i] = mat;
  return i;
}

void Particles::permute(std::span<const std::size_t> order) {
  ParticleArray<double> scratch;
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &inv_mass, &inv_inertia}) {
    apply_order(*a, order, scratch);
  }
  std::vector<std::int64_t> scratch_id;
  apply_order(id, order, scratch_id);
  std::vector<std::int32_t> scratch_mat;
  apply_order(material, order, scratch_mat);
}

}  // namespace shakebox::core
