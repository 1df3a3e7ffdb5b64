#pragma once
// External potentials (gravity/mass_model.hpp) acting on the gas and the collisionless particles.
#include "orbita/gravity/mass_model.hpp"
#include "orbita/sim/operator.hpp"

namespace orbita::sim {

class ExternalOperator final : public Operator {
 public:
  // `coll` (may be null) is the driver's collisionless set: its potential energy and its
  // particles' Potentials include the external part. `count_coll_energy` false: their energy is
  // counted by another rank (on several ranks every rank holds them all; rank 0 counts them).
  ExternalOperator(gravity::CompositeModel m, CollisionlessSet* coll, bool count_coll_energy = true)
      : m_(std::move(m)), coll_(coll), count_coll_energy_(count_coll_energy) {}
  const char* name() const override { return "external"; }
  void accelerate(sph::GasState& g) override;
  void accelerate(CollisionlessSet& c) override;
  void add_potential(const sph::GasState& g, Conserved& c) const override;

 private:
  gravity::CompositeModel m_;
  CollisionlessSet* coll_;
  bool count_coll_energy_;
};

}  // namespace orbita::sim
