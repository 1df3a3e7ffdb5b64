// Particles of a spherical tracer drawn from its Eddington distribution function.
#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/galaxy/eddington.hpp"

namespace orbita::galaxy {

namespace {

// The radius holding the mass fraction `target` of M(<r_trunc): bisection in ln r.
double radius_of_mass(const RadialFunction& mass, double target, double r_trunc) {
  double lo = std::log(r_trunc) - 40.0, hi = std::log(r_trunc);
  for (int it = 0; it < 64; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mass(std::exp(mid)) < target ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

// Speed at relative potential psi from p(v) ∝ v^2 f(psi - v^2/2), 0 <= v <= sqrt(2 psi).
double sample_speed(const EddingtonDf& df, double psi, Random& rng) {
  const double vmax = std::sqrt(2 * psi);
  const auto p = [&](double v) { return v * v * df.f(psi - 0.5 * v * v); };
  constexpr int kScan = 48;
  double env = 0;
  for (int k = 1; k < kScan; ++k) env = std::max(env, p(vmax * k / kScan));
  env *= 1.2;
  if (!(env > 0)) return 0.0;
  for (int tries = 0; tries < 100000; ++tries) {
    const double v = vmax * rng.uniform();
    if (rng.uniform() * env < p(v)) return v;
  }
  throw RunError("Eddington sampling: the speed rejection loop does not accept");
}

}  // namespace

CollisionlessParticles sample_spherical(const SphericalSystem& s, const EddingtonDf& df,
                                        std::size_t n, double r_trunc, Random& rng) {
  CollisionlessParticles p;
  p.resize(n);
  const double Mt = s.tracer_mass(r_trunc);
  if (!(Mt > 0)) throw InputError("Eddington sampling: no tracer mass inside the truncation");
  for (std::size_t i = 0; i < n; ++i) {
    // Odd particles mirror the previous one's position (header).
    const bool mirror = i % 2 == 1;
    const double r =
        mirror
            ? std::sqrt(p.x[i - 1] * p.x[i - 1] + p.y[i - 1] * p.y[i - 1] + p.z[i - 1] * p.z[i - 1])
            : radius_of_mass(s.tracer_mass, Mt * rng.uniform_open0(), r_trunc);
    const Vec3 x = mirror ? Vec3(-p.x[i - 1], -p.y[i - 1], -p.z[i - 1]) : Vec3(r * rng.direction());
    const Vec3 v = sample_speed(df, df.psi(r), rng) * rng.direction();
    p.x[i] = x[0], p.y[i] = x[1], p.z[i] = x[2];
    p.vx[i] = v[0], p.vy[i] = v[1], p.vz[i] = v[2];
    p.m[i] = Mt / static_cast<double>(n);
  }
  return p;
}

}  // namespace orbita::galaxy
