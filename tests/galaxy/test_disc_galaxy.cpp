// Disc galaxy initial conditions (no dynamics): the rotation curve of the particles' own gravity,
// the stellar disc's Toomre Q, the centre-of-mass frame and the particle split.
#include <gtest/gtest.h>

#include <algorithm>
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

// The default Milky-Way-like galaxy with 3e5 particles: 1.8e5 in the halo (its particles' mass
// fluctuations dominate the noise of the measured v_c: ~700 of the default 6e4 lie inside 3 kpc)
// and 9e4 in the stellar disc (the Q bins hold ~5800).
DiscGalaxyParams test_galaxy() {
  DiscGalaxyParams p;
  p.n_particles = 300000;
  p.weight_halo = 0.6, p.weight_disc = 0.3, p.weight_gas = 0.05, p.weight_bulge = 0.05;
  return p;
}

// Radial acceleration at the ring points from the sources by direct summation, each source a
// uniform sphere of radius 2 eps_j (Newtonian beyond, as the kernel softening is beyond its
// support 2 h for the cubic spline).
std::vector<double> radial_pull(const std::vector<Vec3>& ring, const std::vector<double>& x,
                                const std::vector<double>& y, const std::vector<double>& z,
                                const std::vector<double>& m, const std::vector<double>& eps) {
  std::vector<double> g(ring.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const double R = std::hypot(ring[k][0], ring[k][1]), ex = ring[k][0] / R, ey = ring[k][1] / R;
    double s = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double dx = x[j] - ring[k][0], dy = y[j] - ring[k][1], dz = z[j] - ring[k][2];
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz), b = std::max(d, 2 * eps[j]);
      s += m[j] * (dx * ex + dy * ey) / (b * b * b);
    }
    g[k] = -s;
  }
  return g;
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
  // v_c from the particles' gravity (direct summation, each particle softened by its own eps or
  // h: radial_pull) at 64 azimuths of the midplane rings R = 1 .. 5 R_d, azimuthally averaged,
  // against the analytic total sqrt(v_c^2) (thick discs, thick_disc.hpp, + bulge + halo): within
  // 2 %. The noise is ~0.5 % at 1 R_d (mostly the halo's particle count inside R), less outside.
  const GalaxySetup& g = galaxy();
  const DiscGalaxyParams p = test_galaxy();
  const GalaxyModel model(p);
  Sources s;
  s.add(g.ic.dark_matter, g.ic.dark_matter.eps);
  s.add(g.ic.stars, g.ic.stars.eps);
  s.add(g.ic.gas, g.ic.gas.h);
  constexpr int kAz = 64;
  std::vector<Vec3> ring;
  std::vector<double> radii;
  for (double q = 1.0; q <= 5.01; q += 0.5) {
    radii.push_back(q * p.disc_scale_length);
    for (int k = 0; k < kAz; ++k) {
      const double ph = 2 * kPi * (k + 0.5) / kAz;
      ring.emplace_back(radii.back() * std::cos(ph), radii.back() * std::sin(ph), 0.0);
    }
  }
  const std::vector<double> pull = radial_pull(ring, s.x, s.y, s.z, s.m, s.h);
  double worst = 0;
  for (std::size_t b = 0; b < radii.size(); ++b) {
    double gR = 0;
    for (int k = 0; k < kAz; ++k) {
      const std::size_t i = b * kAz + k;
      gR += pull[i] / kAz;
    }
    const double v = std::sqrt(gR * radii[b]), want = std::sqrt(total_vc2(model, radii[b]));
    std::printf("  R = %5.2f: v_c particles %.4f, analytic %.4f (%+.2f %%)\n", radii[b], v, want,
                100 * (v / want - 1));
    worst = std::max(worst, std::abs(v / want - 1));
  }
  EXPECT_LT(worst, 0.02);
}

TEST(DiscGalaxy, ToomreQOfTheStellarDiscIsTheAskedOne) {
  // Q = sigma_R kappa / (3.36 Sigma) in 10 annuli of equal star counts (~5800) from 1 to 4 R_d,
  // sigma_R and Sigma measured from the disc's star particles, kappa analytic at the annulus'
  // mean radius: within 10 % of toomre_q (Q is not capped anywhere). The sampling noise is
  // ~1.6 % per annulus; the sigma_R gradient across the widest (outer) annulus biases it by ~1 %.
  const GalaxySetup& g = galaxy();
  const DiscGalaxyParams p = test_galaxy();
  const GalaxyModel model(p);
  const std::size_t nd = split_particles(p).disc;  // the disc's stars come before the bulge's
  const double Rd = p.disc_scale_length;
  const CollisionlessParticles& s = g.ic.stars;
  struct Star {
    double R, vR, m;
  };
  std::vector<Star> in;
  for (std::size_t i = 0; i < nd; ++i) {
    const double R = std::hypot(s.x[i], s.y[i]);
    if (R >= Rd && R < 4 * Rd) in.push_back({R, (s.x[i] * s.vx[i] + s.y[i] * s.vy[i]) / R, s.m[i]});
  }
  std::sort(in.begin(), in.end(), [](const Star& a, const Star& b) { return a.R < b.R; });
  constexpr int kBins = 10;
  double worst = 0;
  for (int b = 0; b < kBins; ++b) {
    const std::size_t i0 = in.size() * b / kBins, i1 = in.size() * (b + 1) / kBins;
    const double r0 = b == 0 ? Rd : 0.5 * (in[i0 - 1].R + in[i0].R);
    const double r1 = b == kBins - 1 ? 4 * Rd : 0.5 * (in[i1 - 1].R + in[i1].R);
    double mass = 0, v2 = 0, Rsum = 0;
    for (std::size_t i = i0; i < i1; ++i)
      mass += in[i].m, v2 += in[i].vR * in[i].vR, Rsum += in[i].R;
    const double n = static_cast<double>(i1 - i0), Rm = Rsum / n;
    const double sigma = mass / (kPi * (r1 * r1 - r0 * r0));
    const double Q = std::sqrt(v2 / n) * kappa(model, Rm) / (3.36 * sigma);
    std::printf("  R = %5.2f .. %5.2f (%zu stars): Q = %.3f\n", r0, r1, i1 - i0, Q);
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
  EXPECT_EQ(n.halo, 180000u);  // weights 0.6 : 0.3 : 0.05 : 0.05 of 3e5
  EXPECT_EQ(n.disc, 90000u);
  EXPECT_EQ(n.gas, 15000u);
  EXPECT_EQ(n.bulge, 15000u);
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
  // Every particle inside the open box.
  const auto inside = [&](const auto& c) {
    for (std::size_t i = 0; i < c.x.size(); ++i)
      for (double v : {c.x[i], c.y[i], c.z[i]})
        if (!(v > g.ic.box.lo[0] && v < g.ic.box.hi[0])) return false;
    return true;
  };
  EXPECT_TRUE(inside(g.ic.gas) && inside(g.ic.dark_matter) && inside(g.ic.stars));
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
