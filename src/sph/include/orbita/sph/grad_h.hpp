#pragma once
// The grad-h term of kernel-softened self-gravity (Price & Monaghan 2007, MNRAS 374, 1347,
// eqs. 26-28) for h = eta (m/rho)^(1/3):
//   zeta_i = (dh_i/drho_i) sum_j m_j d phi(r_ij, h_i)/dh_i,   dh/drho = -h/(3 rho),
// and d phi/dh = -SoftenedGravity<K>::dphidh (phi is the negative softened potential), so
//   zeta_i = (h_i / (3 rho_i)) sum_j m_j SoftenedGravity<K>::dphidh(r_ij, h_i)   (j = i included).
// The gravity solvers take zeta_i / Omega_i (orbita/gravity/view.hpp). With it the softened
// gravitational force is the exact gradient of the potential energy including the self terms, so
// total energy is conserved as h adapts.
#include <cstdint>
#include <vector>

#include "orbita/kernels/kind.hpp"
#include "orbita/sph/gas_state.hpp"

namespace orbita::sph {

// Fills zeta_over_omega by a neighbour search over |r_ij| < R h_i (neighbours: every particle).
// active == nullptr: every particle; otherwise only those with active[i] != 0 are computed and
// the other entries are kept (a vector of the wrong size is first reset to zeros).
void grad_h_zeta(const GasState& g, kernels::KernelKind kernel,
                 std::vector<double>& zeta_over_omega, const std::uint8_t* active = nullptr);

}  // namespace orbita::sph
