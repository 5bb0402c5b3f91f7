#include "shakebox/core/particle_array.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <set>

#include "shakebox/core/particles.hpp"

namespace shakebox {
namespace {

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

// The vectorised loops and the stagger both count in cache lines.
TEST(ParticleArray, ElementsStartOnACacheLine) {
  for (std::size_t n : {1u, 7u, 4000u, 300000u}) {
    core::ParticleArray<double> a(n, 1.0);
    EXPECT_EQ(address(a.data()) % 64, 0u) << n;
  }
}

// What the stagger is for: the update pass streams every array of a large system at
// once, and arrays whose i-th elements share their address bits below 4 KiB fall into
// one set of the L1 cache (8 ways), evicting each other. Large arrays come from mmap,
// page-aligned, so without the stagger all of them would start at the same offset.
TEST(ParticleArray, LargeArraysOfOneStoreStartInDifferentCacheSets) {
  core::Particles p;
  p.resize(256000);
  std::set<std::uintptr_t> offsets;
  for (const auto* a : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.fx, &p.fy, &p.fz,
                        &p.tx, &p.ty, &p.tz, &p.radius, &p.inv_mass, &p.inv_inertia}) {
    offsets.insert(address(a->data()) % 4096);
  }
  EXPECT_EQ(offsets.size(), 18u);
}

// Copies, moves, swaps and reallocation keep the values and free what they allocated
// (a wrong block start in deallocate would corrupt the heap here).
TEST(ParticleArray, BehavesAsAVector) {
  core::ParticleArray<double> a(1000);
  std::iota(a.begin(), a.end(), 0.0);
  core::ParticleArray<double> b = a;
  core::ParticleArray<double> c(10, -1.0);
  c.swap(b);
  EXPECT_EQ(c, a);
  EXPECT_EQ(b.size(), 10u);
  for (int k = 0; k < 20; ++k) c.push_back(static_cast<double>(1000 + k));
  c.resize(200000, 5.0);
  EXPECT_EQ(c[999], 999.0);
  EXPECT_EQ(c[1019], 1019.0);
  EXPECT_EQ(c.back(), 5.0);
  core::ParticleArray<double> d = std::move(c);
  EXPECT_EQ(d.size(), 200000u);
  EXPECT_EQ(address(d.data()) % 64, 0u);
}

}  // namespace
}  // namespace shakebox
