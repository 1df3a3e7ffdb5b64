#pragma once
// An external potential acting on the gas (gravity/external.hpp).
#include "orbita/gravity/external.hpp"
#include "orbita/sim/operator.hpp"

namespace orbita::sim {

class ExternalOperator final : public Operator {
 public:
  explicit ExternalOperator(const gravity::ExternalPotential& p) : p_(p) {}
  const char* name() const override { return "external"; }
  void accelerate(sph::GasState& g) override {
    for (std::size_t i = 0; i < g.size(); ++i)
      if (g.active[i]) p_.accelerate(g.x[i], g.y[i], g.z[i], g.ax[i], g.ay[i], g.az[i]);
  }
  void add_potential(const sph::GasState& g, Conserved& c) const override {
    double E = 0;
    for (std::size_t i = 0; i < g.size(); ++i) E += p_.energy(g.m[i], g.x[i], g.y[i], g.z[i]);
    c.potential += E;
  }

 private:
  gravity::ExternalPotential p_;
};

}  // namespace orbita::sim
