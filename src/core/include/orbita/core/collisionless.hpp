#pragma once
// Collisionless particles: dark matter (GADGET/SWIFT /PartType1) and stars (/PartType4). They feel
// and exert gravity only, through the same tree as the gas, softened by the SPH kernel with a
// softening length per particle (`eps`, the kernel's h: the force is Newtonian beyond the kernel's
// support, 2 eps for the cubic spline). Struct-of-arrays like the gas; ids are global.
#include <cstdint>
#include <string>
#include <vector>

#include "orbita/core/field.hpp"

namespace orbita {

enum class CollisionlessType { dark_matter, stars };

// The GADGET/SWIFT particle type number and group name of each type: 1 "PartType1", 4 "PartType4".
int gadget_type(CollisionlessType t);
const char* type_name(CollisionlessType t);  // "dark_matter", "stars"

struct CollisionlessParticles {
  std::vector<std::uint64_t> id;
  std::vector<double> x, y, z;
  std::vector<double> vx, vy, vz;
  std::vector<double> ax, ay, az;  // gravitational acceleration (tree + external)
  std::vector<double> m;           // mass
  std::vector<double> eps;         // softening length (kernel h)
  std::vector<double> phi;         // specific gravitational potential (output times)

  std::size_t size() const { return m.size(); }
  void resize(std::size_t n);
  // Appends particle i of `o`.
  void append(const CollisionlessParticles& o, std::size_t i);
  // Appends every particle of `o`.
  void append(const CollisionlessParticles& o);
  double total_mass() const;
  ParticleGroupView view(CollisionlessType t) const;
};

}  // namespace orbita
