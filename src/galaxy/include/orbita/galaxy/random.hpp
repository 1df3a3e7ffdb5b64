#pragma once
// Reproducible random numbers for the initial conditions: std::mt19937_64 (fully specified by the
// standard) with the distributions written out here, so that a seed gives the same particles
// with every standard library (std::uniform_real_distribution and std::normal_distribution are
// implementation-defined).
#include <cstdint>
#include <random>

#include "orbita/core/vec3.hpp"

namespace orbita::galaxy {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Uniform on [0, 1): the top 53 bits of one 64-bit draw.
  double uniform();
  // Uniform on (0, 1]: safe under a logarithm.
  double uniform_open0() { return 1.0 - uniform(); }
  // Standard normal by the Box-Muller transform (Box & Muller 1958); the second value is cached.
  double normal();
  // Uniform direction on the unit sphere (cos theta uniform on [-1, 1], phi on [0, 2 pi)).
  Vec3 direction();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace orbita::galaxy
