#pragma once
// Inner loops shared by the tree walk and direct summation: one target against a list of source
// particles (Newtonian part vectorised, kernel-softened close pairs scalar) or of multipole nodes.
// newton_pairs and node_terms are always inlined: GCC put them out of line in the unity batch
// when unrelated code grew, and an Evrard run's self-gravity phase then took 65 s instead of 44.
// All results are per unit G; callers multiply by G.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "orbita/gravity/kernel_table.hpp"
#include "orbita/gravity/softening.hpp"

namespace orbita::gravity::detail {

// 1/sqrt(r2) for r2 > 0 to ~2.5e-16 relative: bit-level first guess (3.4 % error) refined by four
// Newton steps y <- y (3/2 - r2 y^2 / 2), each squaring the error. Written out because std::sqrt
// with errno semantics (GCC's default -fmath-errno) does not vectorise and costs ~10x in the loops.
// Always inlined: in a unity batch GCC's inliner kept it out of line, and a call inside an
// `omp simd` loop leaves the loop scalar (node_terms and newton_pairs were, 34 % of an Evrard run).
[[gnu::always_inline]] inline double rsqrt(double r2) {
  double y = std::bit_cast<double>(0x5fe6eb50c7b537a9ULL - (std::bit_cast<std::uint64_t>(r2) >> 1));
  const double half = 0.5 * r2;
  y = y * (1.5 - half * y * y);
  y = y * (1.5 - half * y * y);
  y = y * (1.5 - half * y * y);
  y = y * (1.5 - half * y * y);
  return y;
}

// Source particles gathered into contiguous arrays (SoA) so the loops vectorise.
struct SourceList {
  std::vector<double> x, y, z, m, h, zeta;
  std::size_t n = 0;
  void clear() { n = 0; }
  // Sources b..e-1 of the arrays, or, with `order`, sources order[b..e-1].
  void append(const double* px, const double* py, const double* pz, const double* pm,
              const double* ph, const double* pzeta, std::size_t b, std::size_t e,
              const std::uint32_t* order = nullptr) {
    const std::size_t add = e - b;
    if (x.size() < n + add) {
      const std::size_t cap = 2 * (n + add);
      for (auto* v : {&x, &y, &z, &m, &h, &zeta}) v->resize(cap);
    }
    for (std::size_t k = b; k < e; ++k, ++n) {
      const std::size_t i = order ? order[k] : k;
      x[n] = px[i], y[n] = py[i], z[n] = pz[i], m[n] = pm[i], h[n] = ph[i];
      zeta[n] = pzeta ? pzeta[i] : 0.0;
    }
  }
};

// Per-thread scratch of kernel_pairs.
struct Scratch {
  std::vector<std::uint32_t> flag;   // per source: 1 if r < support * max(h_i, h_j), else 0
  std::vector<std::uint32_t> close;  // indices of the close pairs
  void fit(std::size_t n) {
    if (flag.size() < n) flag.resize(n), close.resize(n);
  }
};

// Accepted tree nodes: mass, centre of mass and traceless quadrupole.
struct NodeList {
  std::vector<double> x, y, z, m, q0, q1, q2, q3, q4, q5;
  std::size_t n = 0;
  void clear() { n = 0; }
  void append(const double* com, double mass, const double* q) {
    if (x.size() <= n)
      for (auto* v : {&x, &y, &z, &m, &q0, &q1, &q2, &q3, &q4, &q5}) v->resize(2 * n + 64);
    x[n] = com[0], y[n] = com[1], z[n] = com[2], m[n] = mass;
    q0[n] = q[0], q1[n] = q[1], q2[n] = q[2], q3[n] = q[3], q4[n] = q[4], q5[n] = q[5];
    ++n;
  }
};

struct Target {
  double x, y, z, h, zeta;
};

struct Accum {
  double ax = 0, ay = 0, az = 0, phi = 0;
};

// Newtonian pairs: every source j with r > 0 and r >= support * max(h_i, h_j) (the rest is left
// to kernel_pairs). a_i = -sum m_j r_ij / r^3, phi_i = -sum m_j / r. If `close` is given, it
// receives 1 for the sources left to kernel_pairs and 0 for the others.
[[gnu::always_inline]] inline void newton_pairs(const SourceList& s, const Target& t,
                                                double support, Accum& acc,
                                                std::uint32_t* __restrict close = nullptr) {
  double ax = 0, ay = 0, az = 0, phi = 0;
  const double s2 = support * support;
  const double* __restrict sx = s.x.data();
  const double* __restrict sy = s.y.data();
  const double* __restrict sz = s.z.data();
  const double* __restrict sm = s.m.data();
  const double* __restrict sh = s.h.data();
#pragma omp simd reduction(+ : ax, ay, az, phi)
  for (std::size_t j = 0; j < s.n; ++j) {
    const double dx = t.x - sx[j], dy = t.y - sy[j], dz = t.z - sz[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double hm = t.h > sh[j] ? t.h : sh[j];
    const bool inside = r2 < s2 * hm * hm;
    const bool newton = r2 > 0.0 && !inside;
    if (close) close[j] = inside ? 1u : 0u;
    const double rinv = newton ? rsqrt(r2) : 0.0;
    const double mr = sm[j] * rinv;
    const double mr3 = mr * rinv * rinv;
    ax -= mr3 * dx, ay -= mr3 * dy, az -= mr3 * dz;
    phi -= mr;
  }
  acc.ax += ax, acc.ay += ay, acc.az += az, acc.phi += phi;
}

// Kernel-softened pairs, r < support * max(h_i, h_j), symmetrised over h_i and h_j
// (Price & Monaghan 2007, eq. 20 for the force, eq. 26 for the grad-h term):
//   a_i = -sum_j m_j [phi'(r,h_i) + phi'(r,h_j)]/2 rhat
//         -sum_j m_j/2 [zeta_i W'(r,h_i) + zeta_j W'(r,h_j)] rhat        (zeta = zeta/Omega)
//   phi_i = sum_j m_j [phi(r,h_i) + phi(r,h_j)]/2, including the self term phi(0,h_i) at r = 0.
template <class S>
inline void kernel_pairs(const S& soft, const SourceList& s, const Target& t, Want want,
                         Scratch& scratch, Accum& acc) {
  if constexpr (requires { soft.table; }) {
    // Compaction of the close pairs flagged by newton_pairs (branch free).
    std::size_t nc = 0;
    const std::uint32_t* __restrict flag = scratch.flag.data();
    std::uint32_t* __restrict close = scratch.close.data();
    for (std::size_t j = 0; j < s.n; ++j) {
      close[nc] = static_cast<std::uint32_t>(j);
      nc += flag[j];
    }
    // Softened pairs from the table, vectorised. r = 0 (the target itself) gives the self
    // potential -phi_K(0)/h and, through rinv = 0, no force.
    const KernelTable& tab = *soft.table;
    const double* __restrict pot = tab.pot.data();
    const double* __restrict frc = tab.force.data();
    const double last = tab.last, R = tab.radius, hi_inv = 1.0 / t.h;
    double ax = 0, ay = 0, az = 0, phi = 0;
#pragma omp simd reduction(+ : ax, ay, az, phi)
    for (std::size_t c = 0; c < nc; ++c) {
      const std::size_t j = close[c];
      const double dx = t.x - s.x[j], dy = t.y - s.y[j], dz = t.z - s.z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double rinv = r2 > 0 ? rsqrt(r2) : 0.0;
      const double r = r2 * rinv;
      const double hj_inv = 1.0 / s.h[j];
      double pi, gi, pj, gj;
      table_eval(pot, frc, last, R, r * hi_inv, hi_inv, rinv, pi, gi);
      table_eval(pot, frc, last, R, r * hj_inv, hj_inv, rinv, pj, gj);
      // dphi/dr = g_K(q)/h^2 and phi = -phi_K(q)/h, symmetrised over h_i and h_j.
      const double fr = s.m[j] * 0.5 * (gi + gj) * rinv;
      ax -= fr * dx, ay -= fr * dy, az -= fr * dz;
      phi -= s.m[j] * 0.5 * (pi + pj);
    }
    if (want.dw) {
      // Grad-h term with the exact kernel derivative (only with adaptive h), vectorised: the
      // kernel's df has no branch; r = 0 (the target itself) gives rinv = 0 and no force.
      const double wt = t.h > 0 ? t.zeta : 0.0, ht = t.h > 0 ? t.h : 1.0;
#pragma omp simd reduction(+ : ax, ay, az)
      for (std::size_t c = 0; c < nc; ++c) {
        const std::size_t j = close[c];
        const double dx = t.x - s.x[j], dy = t.y - s.y[j], dz = t.z - s.z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        const double rinv = r2 > 0 ? rsqrt(r2) : 0.0;
        const double r = r2 * rinv;
        const bool hj_pos = s.h[j] > 0;
        const double wi = wt * soft.dwdr(r, ht);
        const double wj = hj_pos ? s.zeta[j] * soft.dwdr(r, hj_pos ? s.h[j] : 1.0) : 0.0;
        const double fr = s.m[j] * 0.5 * (wi + wj) * rinv;
        ax -= fr * dx, ay -= fr * dy, az -= fr * dz;
      }
    }
    acc.ax += ax, acc.ay += ay, acc.az += az;
    if (want.phi) acc.phi += phi;
  }
}

// Multipole nodes to quadrupole order, with d = x_i - com and Q traceless:
//   phi = -M/d - (d.Q.d) / (2 d^5),   a = -M d/d^3 + Q.d / d^5 - 5 (d.Q.d) d / (2 d^7).
[[gnu::always_inline]] inline void node_terms(const NodeList& nl, const Target& t, Accum& acc) {
  double ax = 0, ay = 0, az = 0, phi = 0;
#pragma omp simd reduction(+ : ax, ay, az, phi)
  for (std::size_t j = 0; j < nl.n; ++j) {
    const double dx = t.x - nl.x[j], dy = t.y - nl.y[j], dz = t.z - nl.z[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double rinv = rsqrt(r2);
    const double r2inv = rinv * rinv;
    const double r3inv = rinv * r2inv, r5inv = r3inv * r2inv;
    const double qx = nl.q0[j] * dx + nl.q1[j] * dy + nl.q2[j] * dz;
    const double qy = nl.q1[j] * dx + nl.q3[j] * dy + nl.q4[j] * dz;
    const double qz = nl.q2[j] * dx + nl.q4[j] * dy + nl.q5[j] * dz;
    const double dqd = dx * qx + dy * qy + dz * qz;
    const double radial = -nl.m[j] * r3inv - 2.5 * dqd * r5inv * r2inv;
    ax += radial * dx + qx * r5inv;
    ay += radial * dy + qy * r5inv;
    az += radial * dz + qz * r5inv;
    phi -= nl.m[j] * rinv + 0.5 * dqd * r5inv;
  }
  acc.ax += ax, acc.ay += ay, acc.az += az, acc.phi += phi;
}

}  // namespace orbita::gravity::detail
