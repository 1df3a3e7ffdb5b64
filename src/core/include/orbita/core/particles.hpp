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

// The gas output view of any particle set with GasParticles' field names: GasParticles itself,
// and the solver's state lending its own arrays to a snapshot (no copy).
template <class G>
ParticleGroupView gas_view_of(const G& g) {
  ParticleGroupView v =
      moving_particles_view("gas", g.size(), g.id.data(), g.x, g.y, g.z, g.vx, g.vy, g.vz, g.m);
  v.fields.push_back(scalar_field(
      {"SmoothingLength", dim::length, "Smoothing length h (kernel support is a multiple of h)"},
      g.h));
  v.fields.push_back(
      scalar_field({"Density", dim::density, "SPH density sum_j m_j W(r_ij, h_i)"}, g.rho));
  v.fields.push_back(
      scalar_field({"Pressure", dim::pressure, "Pressure from the equation of state"}, g.P));
  v.fields.push_back(
      scalar_field({"InternalEnergy", dim::specific_energy, "Specific internal energy u"}, g.u));
  v.fields.push_back(
      vector_field({"Acceleration", dim::acceleration, "Total acceleration (hydro + gravity)"},
                   g.ax, g.ay, g.az));
  return v;
}

}  // namespace orbita
