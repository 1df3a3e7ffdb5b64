// The grad-h term of softened self-gravity, zeta_i/Omega_i (grad_h.hpp), summed by the density
// pass at the h it converges to (SphOptions::gravity_zeta), against the separate neighbour pass
// grad_h_zeta over its own tree: the same sum in another order, 1e-12 relative. With the option
// off the array stays zero. An Evrard sphere (cubic and Wendland C4) of 2000 particles, a
// strongly non-uniform density.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/sph/grad_h.hpp"
#include "orbita/sph/gravity_setups.hpp"
#include "orbita/sph/hydro.hpp"

namespace orbita::sph {
namespace {

TEST(GravityZeta, DensityPassMatchesTheSeparateNeighbourPass) {
  for (kernels::KernelKind kernel :
       {kernels::KernelKind::cubic, kernels::KernelKind::wendland_c4}) {
    SphOptions o;
    o.kernel = kernel;
    o.h_tolerance = 1e-10;
    o.gravity_zeta = true;
    EvrardParams p;
    p.n_particles = 2000;
    p.lattice = LatticeType::cubic;
    InitialConditions ic = evrard_setup(p, o);
    GasState g = ic.gas;
    make_hydro(o, ic.box)->density(g);
    std::vector<double> reference;
    grad_h_zeta(g, kernel, reference);
    ASSERT_EQ(g.zeta.size(), reference.size());
    double worst = 0, smallest = INFINITY;
    for (std::size_t i = 0; i < g.size(); ++i) {
      worst = std::max(worst, std::abs(g.zeta[i] / reference[i] - 1));
      smallest = std::min(smallest, std::abs(reference[i]));
    }
    EXPECT_LT(worst, 1e-12) << static_cast<int>(kernel);
    EXPECT_GT(smallest, 0.0);  // every particle has a term (its own self term at least)

    GasState off = ic.gas;
    o.gravity_zeta = false;
    make_hydro(o, ic.box)->density(off);
    for (double z : off.zeta) EXPECT_EQ(z, 0.0);
  }
}

}  // namespace
}  // namespace orbita::sph
