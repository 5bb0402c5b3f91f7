// Bit-for-bit equality of two arrays of doubles: what "the same run" means in the
// determinism, resume and reader tests (== would call -0.0 and 0.0 equal and NaN unequal).
#pragma once

#include <cstring>
#include <vector>

namespace shakebox::test {

// Any allocators: a snapshot's arrays, or the particles' own (core::ParticleArray).
template <class A, class B>
bool same_bits(const std::vector<double, A>& a, const std::vector<double, B>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace shakebox::test
