#pragma once
// Particle sets, struct-of-arrays, local to one process (an MPI rank later): ids are global, arrays
// hold only local particles, so a domain decomposition can move and add halo particles.
#include <cstdint>
#include <string>
#include <vector>

#include "orbita/core/field.hpp"
#include "orbita/core/vec3.hpp"

namespace orbita {

// Point masses: stars, planets, sinks and massless test particles (mass = 0).
struct PointMasses {
  std::vector<std::string> name;
  std::vector<std::uint64_t> id;
  std::vector<double> mass;
  std::vector<double> radius;  // physical radius for collisions; 0 = point
  std::vector<Vec3> pos;
  std::vector<Vec3> vel;
  std::vector<Vec3> acc;  // last computed acceleration (output only)

  std::size_t size() const { return mass.size(); }
  void add(std::string n, double m, double r, const Vec3& x, const Vec3& v);
  void remove(std::size_t i);
  std::size_t massive_count() const;
  ParticleGroupView view() const;
};

// SPH gas particles. The fields below are the output contract; solvers add work arrays of their
// own.
struct GasParticles {
  std::vector<std::uint64_t> id;
  std::vector<double> x, y, z;
  std::vector<double> vx, vy, vz;
  std::vector<double> ax, ay, az;
  std::vector<double> m;    // mass
  std::vector<double> h;    // smoothing length
  std::vector<double> rho;  // density
  std::vector<double> P;    // pressure
  std::vector<double> u;    // specific internal energy

  std::size_t size() const { return m.size(); }
  void resize(std::size_t n);
  Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  ParticleGroupView view() const;
};

}  // namespace orbita
