#pragma once
// The potential energy of point masses with the gas and among themselves:
//   W = sum_{i,k} G m_i m_k phi(r_ik, max(h_i, eps_k)) - sum_{k<l} G m_k m_l / sqrt(r_kl^2 +
//   e_kl^2)
// gas-body pairs by the gas kernel (gravity::point_mass_gas_forces), body-body pairs Plummer
// softened by e_kl = max(eps_k, eps_l), or unsoftened (e_kl = 0).
#include <vector>

#include "orbita/core/particles.hpp"
#include "orbita/gravity/options.hpp"
#include "orbita/sph/gas_state.hpp"

namespace orbita::sim {

// `pairs` false: the gas-body terms only (on ranks other than 0 of a distributed run).
double body_potential(const sph::GasState& g, const PointMasses& p, const std::vector<double>& eps,
                      const gravity::TreeOptions& forces, bool soften_pairs, bool pairs = true);

}  // namespace orbita::sim
