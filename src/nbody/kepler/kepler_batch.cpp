// Vectorised Kepler drift (see kepler_batch.hpp). Equations, as in kepler_drift.cpp: with
// beta = 2 mu / r0 - v0^2, eta0 = r0 . v0, zeta0 = mu - beta r0 and G_k(s) = s^k c_k(beta s^2),
//   F(s) = r0 G1 + eta0 G2 + mu G3 - dt = 0,  F' = r0 G0 + eta0 G1 + mu G2,  F'' = eta0 G0 + zeta0
//   G1,
// Laguerre-Conway step (Conway 1986) ds = -n F / (F' +- sqrt|(n-1)^2 F'^2 - n(n-1) F F''|), n = 5,
// then f - 1 = -mu G2 / r0, g, fdot = -mu G1 / (r r0), gdot - 1 = -mu G2 / r.
// Every loop below runs over the kKeplerLanes lanes of a chunk with no data-dependent branch, so
// it vectorises; the per-lane decisions are masks.
#include "kepler_batch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "orbita/core/errors.hpp"
#include "orbita/nbody/kepler.hpp"

namespace orbita::nbody::detail {

namespace {

constexpr std::size_t W = kKeplerLanes;
using Lane = std::array<double, W>;
// Lane masks as 0 / 1 of the lanes' own width (a bool array would make the vectoriser pick byte
// vectors, too long for 8 lanes).
using Mask = std::array<std::int64_t, W>;

// Lock-step Laguerre-Conway sweeps before a lane is handed to the scalar solver. From the series
// guess one to four sweeps converge; eight leave a margin.
constexpr int kMaxSweeps = 8;
// Same stopping rule as the scalar solver: the iteration converges cubically, so once a correction
// is below 2e-6 |s| the next one would be below round-off.
constexpr double kConverged = 2e-6;
constexpr double kLaguerreOrder = 5.0;
// Stumpff series range used here: |z| < 4, where the scalar solver also sums the series.
constexpr double kSeriesLimit = 4.0;

constexpr std::array<double, 34> kInvFact = [] {
  std::array<double, 34> f{};
  double v = 1.0;
  for (int n = 0; n < 34; ++n) {
    if (n > 0) v /= n;
    f[n] = v;
  }
  return f;
}();

// Terms of the c2, c3 series for the largest |z| of the chunk: at least as many as the scalar
// stumpff() takes for any lane, so each lane is at least as accurate as there.
int series_terms(double zmax) {
  if (zmax < 0.1) return 7;
  if (zmax < 1.0) return 11;
  return 14;
}

struct GLanes {
  Lane G0, G1, G2, G3;
};

// G-functions of all lanes: c2, c3 by Horner's rule, c1 = 1 - z c3, c0 = 1 - z c2.
void gfunctions(const Lane& beta, const Lane& s, int terms, GLanes& G) {
  Lane z, c2, c3;
  for (std::size_t l = 0; l < W; ++l) {
    z[l] = beta[l] * s[l] * s[l];
    c2[l] = kInvFact[2 * terms];
    c3[l] = kInvFact[2 * terms + 1];
  }
  for (int j = terms - 2; j >= 0; --j)
    for (std::size_t l = 0; l < W; ++l) {
      c2[l] = kInvFact[2 + 2 * j] - z[l] * c2[l];
      c3[l] = kInvFact[3 + 2 * j] - z[l] * c3[l];
    }
  for (std::size_t l = 0; l < W; ++l) {
    G.G0[l] = 1.0 - z[l] * c2[l];
    G.G1[l] = s[l] * (1.0 - z[l] * c3[l]);
    G.G2[l] = s[l] * s[l] * c2[l];
    G.G3[l] = s[l] * s[l] * s[l] * c3[l];
  }
}

// Largest |beta s^2| over the lanes still in the vectorised path; lanes beyond the series range
// leave it.
double zmax_and_prune(const Lane& beta, const Lane& s, Mask& fast) {
  double zmax = 0.0;
  for (std::size_t l = 0; l < W; ++l) {
    const double z = std::fabs(beta[l] * s[l] * s[l]);
    fast[l] = fast[l] & (z < kSeriesLimit);
    zmax = std::max(zmax, fast[l] ? z : 0.0);
  }
  return zmax;
}

struct Chunk {
  Lane x, y, z, vx, vy, vz, mu;
  Lane r0, eta0, beta, zeta0;
  Mask fast;
};

// Loads m <= W bodies (the padding lanes get a harmless circular orbit) and decides which lanes
// may take the vectorised path.
void load(Chunk& c, std::size_t m, const double* mu, const Vec3* r, const Vec3* v, double dt) {
  for (std::size_t l = 0; l < W; ++l) {
    const bool in = l < m;  // (this loop is scalar: it reads the bodies' arrays)
    c.x[l] = in ? r[l].x() : 1.0;
    c.y[l] = in ? r[l].y() : 0.0;
    c.z[l] = in ? r[l].z() : 0.0;
    c.vx[l] = in ? v[l].x() : 0.0;
    c.vy[l] = in ? v[l].y() : 1.0;
    c.vz[l] = in ? v[l].z() : 0.0;
    c.mu[l] = in ? mu[l] : 1.0;
  }
  for (std::size_t l = 0; l < W; ++l) {
    const double r2 = c.x[l] * c.x[l] + c.y[l] * c.y[l] + c.z[l] * c.z[l];
    const double v2 = c.vx[l] * c.vx[l] + c.vy[l] * c.vy[l] + c.vz[l] * c.vz[l];
    c.r0[l] = std::sqrt(r2);
    c.eta0[l] = c.x[l] * c.vx[l] + c.y[l] * c.vy[l] + c.z[l] * c.vz[l];
    c.beta[l] = 2.0 * c.mu[l] / c.r0[l] - v2;
    c.zeta0[l] = c.mu[l] - c.beta[l] * c.r0[l];
    // Bound, and |dt| < 2 tau with tau = r0^(3/2) / sqrt(mu) the local dynamical time (the
    // corrector's drifts reach 4.2 dt). Laguerre-Conway converges from the series guess there in
    // a few sweeps (F is monotonic, so there is no other root to find), and a lane that does not
    // is handed over; no period reduction is needed (r0 < 2a gives 2 tau < 0.9 P).
    // NaN or r0 = 0 fail these comparisons.
    // (Non-short-circuit & and comparisons with the largest double keep the loop branch-free.)
    constexpr double kMax = std::numeric_limits<double>::max();
    c.fast[l] = (c.beta[l] > 0.0) & (c.mu[l] > 0.0) & (c.beta[l] <= kMax) &
                (std::fabs(c.eta0[l]) <= kMax) & (dt * dt * c.mu[l] < 4.0 * r2 * c.r0[l]);
  }
}

// Solves F(s) = 0 for the fast lanes; lanes that do not converge leave the fast set.
void solve(Chunk& c, double dt, Lane& s) {
  for (std::size_t l = 0; l < W; ++l) {
    const double inv_r0 = 1.0 / c.r0[l];
    const double u = dt * inv_r0;
    // First guess: the series inversion of F to fifth order. With u = dt / r0,
    //   u = s + A s^2 + B s^3 + b4 s^4 + b5 s^5 + ...,  A = eta0 / (2 r0), B = zeta0 / (6 r0),
    //   b4 = -A beta / 12, b5 = -B beta / 20 (from the c_k series), so
    //   s = u - A u^2 + (2A^2 - B) u^3 + (-5A^3 + 5AB - b4) u^4
    //       + (14A^4 - 21A^2 B + 6A b4 + 3B^2 - b5) u^5 + O(u^6).
    // A circular orbit has A = B = 0 and s = u exactly; at the planets' usual dt ~ P/20 the guess
    // is within 2e-6 and one sweep converges (the third-order guess needed two: outer solar
    // system, 1e5 steps, 98 % of the drifts).
    const double A = 0.5 * c.eta0[l] * inv_r0, B = c.zeta0[l] * inv_r0 / 6.0;
    const double b4 = -A * c.beta[l] / 12.0, b5 = -B * c.beta[l] / 20.0;
    const double k3 = -5.0 * A * A * A + 5.0 * A * B - b4;
    const double k4 = 14.0 * A * A * A * A - 21.0 * A * A * B + 6.0 * A * b4 + 3.0 * B * B - b5;
    s[l] = u * (1.0 + u * (-A + u * ((2.0 * A * A - B) + u * (k3 + u * k4))));
  }
  Mask done{};
  const double n = kLaguerreOrder;
  GLanes G;
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    gfunctions(c.beta, s, series_terms(zmax_and_prune(c.beta, s, c.fast)), G);
    for (std::size_t l = 0; l < W; ++l) {
      const double F = c.r0[l] * G.G1[l] + c.eta0[l] * G.G2[l] + c.mu[l] * G.G3[l] - dt;
      const double Fp = c.r0[l] * G.G0[l] + c.eta0[l] * G.G1[l] + c.mu[l] * G.G2[l];
      const double Fpp = c.eta0[l] * G.G0[l] + c.zeta0[l] * G.G1[l];
      const double root =
          std::sqrt(std::fabs((n - 1.0) * (n - 1.0) * Fp * Fp - n * (n - 1.0) * F * Fpp));
      const double ds = -n * F / (Fp + (Fp >= 0.0 ? root : -root));
      // Masks as bitwise operations (branch-free, so the loop vectorises).
      const std::int64_t active = c.fast[l] & (1 - done[l]);
      const double sn = active ? s[l] + ds : s[l];
      const std::int64_t finite = std::fabs(ds) <= std::numeric_limits<double>::max();
      const std::int64_t converged = (std::fabs(ds) <= kConverged * std::fabs(sn)) | (ds == 0.0);
      c.fast[l] = c.fast[l] & (finite | (1 - active));
      done[l] = done[l] | (active & converged);
      s[l] = sn;
    }
    std::int64_t pending = 0;
    for (std::size_t l = 0; l < W; ++l) pending += c.fast[l] & (1 - done[l]);
    if (pending == 0) break;
  }
  for (std::size_t l = 0; l < W; ++l) c.fast[l] = c.fast[l] & done[l];
}

// f and g at the solution, new state of the fast lanes into (r, v).
void finish(Chunk& c, std::size_t m, double dt, Lane& s, Vec3* r, Vec3* v) {
  GLanes G;
  gfunctions(c.beta, s, series_terms(zmax_and_prune(c.beta, s, c.fast)), G);
  Lane nx, ny, nz, nvx, nvy, nvz;
  for (std::size_t l = 0; l < W; ++l) {
    const double mu = c.mu[l], inv_r0 = 1.0 / c.r0[l];
    // The two forms of g, equal at the root: the one with the smaller terms (as in the scalar).
    const double ga = c.r0[l] * G.G1[l] + c.eta0[l] * G.G2[l], gb = dt - mu * G.G3[l];
    const bool use_b = std::fabs(dt) + std::fabs(mu * G.G3[l]) <
                       std::fabs(c.r0[l] * G.G1[l]) + std::fabs(c.eta0[l] * G.G2[l]);
    const double g = use_b ? gb : ga, fm1 = -mu * G.G2[l] * inv_r0;
    nx[l] = c.x[l] + (fm1 * c.x[l] + g * c.vx[l]);
    ny[l] = c.y[l] + (fm1 * c.y[l] + g * c.vy[l]);
    nz[l] = c.z[l] + (fm1 * c.z[l] + g * c.vz[l]);
    const double inv_r = 1.0 / std::sqrt(nx[l] * nx[l] + ny[l] * ny[l] + nz[l] * nz[l]);
    const double fdot = -mu * G.G1[l] * inv_r * inv_r0, gdm1 = -mu * G.G2[l] * inv_r;
    nvx[l] = c.vx[l] + (fdot * c.x[l] + gdm1 * c.vx[l]);
    nvy[l] = c.vy[l] + (fdot * c.y[l] + gdm1 * c.vy[l]);
    nvz[l] = c.vz[l] + (fdot * c.z[l] + gdm1 * c.vz[l]);
  }
  for (std::size_t l = 0; l < m; ++l) {
    if (!c.fast[l]) continue;
    r[l] = Vec3(nx[l], ny[l], nz[l]);
    v[l] = Vec3(nvx[l], nvy[l], nvz[l]);
  }
}

}  // namespace

BatchCounts kepler_drift_batch(std::size_t n, const double* mu, Vec3* r, Vec3* v, double dt) {
  BatchCounts count;
  if (dt == 0.0) return count;
  Chunk c;
  Lane s;
  for (std::size_t b = 0; b < n; b += W) {
    const std::size_t m = std::min(W, n - b);
    load(c, m, mu + b, r + b, v + b, dt);
    for (std::size_t l = m; l < W; ++l) c.fast[l] = 0;
    solve(c, dt, s);
    finish(c, m, dt, s, r + b, v + b);
    for (std::size_t l = 0; l < m; ++l) {
      if (c.fast[l]) continue;
      ++count.scalar;
      try {  // the hard case: the scalar solver, from the untouched original state
        kepler_drift(mu[b + l], r[b + l], v[b + l], dt);
      } catch (const RunError&) {
        ++count.failed;
      }
    }
  }
  return count;
}

}  // namespace orbita::nbody::detail
