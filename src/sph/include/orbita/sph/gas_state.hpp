#pragma once
// The SPH particle state, struct of arrays. Beyond the output fields of orbita::GasParticles it
// holds the solver's evolved and derived per-particle quantities. Arrays are permuted together
// into neighbour-tree order for memory locality (ids travel with the particles).
// The optional arrays (alpha, zeta, bin, tick_begin, tick_end) are empty when the run's physics
// does not use them, else of size(): resize() and permute() keep an empty one empty.
#include <cstdint>
#include <utility>
#include <vector>

#include "orbita/core/particles.hpp"

namespace orbita::sph {

struct GasState {
  std::vector<std::uint64_t> id;
  std::vector<double> x, y, z;     // position
  std::vector<double> vx, vy, vz;  // velocity
  std::vector<double> ax, ay, az;  // acceleration (hydro + external)
  std::vector<double> m, h, u;     // mass, smoothing length, specific internal energy
  std::vector<double> rho, P, cs;  // density, pressure, sound speed (derived)
  std::vector<double> omega;  // grad-h term Omega (Price 2012, eq. 30); 1 when h is not tied to rho
  std::vector<double> dudt, dhdt;  // energy equation and evolved-h rate
  std::vector<double> divv, divv_prev,
      vsig;  // velocity divergence, its previous value, max signal speed
  // Optional: the per-particle artificial-viscosity parameter, when a switch evolves it
  // (SphOptions::av_switch; set by the driver). Empty: every particle has SphOptions::alpha.
  std::vector<double> alpha;
  // Optional: the grad-h term zeta/Omega of softened self-gravity (grad_h.hpp), from the density
  // pass when SphOptions::gravity_zeta (which sizes it). Empty: no such term (zeta = 0).
  // Inactive particles keep their last value.
  std::vector<double> zeta;
  // Leapfrog work arrays: half-step velocity and energy.
  std::vector<double> vhx, vhy, vhz, uh;
  // Individual time steps (integrator.hpp). dt_stable: the particle's largest allowed step at
  // its last step end (Courant + force criteria, then the neighbour limiter); it is the only
  // timestep state that survives a block, so it is a named (checkpointed) array.
  std::vector<double> dt_stable;
  // 1 = the particle ends its (sub)step now: density() and forces() evaluate it. Set to all 1
  // with global steps; resize() fills 1. Permuted with the rest, not checkpointed (after every
  // Integrator::step all particles are synchronised and active).
  std::vector<std::uint8_t> active;
  // Optional, individual time steps only (sized by the driver at each block start; empty with
  // global steps): the timestep bin within the current block of length T, the particle's step
  // being T / 2^bin, and the integer clock within a block (T = 2^max_bins ticks), the particle's
  // current step running from tick_begin to tick_end. Meaningless between Integrator::step calls.
  std::vector<std::uint8_t> bin;
  std::vector<std::uint64_t> tick_begin, tick_end;
  // Optional, runs on several ranks only (sim/distributed/halo.hpp), between a halo's arrival and
  // its removal within one evaluation: kHaloGhost | k for the k-th copy received from another
  // rank (a ghost: never active, read as a neighbour only), k < kHaloGhost for an own particle
  // that is the k-th one sent, kHaloNone for the rest. Empty otherwise.
  static constexpr std::uint32_t kHaloGhost = 0x80000000u, kHaloNone = 0xFFFFFFFFu;
  std::vector<std::uint32_t> halo;
  bool is_ghost(std::size_t i) const {
    return !halo.empty() && halo[i] != kHaloNone && (halo[i] & kHaloGhost) != 0;
  }

  std::size_t size() const { return m.size(); }
  // Resizes every array in use (the optional ones only when not empty); new elements are 0, and
  // active is 1.
  void resize(std::size_t n);
  // Reorders every array in use so that new index k holds old particle order[k], with one
  // temporary array at a time.
  void permute(const std::vector<std::uint32_t>& order);
  // Every double array in use with its name (the optional alpha and zeta only when not empty),
  // for permutation, checkpoints and tests (the integer arrays id, active, bin, tick_* are
  // permuted and resized too but are not listed here).
  std::vector<std::pair<const char*, std::vector<double>*>> named_arrays();
  std::vector<std::pair<const char*, const std::vector<double>*>> named_arrays() const;
  // The output-contract fields (positions, velocities, accelerations, m, h, rho, P, u) as a copy.
  GasParticles output_fields() const;
};

}  // namespace orbita::sph
