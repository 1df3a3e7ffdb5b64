// The gas driver's operator interface: forces added by an operator enter the leapfrog exactly
// like the built-in external potential, and kick/drift are called in kick-drift-kick order.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sim {
namespace {

class HarmonicOperator final : public Operator {
 public:
  HarmonicOperator(double nu, std::string& log) : nu2_(nu * nu), log_(log) {}
  const char* name() const override { return "test harmonic"; }
  void accelerate(sph::GasState& g) override {
    for (std::size_t i = 0; i < g.size(); ++i) g.ax[i] -= nu2_ * g.x[i];
  }
  void kick(double) override { log_ += "k"; }
  void drift(double) override { log_ += "d"; }
  void add_potential(const sph::GasState& g, Conserved& c) const override {
    double E = 0;
    for (std::size_t i = 0; i < g.size(); ++i) E += 0.5 * nu2_ * g.m[i] * g.x[i] * g.x[i];
    c.potential += E;
  }

 private:
  double nu2_;
  std::string& log_;
};

TEST(Operator, ExternalForceThroughAnOperatorMatchesTheBuiltInPotential) {
  // The same toy star, once with [external] harmonic and once with the field supplied by an
  // operator of the test's: the same arithmetic in the same order, so the runs agree bit for
  // bit, and the operator sees one kick, one drift, one kick per step.
  sph::SphOptions o;
  o.viscosity = false;
  o.eos.type = sph::EosType::polytropic;
  o.eos.gamma = 2.0;
  o.eos.K = 0.25;
  sph::ToyStarParams p;
  p.n_particles = 100;
  GasPhysics builtin{o};
  builtin.external.parts = {gravity::HarmonicModel{1.0}};
  GasSystem a(builtin, sph::toy_star_setup(p, o));
  std::string log;
  std::vector<std::unique_ptr<Operator>> ops;
  ops.push_back(std::make_unique<HarmonicOperator>(1.0, log));
  GasSystem b(GasPhysics{o}, sph::toy_star_setup(p, o), {}, std::move(ops));
  ASSERT_EQ(a.next_dt(), b.next_dt());
  for (int k = 0; k < 20; ++k) {
    a.step(1e9);
    b.step(1e9);
  }
  ASSERT_EQ(a.gas().size(), b.gas().size());
  for (std::size_t i = 0; i < a.gas().size(); ++i) {
    ASSERT_EQ(a.gas().id[i], b.gas().id[i]);
    ASSERT_EQ(a.gas().x[i], b.gas().x[i]) << "particle " << i;
    ASSERT_EQ(a.gas().vx[i], b.gas().vx[i]) << "particle " << i;
  }
  EXPECT_NEAR(a.conserved().total() / b.conserved().total(), 1.0, 1e-14);
  EXPECT_GT(b.conserved().potential, 0.0);
  std::string want;
  for (int k = 0; k < 20; ++k) want += "kdk";
  EXPECT_EQ(log, want);
}

}  // namespace
}  // namespace orbita::sim
