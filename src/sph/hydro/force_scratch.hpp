#pragma once
// Per-thread scratch of the force loop (hydro_forces.hpp), laid out for vector lanes as SWIFT's
// cell-pair loops are (Willis et al. 2018): a leaf's candidates come with the fields their pair
// terms read, copied once per leaf into arrays in candidate order; for each particle of the leaf
// the distances to all candidates are taken in vector lanes, the indices of those inside either
// support packed by a branch-free compaction, and the pair terms summed over that dense list in
// vector lanes (reading the candidates' fields by index: gathers from the leaf's arrays).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "hydro_pair.hpp"
#include "orbita/sph/gas_state.hpp"
#include "orbita/sph/tree.hpp"

namespace orbita::sph {

struct ForceScratch {
  Candidates c;
  // Per candidate k (the particle c.j[k]).
  std::vector<double> m, h, vx, vy, vz, pterm, cs, rho, alpha, P, u;
  // One particle's view of the candidates: |r_i - r_j|^2 and whether inside either support;
  // then the indices of those inside, packed.
  std::vector<double> r2;
  std::vector<std::uint32_t> inside, k;

  // Copies the candidates' fields (alpha = alpha_all without per-particle values, P and u only
  // for conductivity) and sizes the packed list.
  void load(const GasState& s, const std::vector<double>& pterm_all, double alpha_all,
            const PairSwitches& o) {
    const std::size_t nc = c.size();
    for (auto* v : {&m, &h, &vx, &vy, &vz, &pterm, &cs, &rho, &alpha, &P, &u, &r2}) v->resize(nc);
    inside.resize(nc);
    k.resize(nc);
    for (std::size_t q = 0; q < nc; ++q) {
      const std::uint32_t j = c.j[q];
      m[q] = s.m[j], h[q] = s.h[j], vx[q] = s.vx[j], vy[q] = s.vy[j], vz[q] = s.vz[j];
      pterm[q] = pterm_all[j], cs[q] = s.cs[j], rho[q] = s.rho[j];
    }
    if (s.alpha.empty())
      std::fill(alpha.begin(), alpha.end(), alpha_all);
    else
      for (std::size_t q = 0; q < nc; ++q) alpha[q] = s.alpha[c.j[q]];
    if (o.conductivity)
      for (std::size_t q = 0; q < nc; ++q) P[q] = s.P[c.j[q]], u[q] = s.u[c.j[q]];
  }

  // Packs the candidates within R h_i or R h_j of (xi, yi, zi), other than particle i itself;
  // returns how many. rr = R^2 (R the support radius in units of h), r2i = R^2 h_i^2. Two loops:
  // the distances and the test over all candidates in vector lanes, then the compaction of the
  // indices (pack_flagged).
  std::size_t pack(double xi, double yi, double zi, double r2i, double rr, std::uint32_t i) {
    const std::size_t nc = c.size();
    const double *cx = c.x.data(), *cy = c.y.data(), *cz = c.z.data(), *ch = h.data();
    const std::uint32_t* cj = c.j.data();
    double* d2 = r2.data();
    std::uint32_t* in = inside.data();
#pragma omp simd
    for (std::size_t q = 0; q < nc; ++q) {
      const double ddx = xi - cx[q], ddy = yi - cy[q], ddz = zi - cz[q];
      d2[q] = ddx * ddx + ddy * ddy + ddz * ddz;
      in[q] = (cj[q] != i) & ((d2[q] < r2i) | (d2[q] < rr * ch[q] * ch[q]));
    }
    return pack_flagged(in, nc, k.data());
  }
};

// Raw views of a ForceScratch's arrays, taken once before a loop: reads through them are
// plain loads the vectoriser turns into gathers (through the vectors' members it does not).
struct ForceView {
  const double *x, *y, *z, *r2, *m, *h, *vx, *vy, *vz, *pterm, *cs, *rho, *alpha, *P, *u;
  const std::uint32_t* k;
  explicit ForceView(const ForceScratch& w)
      : x(w.c.x.data()),
        y(w.c.y.data()),
        z(w.c.z.data()),
        r2(w.r2.data()),
        m(w.m.data()),
        h(w.h.data()),
        vx(w.vx.data()),
        vy(w.vy.data()),
        vz(w.vz.data()),
        pterm(w.pterm.data()),
        cs(w.cs.data()),
        rho(w.rho.data()),
        alpha(w.alpha.data()),
        P(w.P.data()),
        u(w.u.data()),
        k(w.k.data()) {}
  PairNeighbour neighbour(std::uint32_t q) const {
    return {m[q], h[q], vx[q], vy[q], vz[q], pterm[q], cs[q], rho[q], alpha[q], P[q], u[q]};
  }
};

// Running sums over the neighbours of i: acceleration, the v_ij . grad W sum (du/dt and div v),
// the dissipative du/dt and the largest pair signal speed.
struct PairSums {
  double ax = 0, ay = 0, az = 0, du = 0, dv = 0, vsig = 0;
};

// The sums over the n packed neighbours, in vector lanes: they differ from a sequential sum at
// round-off (the same for a given build, thread count and rank count); the maximum is exact.
template <class Kern, bool Lect, bool Visc, bool Cond>
PairSums pair_sums_with(const PairParticle& pi, const ForceScratch& w, std::size_t n,
                        const PairSwitches& o) {
  double ax = 0, ay = 0, az = 0, du = 0, dv = 0, vsig = 0;
  const ForceView v(w);
#pragma omp simd reduction(+ : ax, ay, az, du, dv) reduction(max : vsig)
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t q = v.k[p];
    const PairNeighbour nj = v.neighbour(q);
    const double dx = pi.x - v.x[q], dy = pi.y - v.y[q], dz = pi.z - v.z[q];
    const PairTerms t = pair_terms<Kern, Lect, Visc, Cond>(pi, nj, dx, dy, dz, v.r2[q], o);
    ax -= nj.m * t.fpair * dx;
    ay -= nj.m * t.fpair * dy;
    az -= nj.m * t.fpair * dz;
    du += t.du;
    dv += t.dv;
    vsig = vsig > t.vsig ? vsig : t.vsig;
  }
  return {ax, ay, az, du, dv, vsig};
}

// pair_sums_with for the run's switches (a branch per particle, not per pair).
template <class Kern, bool Lect>
PairSums pair_sums_form(const PairParticle& pi, const ForceScratch& w, std::size_t n,
                        const PairSwitches& o) {
  if (o.viscosity)
    return o.conductivity ? pair_sums_with<Kern, Lect, true, true>(pi, w, n, o)
                          : pair_sums_with<Kern, Lect, true, false>(pi, w, n, o);
  return o.conductivity ? pair_sums_with<Kern, Lect, false, true>(pi, w, n, o)
                        : pair_sums_with<Kern, Lect, false, false>(pi, w, n, o);
}
template <class Kern>
PairSums pair_sums(const PairParticle& pi, const ForceScratch& w, std::size_t n,
                   const PairSwitches& o) {
  return o.lecture ? pair_sums_form<Kern, true>(pi, w, n, o)
                   : pair_sums_form<Kern, false>(pi, w, n, o);
}

}  // namespace orbita::sph
