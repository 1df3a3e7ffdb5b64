#pragma once
// Self-gravity of SPH gas: one-call entry points. G, softening and theta come from TreeOptions.
//
// Conventions: accelerations and potentials are overwritten by tree_accelerations and
// direct_accelerations, and *added to* by point_mass_gas_forces (which is applied after them).
// The potential phi_i is the specific potential at particle i; with kernel softening it includes
// the self term phi(0, h_i) (Price & Monaghan 2007), with Newtonian softening it does not.
#include <vector>

#include "orbita/gravity/options.hpp"
#include "orbita/gravity/tree.hpp"
#include "orbita/gravity/view.hpp"

namespace orbita::gravity {

// Barnes-Hut tree: builds a Tree over `gas` and evaluates it at every particle.
void tree_accelerations(const GasView& gas, const TreeOptions& opts, const GasOutput& out);
void tree_accelerations(const GasView& gas, const TreeOptions& opts, std::vector<double>& ax,
                        std::vector<double>& ay, std::vector<double>& az,
                        std::vector<double>* phi = nullptr);

// Direct O(N^2) summation with the same softening (theta is ignored): the reference solution.
// `targets` may be a subset of, or the same view as, `sources`.
void direct_accelerations(const GasView& sources, const GasView& targets, const TreeOptions& opts,
                          const GasOutput& out);
void direct_accelerations(const GasView& gas, const TreeOptions& opts, std::vector<double>& ax,
                          std::vector<double>& ay, std::vector<double>& az,
                          std::vector<double>* phi = nullptr);

// Total gravitational potential energy E = 1/2 sum_i m_i phi_i from the per-particle potential.
double potential_energy(const GasView& gas, const double* phi);
// The same, computing phi with the tree (opts.theta) or, with theta = 0, exactly.
double potential_energy(const GasView& gas, const TreeOptions& opts);

// Gas <-> point masses by softened direct summation, both ways (momentum conserving pairwise).
// The pair (gas i, point k) uses the gas kernel with softening length max(h_i, eps_k): a point
// mass sees a gas particle as its kernel-smoothed mass distribution, and a point's own softening
// takes over when larger. With Softening::newtonian the pairs are plain 1/r.
// Adds to gas_out (gas accelerations and potential) and point_out (may have null members).
// Returns the gas-point interaction energy sum_{i,k} G m_i m_k phi_ik.
double point_mass_gas_forces(const GasView& gas, const PointView& points, const TreeOptions& opts,
                             const GasOutput& gas_out, const PointOutput& point_out);

}  // namespace orbita::gravity
