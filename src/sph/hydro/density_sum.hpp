#pragma once
// The density sum of one particle (Price 2012, eqs. 10, 30):
//   rho_i = sum_j m_j W(r_ij, h_i) - eps m_i W(0, h_i),
//   d rho_i/dh = sum_j m_j dW(r_ij, h_i)/dh + d eps m_i W(0, h_i)/h_i,
// eps the Dehnen & Aly (2012, sec. 5.1) self-contribution correction (kernels/self_correction.hpp;
// 0 unless on): a constant of the run, so it has no position gradient (forces unchanged but for
// rho and Omega, momentum still exact) and Omega stays the derivative of the rho actually used.
#include <cmath>
#include <cstdint>
#include <vector>

#include "orbita/kernels/kernels.hpp"
#include "orbita/sph/gas_state.hpp"
#include "orbita/sph/tree.hpp"

namespace orbita::sph {

struct DensitySum {
  double rho = 0, drhodh = 0;
  int n = 0;  // neighbours inside the support
};

// Per-thread scratch of the density loops. A leaf's candidates come with their masses, copied
// once per leaf. For each particle, as in SWIFT's cell-pair loops (Willis et al. 2018): the
// distances to all candidates in vector lanes, the indices of those inside the support packed
// by a branch-free compaction, then the kernel over that dense list in vector lanes (no branch:
// the kernel's pieces are selects).
struct DensityScratch {
  Candidates c;
  std::vector<double> cm;  // m_j of candidate k
  // For the current particle: |r_i - r_j|^2 of candidate k and whether inside the support; then
  // the indices of those inside, packed.
  std::vector<double> d2;
  std::vector<std::uint32_t> inside, k;
  void load_masses(const GasState& s) {
    const std::size_t nc = c.size();
    cm.resize(nc);
    for (std::size_t k = 0; k < nc; ++k) cm[k] = s.m[c.j[k]];
    d2.resize(nc);
    inside.resize(nc);
    k.resize(nc);
  }
};

// The sums at h over the candidates (the particle itself among them, at r = 0), with the self
// term reduced by self_m = eps m_i: rho -= self_m W(0, h) and, as dW(0, h)/dh = -d W(0, h)/h,
// d rho/dh += d self_m W(0, h)/h. self_m = 0 leaves both sums bit for bit unchanged. The sums
// are taken in vector lanes, so they differ from a sequential sum at round-off (the same for a
// given build, thread count and rank count).
template <class K, int Dim>
DensitySum density_sum(double xi, double yi, double zi, double h, DensityScratch& w,
                       double self_m) {
  using Kern = kernels::Kernel<K, Dim>;
  constexpr double R = K::radius;
  const double hi = 1.0 / h;
  const double r2max = R * R * h * h;
  const Candidates& c = w.c;
  const std::size_t nc = c.size();
  const double *cx = c.x.data(), *cy = c.y.data(), *cz = c.z.data(), *cm = w.cm.data();
  double* d2 = w.d2.data();
  std::uint32_t *in = w.inside.data(), *idx = w.k.data();
#pragma omp simd
  for (std::size_t k = 0; k < nc; ++k) {
    const double dx = xi - cx[k], dy = yi - cy[k], dz = zi - cz[k];
    d2[k] = dx * dx + dy * dy + dz * dz;
    in[k] = d2[k] < r2max;
  }
  const std::size_t nn = pack_flagged(in, nc, idx);
  double rho = 0, dr = 0;
#pragma omp simd reduction(+ : rho, dr)
  for (std::size_t p = 0; p < nn; ++p) {
    const std::uint32_t k = idx[p];
    const double q = std::sqrt(d2[k]) * hi;
    double f, df;
    K::f_df(q, f, df);
    rho += cm[k] * f;
    dr += cm[k] * (Dim * f + q * df);
  }
  if (self_m != 0) {
    const double f0 = K::f(0.0);
    rho -= self_m * f0;
    dr -= Dim * self_m * f0;  // q f'(q) = 0 at q = 0
  }
  const double norm = Kern::sigma * kernels::inverse_power<Dim>(hi);
  return {rho * norm, -dr * norm * hi, static_cast<int>(nn)};
}

// zeta_i / Omega_i of softened self-gravity's grad-h term (grad_h.hpp) at particle i's converged
// h, rho and Omega, over the n neighbours that density_sum packed in w at that h (itself among
// them, at r = 0), in vector lanes (the kernel's gravity shapes have no branch).
template <class K>
double gravity_zeta(const GasState& s, std::uint32_t i, const DensityScratch& w, std::size_t n) {
  using SG = kernels::SoftenedGravity<K>;
  const double h = s.h[i];
  const double *d2 = w.d2.data(), *cm = w.cm.data();
  const std::uint32_t* idx = w.k.data();
  double sum = 0;
#pragma omp simd reduction(+ : sum)
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t k = idx[p];
    sum += cm[k] * SG::dphidh(std::sqrt(d2[k]), h);
  }
  return h / (3.0 * s.rho[i]) * sum / s.omega[i];
}

}  // namespace orbita::sph
