#pragma once
// Estimates for what a file may lack: the gas's smoothing lengths and the collisionless
// particles' softening.
#include <vector>

#include "orbita/core/collisionless.hpp"
#include "orbita/sph/box.hpp"
#include "orbita/sph/gas_state.hpp"

namespace orbita::sim {

// h_i = d_k / R: d_k the distance to the k-th nearest neighbour, k the kernel's neighbour number
// (volume of the support, R eta, in units of the local spacing: 4/3 pi (R eta)^3 in 3D), R the
// kernel's support radius in units of h. For a uniform density this is eta (m/rho)^(1/d); the
// solver's h iteration then starts close to its answer. Neighbours through sph::NeighbourTree.
std::vector<double> neighbour_smoothing_lengths(const sph::GasState& g, const sph::Box& box,
                                                int dim, double eta, double support);

// Default softening of a collisionless component: half the mean interparticle spacing inside its
// half-mass radius about its centre of mass, (4/3 pi r_half^3 / n_half)^(1/3) / 2. The kernel
// (support 2h for the cubic spline) is then Newtonian beyond about one spacing there.
double default_softening(const CollisionlessParticles& p);

}  // namespace orbita::sim
