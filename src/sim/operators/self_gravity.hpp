#pragma once
// Self-gravity of the gas and the collisionless particles: Barnes-Hut tree or direct summation
// over one set of sources (gas softened by its h, collisionless particles by their eps, both
// with the SPH kernel), with the grad-h term zeta/Omega of Price & Monaghan (2007, MNRAS 374,
// 1347, eqs. 26-28) for the gas where h is tied to rho (adaptive h), so that the softened force
// is the exact gradient of the potential energy as h adapts. The potential energy is computed
// on request (output times), not in every force evaluation:
//   W = 1/2 sum_i m_i phi_i   (phi including the kernel self term),
// and the collisionless particles' Potentials with it.
// On several ranks (`comm`, self_gravity_ranks.cpp) each rank walks a tree for its own particles
// only. With [gravity] across_ranks = "replicated" the sources are every rank's gas, gathered in
// rank order, and the tree is built over all of them on every rank (48 B per particle of the
// whole run on each rank): the forces are those of one rank (the same tree when no two
// particles tie). With "essential" each rank's sources are its own gas and what the other
// ranks' trees export to the boxes of its targets (gravity/essential.hpp): the forces of one
// rank to the tree's accuracy.
#include <vector>

#include "orbita/core/comm.hpp"
#include "orbita/core/timer.hpp"
#include "orbita/gravity/view.hpp"
#include "orbita/sim/gas_physics.hpp"
#include "orbita/sim/operator.hpp"

namespace orbita::sim {

// Whether self-gravity takes the grad-h term (adaptive h, kernel softening): then the hydro's
// density pass must compute it (SphOptions::gravity_zeta).
bool wants_gravity_zeta(const GravityOptions& g, const sph::SphOptions& so);

class SelfGravity final : public Operator {
 public:
  // `gas` is the driver's (the collisionless solve reads it); `coll` its collisionless
  // particles (may be null or empty). The grad-h factors are the gas array zeta, checkpointed
  // with the gas: nothing of its own to save.
  SelfGravity(const GravityOptions& g, const sph::SphOptions& so, const sph::GasState& gas,
              CollisionlessSet* coll, PhaseTimers& timers, const par::Comm* comm = nullptr);
  const char* name() const override { return "self-gravity"; }
  void accelerate(sph::GasState& gas) override;
  void accelerate(CollisionlessSet& c) override;
  void add_potential(const sph::GasState& gas, Conserved& c) const override;
  std::string ranks_summary() const override;

 private:
  bool with_collisionless() const { return coll_ && !coll_->empty(); }
  bool distributed() const { return comm_ && comm_->size() > 1; }
  // Several ranks, replicated: every rank's gas in rank order (this rank's from offset_).
  gravity::GasView gathered_sources(const sph::GasState& gas,
                                    const std::vector<double>* zeta) const;
  // Several ranks, essential: this rank's gas, then what the other ranks export to the boxes of
  // its active targets (all when `active` is null), in rank order.
  gravity::GasView essential_sources(const sph::GasState& gas, const std::vector<double>* zeta,
                                     const std::uint8_t* active) const;
  // Sources: the gas, then the collisionless particles (copied into src_ when there are any).
  gravity::GasView sources(const sph::GasState& gas, const std::vector<double>* zeta,
                           const std::uint8_t* active) const;
  void solve(const gravity::GasView& v, const gravity::GasOutput& out) const;

  GravityOptions opt_;
  bool grad_h_;  // the grad-h term, from the density pass (wants_gravity_zeta)
  const sph::GasState& gas_;
  CollisionlessSet* coll_;
  PhaseTimers& timers_;
  // Scratch in the gas order of the last call: accelerate(gas) fills it, accelerate(coll) reads
  // the collisionless part; add_potential() reuses it for the accelerations it does not need.
  mutable std::vector<double> gx_, gy_, gz_;
  // Joined sources and targets (gas + collisionless): positions, masses, softenings, zeta, mask.
  mutable std::vector<double> sx_, sy_, sz_, sm_, sh_, szeta_;
  std::vector<std::uint8_t> mask_;
  double self_phi0_ = 0;  // phi(0, h) h of the softening kernel (the self term of a unit mass)
  const par::Comm* comm_ = nullptr;
  mutable std::size_t offset_ = 0;
  // The index of the first collisionless source (after all the gas the sources hold).
  mutable std::size_t coll_offset_ = 0;
  // Several ranks: the collisionless particles are the same on every rank (replicated, like the
  // bodies); each rank solves its contiguous share [first, last) of a list of them (the active
  // ones for the accelerations, all for the potentials), and the shares' results are gathered
  // in rank order, so every rank ends with every value.
  std::pair<std::size_t, std::size_t> share(std::size_t n) const;
  void gather_coll(std::vector<double>& a, std::size_t at,
                   const std::vector<std::uint32_t>* list) const;
  std::vector<std::uint32_t> coll_active_;  // accelerate(gas): the active ones, in index order
  // Several ranks, essential: summed over the run's tree builds (forces and potentials; this rank).
  struct Imports {
    double evaluations = 0, sources = 0, others = 0;  // imported; the other ranks' particles
  };
  mutable Imports imports_;
};

}  // namespace orbita::sim
