// Sampled Hernquist and Plummer spheres (no dynamics): mass profile, virial ratio, and the
// distribution of binding energies against the closed-form distribution functions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "orbita/galaxy/profiles.hpp"
#include "orbita/galaxy/sphere.hpp"
#include "orbita/gravity/gravity.hpp"

namespace orbita::galaxy {
namespace {

constexpr double kPi = std::numbers::pi;

double radius(const CollisionlessParticles& p, std::size_t i) {
  return std::sqrt(p.x[i] * p.x[i] + p.y[i] * p.y[i] + p.z[i] * p.z[i]);
}

// Fraction of the truncated model with relative energy above e, from the closed-form DF:
// (4 pi)^2 / M(<rt) int_0^min(rt, r_e) r^2 dr int_0^sqrt(2(Psi - e)) v^2 f(Psi - v^2/2) dv
// (Simpson in ln r on 1200 intervals and in v on 200).
template <class Df>
double bound_fraction(const gravity::MassModel& m, Df df, double e, double rt) {
  const double a = 1.0, Mt = gravity::enclosed_mass(m, rt);
  const auto inner = [&](double psi) {
    if (psi <= e) return 0.0;
    const double vm = std::sqrt(2 * (psi - e));
    constexpr int nv = 200;
    double s = 0;
    for (int k = 0; k <= nv; ++k) {
      const double v = vm * k / nv, w = (k == 0 || k == nv) ? 1 : (k % 2 ? 4 : 2);
      s += w * v * v * df(psi - 0.5 * v * v);
    }
    return s * vm / (3 * nv);
  };
  const double l0 = std::log(1e-5 * a), l1 = std::log(rt);
  constexpr int nr = 1200;
  double s = 0;
  for (int k = 0; k <= nr; ++k) {
    const double r = std::exp(l0 + (l1 - l0) * k / nr),
                 w = (k == 0 || k == nr) ? 1 : (k % 2 ? 4 : 2);
    s += w * r * r * r * inner(-gravity::potential(m, Vec3(r, 0, 0)));
  }
  return 16 * kPi * kPi * s * (l1 - l0) / (3 * nr) / Mt;
}

template <class Df>
void check_sphere(const SphereParams& p, Df df) {
  const CollisionlessParticles s = make_sphere(p);
  const gravity::MassModel m = sphere_model(p);
  const double rt = p.truncation * p.scale, Mt = gravity::enclosed_mass(m, rt);
  ASSERT_EQ(s.size(), p.n_particles);
  std::vector<double> r(s.size()), eps(s.size());
  double K = 0, W = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    r[i] = radius(s, i);
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
    eps[i] = -gravity::potential(m, Vec3(r[i], 0, 0)) - 0.5 * v2;
    K += 0.5 * s.m[i] * v2;
    W -= s.m[i] * gravity::enclosed_mass(m, r[i]) / r[i];  // sum m x . grad Phi (virial)
  }
  // Enclosed mass at the radii holding 10 .. 90 % of M(<rt): within 2 % (relative). The
  // binomial noise of 1e5 particles is < 0.3 % of the fraction there.
  double worst_m = 0;
  for (double q = 0.1; q < 0.95; q += 0.1) {
    double lo = 1e-6, hi = rt;
    for (int it = 0; it < 100; ++it) {
      const double mid = std::sqrt(lo * hi);
      (gravity::enclosed_mass(m, mid) < q * Mt ? lo : hi) = mid;
    }
    std::size_t k = 0;
    for (double ri : r) k += ri < lo;
    worst_m = std::max(worst_m, std::abs(static_cast<double>(k) / s.size() / q - 1));
  }
  // Virial ratio 2K/|W| with W = -sum m_i M(r_i)/r_i (Chandrasekhar's virial of the particles in
  // the model's field): within 0.05 of 1 (the truncation and noise give ~1e-2).
  const double virial = 2 * K / std::abs(W);
  // Energy distribution: the fraction bound more than e at 5 energies against the closed-form
  // DF, within 0.01 absolute (binomial sigma <= 0.0016 at 1e5 particles, 6 sigma).
  const double psi0 = -gravity::potential(m, Vec3::Zero());
  double worst_e = 0;
  for (double x : {0.1, 0.25, 0.4, 0.55, 0.7}) {
    std::size_t k = 0;
    for (double e : eps) k += e > x * psi0;
    const double got = static_cast<double>(k) / s.size(),
                 want = bound_fraction(m, df, x * psi0, rt);
    std::printf("  eps > %.2f Psi0: sample %.4f, DF %.4f\n", x, got, want);
    worst_e = std::max(worst_e, std::abs(got - want));
  }
  std::printf("  worst M(<r) error %.2e, 2K/|W| = %.4f, worst energy-fraction error %.4f\n",
              worst_m, virial, worst_e);
  EXPECT_LT(worst_m, 0.02);
  EXPECT_NEAR(virial, 1.0, 0.05);
  EXPECT_LT(worst_e, 0.01);
}

TEST(Sphere, HernquistProfileVirialAndEnergies) {
  SphereParams p;
  p.n_particles = 100000;
  p.mass = 1.0;
  p.scale = 1.0;
  p.truncation = 100.0;
  check_sphere(p, [](double e) { return hernquist_df(e, 1.0, 1.0); });
}

TEST(Sphere, PlummerProfileVirialAndEnergies) {
  SphereParams p;
  p.profile = SphereProfile::plummer;
  p.n_particles = 100000;
  p.truncation = 20.0;
  check_sphere(p, [](double e) { return plummer_df(e, 1.0, 1.0); });
}

TEST(Sphere, HernquistVirialRatioBySummation) {
  // 2e4 particles, W = 1/2 sum m_i phi_i by Newtonian summation (tree, theta 0.3): 2K/|W| within
  // 0.05 of 1 (sampling noise ~1 %, the truncation at 100 a changes W and 2K alike: for a sphere
  // W(<r_t) = -int M(r) dM / r, the same sum the virial theorem gives for 2K).
  SphereParams p;
  p.n_particles = 20000;
  const CollisionlessParticles s = make_sphere(p);
  gravity::TreeOptions o;
  o.theta = 0.3;  // tree error ~1e-4 of W
  o.softening = gravity::Softening::newtonian;
  const double W = gravity::potential_energy(gravity::GasView::of(s.x, s.y, s.z, s.m, s.eps), o);
  double K = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    K += 0.5 * s.m[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
  std::printf("  W = %.5f (untruncated model: %.5f), 2K/|W| = %.4f\n", W, -1.0 / 6, 2 * K / -W);
  EXPECT_NEAR(2 * K / -W, 1.0, 0.05);
}

TEST(Sphere, SameSeedSameParticles) {
  SphereParams p;
  p.n_particles = 1000;
  const CollisionlessParticles a = make_sphere(p), b = make_sphere(p);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.vz, b.vz);
  p.seed = 2;
  EXPECT_NE(make_sphere(p).x, a.x);
}

}  // namespace
}  // namespace orbita::galaxy
