#pragma once
// Sink particles (Bate, Bonnell & Price 1995, MNRAS 277, 362): point masses that replace gas
// which has collapsed beyond what the resolution can follow.
//
// Creation (BBP95 sec. 2.2), for the densest gas particle i not yet tested:
//   (1) rho_i > rho_threshold;
//   (2) i is not within the accretion radius of an existing sink (and no sink lies within 2 r_acc);
//   (3) the flow converges: div v_i < 0;
//   (4) the group of particles within r_acc of i is bound and collapsing:
//       alpha = E_th/|E_grav| <= 1/2,  alpha + beta <= 1  (beta = E_rot/|E_grav|),
//       E_kin + E_th + E_grav < 0,
//       with E_grav the group's own (softened) pairwise energy and E_kin, E_rot about its centre
//       of mass.
// The group becomes one sink at the group's centre of mass with its total mass and momentum; its
// angular momentum about the centre of mass becomes the sink's spin.
//
// Accretion (BBP95 sec. 2.3): a gas particle inside a sink's accretion radius and bound to it
// (specific two-body energy < 0, both tested against the sinks as they were before the pass, as
// Phantom does, so that the particles' order does not matter) is added to the nearest such sink:
//   M' = M + m,  x' = (M x + m x_j)/M',  v' = (M v + m v_j)/M',
//   S' = S + M (x - x') x (v - v') + m (x_j - x') x (v_j - v'),
// which conserves mass, linear momentum and total angular momentum sum m x x v + S exactly (in
// exact arithmetic; to round-off in floating point).
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "orbita/core/comm.hpp"
#include "orbita/sim/bodies.hpp"
#include "orbita/sph/gas_state.hpp"

namespace orbita::sim {

struct SinkParams {
  double rho_threshold = 1e10;  // creation density (code units)
  double radius = 0.01;         // accretion radius r_acc (also the sink's softening)
  double G = 1.0;
};

// Removes the gas particles with remove[i] != 0 (every array of GasState, order preserved).
void remove_gas(sph::GasState& g, const std::vector<char>& remove);

// Tests the creation criteria and creates at most one sink (the densest candidate that passes),
// removing its gas. Returns a description of the sink made, or "" when none was. On several
// ranks (`comm`) every rank calls it with the same bodies: the candidates are the densest over
// all ranks, a candidate's group is gathered from every rank, each rank removes its own members
// and every rank adds the same sink.
std::string create_sink(sph::GasState& g, BodySet& bodies, const SinkParams& p, std::uint64_t id,
                        const par::Comm* comm = nullptr);

// Accretes bound gas inside the bodies' accretion radii onto the nearest such body (stars,
// planets and sinks alike). Returns the number of particles accreted.
std::size_t accrete(sph::GasState& g, BodySet& bodies, double G = 1.0);

// The accretion and sink-creation passes of a run: the largest change of the total mass and of
// the total angular momentum (gas orbital + bodies orbital + spins, about the origin) across any
// one pass, which conserve both exactly up to round-off.
struct AccretionLedger {
  std::uint64_t events = 0;    // passes that removed gas (accretion or sink creation)
  std::uint64_t accreted = 0;  // gas particles removed
  double max_mass_change = 0;  // |M_after - M_before|
  double max_L_change = 0;     // |L_after - L_before|
};

}  // namespace orbita::sim
