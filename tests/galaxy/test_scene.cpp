// The [setup] reader of the galaxy setups and the analytic rotation curve of a scene.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "orbita/core/particle_budget.hpp"
#include "orbita/galaxy/rotation_curve.hpp"
#include "orbita/galaxy/setup.hpp"

namespace orbita::galaxy {
namespace {

// Makes the setup of a scene text and returns the problems Config::finish reports.
std::vector<std::string> problem_keys(const std::string& text) {
  Config cfg = Config::parse(text, "scene.toml");
  Section s = cfg.root().section("setup");
  sph::SphOptions o;
  make_galaxy_setup(sph::read_setup_type(s), s, o);
  try {
    cfg.finish();
  } catch (const ConfigErrors& e) {
    std::vector<std::string> keys;
    for (const auto& p : e.problems()) keys.push_back(p.key());
    return keys;
  }
  return {};
}

TEST(GalaxyScene, BadKeysAreReportedByName) {
  const std::string head = "[setup]\ntype = \"disc_galaxy\"\nn_particles = 3000\n";
  EXPECT_EQ(problem_keys(head + "disc_mass = -1.0\n"), std::vector<std::string>{"setup.disc_mass"});
  EXPECT_EQ(problem_keys(head + "gas_fraction = 1.5\n"),
            std::vector<std::string>{"setup.gas_fraction"});
  EXPECT_EQ(problem_keys(head + "halo = \"alive\"\n"), std::vector<std::string>{"setup.halo"});
  EXPECT_EQ(problem_keys(head + "particle_weight_bulge = 0.0\n"),
            std::vector<std::string>{"setup.n_particles"});
  EXPECT_EQ(problem_keys("[setup]\ntype = \"galaxy_merger\"\nn_particles = 3000\n"
                         "pericentre = 20.0\nseparation = 10.0\n"),
            std::vector<std::string>{"setup.separation"});
  EXPECT_TRUE(problem_keys(head + "halo = \"static\"\nhalo_profile = \"nfw\"\n").empty());
}

// A count whose run cannot fit in this machine's memory (500 B per particle) is refused at the
// key before anything is allocated; the fuzzer found 1e9 particles running out of memory.
TEST(GalaxyScene, CountPastTheMachineMemoryIsRefusedAtTheKey) {
  const double have = physical_memory_bytes();
  if (!(have > 0)) GTEST_SKIP() << "this system does not report its physical memory";
  const auto n = static_cast<std::int64_t>(std::min(1e9, 1.1 * have / 500.0));
  for (const char* type : {"hernquist_sphere", "disc_galaxy", "galaxy_merger"}) {
    const std::string text = fmt::format("[setup]\ntype = \"{}\"\nn_particles = {}\n", type, n);
    EXPECT_EQ(problem_keys(text), std::vector<std::string>{"setup.n_particles"}) << type;
  }
}

TEST(GalaxyScene, SpheresAndGalaxiesAreMade) {
  Config cfg = Config::parse("[setup]\ntype = \"plummer_sphere\"\nn_particles = 500\n", "s");
  Section s = cfg.root().section("setup");
  sph::SphOptions o;
  const GalaxySetup g = make_galaxy_setup(sph::read_setup_type(s), s, o);
  EXPECT_EQ(g.ic.dark_matter.size(), 500u);
  EXPECT_EQ(g.ic.gas.size(), 0u);
  EXPECT_NO_THROW(cfg.finish());
}

TEST(GalaxyScene, LiveNfwHaloGalaxy) {
  // A live NFW halo (truncated at r_vir) has an isotropic equilibrium in the total potential
  // (make_disc_galaxy throws when f(E) < 0 anywhere); the gas sets the adiabatic EOS.
  Config cfg = Config::parse(
      "[setup]\ntype = \"disc_galaxy\"\nn_particles = 5000\n"
      "halo_profile = \"nfw\"\nconcentration = 12.0\n",
      "s");
  Section s = cfg.root().section("setup");
  sph::SphOptions o;
  o.eos.type = sph::EosType::isothermal;
  const GalaxySetup g = make_galaxy_setup(sph::read_setup_type(s), s, o);
  EXPECT_NO_THROW(cfg.finish());
  EXPECT_EQ(g.ic.dark_matter.size(), 3000u);  // weights 0.6 : 0.25 : 0.1 : 0.05
  EXPECT_EQ(g.ic.stars.size(), 1250u + 250u);
  EXPECT_EQ(g.ic.gas.size(), 500u);
  EXPECT_EQ(o.eos.type, sph::EosType::adiabatic);
  double rmax = 0;
  for (std::size_t i = 0; i < g.ic.dark_matter.size(); ++i)
    rmax = std::max(
        rmax, std::hypot(g.ic.dark_matter.x[i], g.ic.dark_matter.y[i], g.ic.dark_matter.z[i]));
  EXPECT_LT(rmax, 200.0 * 1.01);  // r_vir, plus the centre-of-mass shift
}

TEST(GalaxyScene, AnalyticRotationCurveOfAResolvedScene) {
  const std::vector<double> R{1.0, 3.0, 10.0, 30.0};
  const auto c = analytic_rotation_curve("[setup]\ntype = \"disc_galaxy\"\nbulge_mass = 0.0\n", R);
  ASSERT_EQ(c.size(), 4u);  // stars, gas, halo, total (no bulge)
  EXPECT_EQ(c[0].name, "stars");
  EXPECT_EQ(c[1].name, "gas");
  EXPECT_EQ(c[2].name, "halo");
  EXPECT_EQ(c[3].name, "total");
  for (std::size_t i = 0; i < R.size(); ++i) {
    const double sum2 = c[0].v[i] * c[0].v[i] + c[1].v[i] * c[1].v[i] + c[2].v[i] * c[2].v[i];
    EXPECT_NEAR(c[3].v[i], std::sqrt(sum2), 1e-12);
  }
  // The Hernquist halo M = 100, a = 30 at 30 kpc: v^2 = M r / (r + a)^2 = 100/120.
  EXPECT_NEAR(c[2].v[3], std::sqrt(100.0 * 30 / (60.0 * 60)), 1e-12);
  EXPECT_EQ(analytic_rotation_curve("[setup]\ntype = \"hernquist_sphere\"\n", R).size(), 2u);
  EXPECT_TRUE(analytic_rotation_curve("[setup]\ntype = \"sod\"\n", R).empty());
  EXPECT_TRUE(analytic_rotation_curve("not toml [", R).empty());
}

}  // namespace
}  // namespace orbita::galaxy
