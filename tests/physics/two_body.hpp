// Small set-ups of the engine for tests against theory: a few spheres in a box with the
// tray's floor, the thesis' material unless changed.
#pragma once

#include <numbers>
#include <vector>

#include "shakebox/sim/simulation.hpp"

namespace shakebox::test {

inline double sphere_mass(double r, double density = 2500.0) {
  return density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

struct Setup {
  core::Particles particles;
  core::Box box;
  std::vector<boundary::Plane> planes;
  sim::ContactSetup contacts;
  sim::Settings settings;

  Setup() {
    box.length = {0.05, 0.05, 0.05};
    box.periodic = {true, true, false};
    planes.push_back({"floor", {0, 0, 0}, {0, 0, 1}, boundary::Motion{}, 0});
    settings.threads = 1;
  }
  std::size_t add(double x, double y, double z, double r, double vx = 0.0) {
    const auto i = particles.add_sphere(x, y, z, r, contacts.particle_materials[0].density);
    particles.vx[i] = vx;
    return i;
  }
  [[nodiscard]] sim::Simulation build() const {
    return sim::Simulation(particles, box, planes, contacts, settings);
  }
};

}  // namespace shakebox::test
