// The Coupling hook: forces added by outside physics enter the leapfrog exactly like the
// built-in external field, and kick/drift are called in KDK order.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "orbita/sph/simulation.hpp"

namespace orbita::sph {
namespace {

class HarmonicCoupling final : public Coupling {
 public:
  explicit HarmonicCoupling(double nu) : nu2_(nu * nu) {}
  void add_forces(GasState& g) override {
    for (std::size_t i = 0; i < g.size(); ++i) g.ax[i] -= nu2_ * g.x[i];
  }
  void kick(double) override { log += "k"; }
  void drift(double) override { log += "d"; }
  double potential_energy(const GasState& g) const override {
    double E = 0;
    for (std::size_t i = 0; i < g.size(); ++i) E += 0.5 * nu2_ * g.m[i] * g.x[i] * g.x[i];
    return E;
  }
  std::string log;

 private:
  double nu2_;
};

TEST(Coupling, ExternalForceThroughTheHookMatchesTheBuiltInField) {
  // Same toy star, once with [external] harmonic and once with the field supplied by a Coupling.
  // The arithmetic is the same; the only difference is that attaching the coupling re-solves h
  // once more (Newton-Raphson stops within 1e-6, so h may move by that much), so positions
  // agree to 1e-9 and energies to 1e-9 relative rather than bit for bit. Particles are matched
  // by id (the tree order may differ).
  SphOptions o;
  o.viscosity = false;
  o.eos.type = EosType::polytropic;
  o.eos.gamma = 2.0;
  o.eos.K = 0.25;
  o.external = ExternalType::harmonic;
  ToyStarParams p;
  p.n = 100;
  Simulation a(o, toy_star_setup(p, o));
  SphOptions o2 = o;
  o2.external = ExternalType::none;
  Simulation b(o2, toy_star_setup(p, o));
  HarmonicCoupling c(1.0);
  b.set_coupling(&c);
  ASSERT_NEAR(a.next_dt() / b.next_dt(), 1.0, 1e-9);
  for (int k = 0; k < 20; ++k) {
    a.step(1e9);
    b.step(1e9);
  }
  std::vector<double> xa(a.gas().size()), xb(b.gas().size());
  for (std::size_t i = 0; i < a.gas().size(); ++i) {
    xa[a.gas().id[i]] = a.gas().x[i];
    xb[b.gas().id[i]] = b.gas().x[i];
  }
  for (std::size_t i = 0; i < xa.size(); ++i) ASSERT_NEAR(xa[i], xb[i], 1e-9) << "id " << i;
  EXPECT_NEAR(a.conserved().total() / b.conserved().total(), 1.0, 1e-9);
  EXPECT_GT(b.conserved().potential, 0.0);
  std::string want;
  for (int k = 0; k < 20; ++k) want += "kdk";
  EXPECT_EQ(c.log, want);
}

}  // namespace
}  // namespace orbita::sph
