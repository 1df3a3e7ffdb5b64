// Disc galaxy initial conditions (no dynamics): the rotation curve of the particles' own gravity,
// the stellar disc's Toomre Q, the centre-of-mass frame and the particle split.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "orbita/galaxy/disc_galaxy.hpp"
#include "orbita/galaxy/disc_model.hpp"
#include "orbita/galaxy/frame.hpp"
#include "orbita/gravity/gravity.hpp"

namespace orbita::galaxy {
namespace {

constexpr double kPi = std::numbers::pi;

// The default Milky-Way-like galaxy with 2e5 particles, half of them in the stellar disc (so
// that the Q bins hold ~6000 particles).
DiscGalaxyParams test_galaxy() {
  DiscGalaxyParams p;
  p.n_particles = 200000;
  p.weight_halo = 0.35, p.weight_disc = 0.5, p.weight_gas = 0.1, p.weight_bulge = 0.05;
  return p;
}

const GalaxySetup& galaxy() {
  static const GalaxySetup g = [] {
    sph::SphOptions o;
    return make_disc_galaxy(test_galaxy(), o);
  }();
  return g;
}

// Every particle as one source set: x, y, z, m, h (softening).
struct Sources {
  std::vector<double> x, y, z, m, h;
  template <class P>
  void add(const P& p, const std::vector<double>& soft) {
    x.insert(x.end(), p.x.begin(), p.x.end());
    y.insert(y.end(), p.y.begin(), p.y.end());
    z.insert(z.end(), p.z.begin(), p.z.end());
    m.insert(m.end(), p.m.begin(), p.m.end());
    h.insert(h.end(), soft.begin(), soft.end());
  }
};

TEST(DiscGalaxy, RotationCurveOfTheParticlesMatchesTheAnalyticOne) {
  // v_c from the particles' gravity (direct summation, kernel softening with each particle's
  // eps or h) at 32 azimuths of the midplane rings R = 1 .. 5 R_d, azimuthally averaged, against
  // the analytic total sqrt(v_c^2) (Freeman's thin disc + bulge + halo): within 2 %. The disc's
  // thickness (z0 = 0.1 R_d) lowers its midplane force by ~1-2 % of the disc's share, and the
  // halo's Poisson noise is ~0.3 % per ring.
  const GalaxySetup& g = galaxy();
  const DiscGalaxyParams p = test_galaxy();
  const GalaxyModel model(p);
  Sources s;
  s.add(g.ic.dark_matter, g.ic.dark_matter.eps);
  s.add(g.ic.stars, g.ic.stars.eps);
  s.add(g.ic.gas, g.ic.gas.h);
  constexpr int kAz = 128;
  std::vector<double> tx, ty, tz, tm, th, radii;
  for (double q = 1.0; q <= 5.01; q += 0.5) {
    radii.push_back(q * p.disc_scale_length);
    for (int k = 0; k < kAz; ++k) {
      const double ph = 2 * kPi * (k + 0.5) / kAz;
      tx.push_back(radii.back() * std::cos(ph)), ty.push_back(radii.back() * std::sin(ph));
      tz.push_back(0.0), tm.push_back(0.0), th.push_back(1e-3);
    }
  }
  std::vector<double> ax, ay, az;
  gravity::direct_accelerations(gravity::GasView::of(s.x, s.y, s.z, s.m, s.h),
                                gravity::GasView::of(tx, ty, tz, tm, th), gravity::TreeOptions{},
                                gravity::GasOutput::of(tx.size(), ax, ay, az));
  double worst = 0;
  for (std::size_t b = 0; b < radii.size(); ++b) {
    double gR = 0;
    for (int k = 0; k < kAz; ++k) {
      const std::size_t i = b * kAz + k;
      gR -= (ax[i] * tx[i] + ay[i] * ty[i]) / radii[b] / kAz;
    }
    const double v = std::sqrt(gR * radii[b]), want = std::sqrt(total_vc2(model, radii[b]));
    std::printf("  R = %5.2f: v_c particles %.4f, analytic %.4f (%+.2f %%)\n", radii[b], v, want,
                100 * (v / want - 1));
    worst = std::max(worst, std::abs(v / want - 1));
  }
  EXPECT_LT(worst, 0.02);
}

TEST(DiscGalaxy, ToomreQOfTheStellarDiscIsTheAskedOne) {
  // Q = sigma_R kappa / (3.36 Sigma) in 12 annuli of 0.25 R_d from 1 to 4 R_d, sigma_R and Sigma
  // measured from the disc's star particles, kappa analytic: within 10 % of toomre_q (Q is not
  // capped anywhere). The sampling noise is ~1.5 % per annulus (~6000 particles).
  const GalaxySetup& g = galaxy();
  const DiscGalaxyParams p = test_galaxy();
  const GalaxyModel model(p);
  const std::size_t nd = split_particles(p).disc;  // the disc's stars come before the bulge's
  const double Rd = p.disc_scale_length, w = 0.25 * Rd;
  constexpr int kBins = 12;
  double mass[kBins] = {}, v2[kBins] = {};
  std::size_t cnt[kBins] = {};
  const CollisionlessParticles& s = g.ic.stars;
  for (std::size_t i = 0; i < nd; ++i) {
    const double R = std::hypot(s.x[i], s.y[i]);
    const int b = static_cast<int>(std::floor((R - Rd) / w));
    if (b < 0 || b >= kBins) continue;
    const double vR = (s.x[i] * s.vx[i] + s.y[i] * s.vy[i]) / R;
    mass[b] += s.m[i], v2[b] += vR * vR, ++cnt[b];
  }
  double worst = 0;
  for (int b = 0; b < kBins; ++b) {
    const double r0 = Rd + b * w, r1 = r0 + w, Rm = 0.5 * (r0 + r1);
    const double sigma = mass[b] / (kPi * (r1 * r1 - r0 * r0));
    const double Q = std::sqrt(v2[b] / cnt[b]) * kappa(model, Rm) / (3.36 * sigma);
    std::printf("  R = %5.2f (%zu stars): Q = %.3f\n", Rm, cnt[b], Q);
    worst = std::max(worst, std::abs(Q / p.toomre_q - 1));
  }
  EXPECT_LT(worst, 0.10);
}

TEST(DiscGalaxy, CentreOfMassFrameAndTheDocumentedSplit) {
  const GalaxySetup& g = galaxy();
  const DiscGalaxyParams p = test_galaxy();
  const Moments c = moments(g.ic);
  // Zero to rounding: |P| / (M v_c) < 1e-12, |x_cm| < 1e-12 R_d.
  EXPECT_LT(c.velocity.norm(), 1e-12);
  EXPECT_LT(c.centre.norm(), 1e-12 * p.disc_scale_length);
  const ParticleSplit n = split_particles(p);
  EXPECT_EQ(n.halo + n.disc + n.gas + n.bulge, p.n_particles);
  EXPECT_EQ(n.halo, 70000u);  // weights 0.35 : 0.5 : 0.1 : 0.05 of 2e5
  EXPECT_EQ(n.disc, 100000u);
  EXPECT_EQ(n.gas, 20000u);
  EXPECT_EQ(n.bulge, 10000u);
  EXPECT_EQ(g.ic.dark_matter.size(), n.halo);
  EXPECT_EQ(g.ic.stars.size(), n.disc + n.bulge);
  EXPECT_EQ(g.ic.gas.size(), n.gas);
  EXPECT_TRUE(g.static_potential.empty());
  std::set<std::uint64_t> ids(g.ic.gas.id.begin(), g.ic.gas.id.end());
  ids.insert(g.ic.dark_matter.id.begin(), g.ic.dark_matter.id.end());
  ids.insert(g.ic.stars.id.begin(), g.ic.stars.id.end());
  EXPECT_EQ(ids.size(), p.n_particles);
  EXPECT_EQ(*ids.rbegin(), p.n_particles - 1);
  // Masses add up: disc and gas exactly, bulge and halo inside their truncation radii.
  double ms = 0, mg = 0;
  for (std::size_t i = 0; i < n.disc; ++i) ms += g.ic.stars.m[i];
  for (double m : g.ic.gas.m) mg += m;
  EXPECT_NEAR(ms, p.stellar_disc_mass(), 1e-9);
  EXPECT_NEAR(mg, p.gas_mass(), 1e-9);
  EXPECT_NEAR(g.ic.dark_matter.total_mass(),
              gravity::enclosed_mass(halo_model(p), p.halo_truncation()), 1e-9);
  for (std::size_t i = 0; i < g.ic.gas.size(); ++i) {
    ASSERT_GT(g.ic.gas.h[i], 0.0);
    ASSERT_EQ(g.ic.gas.u[i], p.gas_u);
  }
}

TEST(DiscGalaxy, StaticHaloIsReturnedAsAPotential) {
  DiscGalaxyParams p;
  p.n_particles = 4000;
  p.halo = HaloKind::static_potential;
  p.halo_profile = HaloProfile::nfw;
  sph::SphOptions o;
  const GalaxySetup g = make_disc_galaxy(p, o);
  EXPECT_EQ(g.ic.dark_matter.size(), 0u);
  ASSERT_EQ(g.static_potential.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<gravity::NfwModel>(g.static_potential[0]));
  EXPECT_EQ(g.ic.stars.size() + g.ic.gas.size(), 4000u);
}

}  // namespace
}  // namespace orbita::galaxy
