#pragma once
// The SPH hydrodynamics operator: neighbour tree, density/smoothing length and forces.
// Kernel and dimension are compile-time inside (hydro_impl.hpp); this is the runtime interface.
#include <cstdint>
#include <memory>
#include <vector>

#include "orbita/core/timer.hpp"
#include "orbita/sph/box.hpp"
#include "orbita/sph/gas_state.hpp"
#include "orbita/sph/options.hpp"

namespace orbita::sph {

class Hydro {
 public:
  virtual ~Hydro() = default;
  // Rebuilds the neighbour tree over all particles, permutes `s` into tree order (ids and the
  // integer arrays travel along), then for the ACTIVE particles (s.active[i] == 1; all of them
  // when s.active has the wrong size, which is then refilled with 1) sets h (per h_mode), rho,
  // Omega, and P, cs (and u for barotropic EOS) from the equation of state. Leaves without
  // active particles are skipped; neighbours are read at their current (drifted) positions.
  virtual void density(GasState& s) = 0;
  // The tree of density() alone (s permuted into its order), for limit_timesteps() over a state
  // whose particles changed since the last density() (a halo of ghosts, on several ranks).
  virtual void index(GasState& s) = 0;
  // For the active particles: hydro accelerations ax, ay, az (overwritten), dudt, divv, vsig,
  // dhdt from the current positions, velocities vx, vy, vz, u of everyone (inactive particles
  // carry predicted v and u) and the density pass. Requires density() first.
  virtual void forces(GasState& s) = 0;
  // Saitoh & Makino (2009) limiter over the pairs of the last density() tree with at least one
  // active member (|r_ij| < R max(h_i, h_j)): cap[k] = min over such neighbours j of
  // factor * s.dt_stable[j], for every k that is active or a neighbour of an active particle;
  // INFINITY elsewhere. cap is resized to s.size().
  virtual void limit_timesteps(const GasState& s, double factor, std::vector<double>& cap) = 0;
  // The same caps gathered during the last forces() call when options().individual_timesteps
  // (empty otherwise), without a separate neighbour pass: from the neighbours' dt_stable as it
  // was during the force loop (an active neighbour's value of its previous step end) and, for
  // the neighbours of an active i, from min(dt_stable_i, its new hydro-only step).
  virtual const std::vector<double>& limiter_caps() const = 0;
  // Updates the per-particle viscosity parameter after a step of length dt (switch != none).
  virtual void update_viscosity(GasState& s, double dt) = 0;
  // The same for the active particles only, particle i with its own step dt[i].
  virtual void update_viscosity(GasState& s, const std::vector<double>& dt) = 0;
  // Largest stable global step: min over particles of the Courant and force criteria.
  virtual double timestep(const GasState& s) const = 0;
  // Per particle: dt[i] = its Courant and force criterion (resized to s.size()).
  virtual void particle_timesteps(const GasState& s, std::vector<double>& dt) const = 0;

  // Pair interactions of the last forces() call (|r_ij| < R max(h_i, h_j), i != j counted once
  // per ordered pair) and of the last density() call (including Newton-Raphson iterations).
  virtual std::uint64_t force_interactions() const = 0;
  virtual std::uint64_t density_interactions() const = 0;
  virtual PhaseTimers& timers() = 0;
  virtual const PhaseTimers& timers() const = 0;
  virtual const SphOptions& options() const = 0;
  virtual const Box& box() const = 0;
  // The kernel's support in units of h (2 for the cubic spline).
  virtual double support_radius() const = 0;
  // Global-h mode: the current common smoothing length.
  virtual double global_h() const = 0;
  virtual void set_global_h(double h) = 0;
};

std::unique_ptr<Hydro> make_hydro(const SphOptions& options, const Box& box);

}  // namespace orbita::sph
