#pragma once
// The halo of one evaluation: copies (ghosts) of other ranks' particles that this rank's
// particles interact with, appended to the gas state and removed after the forces.
//
// Each rank describes where its particles are as boxes, one per occupied Morton cell of level 3
// (8^dim cells), with a reach of `factor` R h_max of the cell (R the kernel support in h); in a
// substep of individual time steps, of the active particles only. A particle is sent to another
// rank when its distance to one of that rank's boxes (minimum image on periodic axes) is below
// the larger of the box's reach and its own cell's (over all its cell's particles). The copy then
// holds every neighbour a particle of the box needs while no h grows past `factor` times its
// cell's h_max of the attach, in the density pass (|r| < R h_i) and in the forces
// (|r| < R max(h_i, h_j)); covers() checks that after the density pass.
#include <cstdint>
#include <vector>

#include "morton.hpp"
#include "orbita/core/comm.hpp"
#include "orbita/sph/box.hpp"
#include "orbita/sph/gas_state.hpp"

namespace orbita::sim::dist {

class Halo {
 public:
  // s holds only own particles (halo empty); afterwards the ghosts follow them, inactive.
  // `active_only`: the boxes are those of the active particles (s.active), so a substep brings
  // only the neighbours of the particles it evaluates; otherwise of every particle.
  void attach(sph::GasState& s, const par::Comm& comm, const sph::Box& box, const MortonFrame& f,
              double R, double factor, bool active_only);
  // Collective: true on every rank when no own (active) h outgrew its cell's reach.
  bool covers(const sph::GasState& s, const par::Comm& comm) const;
  // Collective: the ghosts' h, rho, Omega, P, c_s, u (and zeta, alpha when used) from their
  // owners, after the density pass (which permutes s: halo[] finds the particles again).
  void refresh(sph::GasState& s, const par::Comm& comm) const;
  // Collective: `arrays` of the ghosts from their owners (refresh() with other arrays).
  void refresh(sph::GasState& s, const par::Comm& comm,
               const std::vector<std::vector<double>*>& arrays) const;
  // Collective: each ghost's value in `v` (indexed like s) sent back to its owner, which keeps
  // the minimum of its own and every copy's (the limiter caps a rank found for others' particles).
  void return_min(const sph::GasState& s, const par::Comm& comm, std::vector<double>& v) const;
  // Removes the ghosts (and their entries of `v`, when given); the own particles keep their
  // order.
  void detach(sph::GasState& s, std::vector<double>* v = nullptr) const;

  std::size_t ghosts() const { return n_ghosts_; }
  std::size_t sent() const { return n_sent_; }  // own particles sent (once or more)
  std::size_t copies_sent() const;              // summed over destinations

 private:
  MortonFrame frame_;
  double factor_ = 1;
  bool active_only_ = false;
  std::vector<double> cell_hmax_;                      // per level-3 cell, at attach
  std::vector<std::vector<std::uint32_t>> send_list_;  // per rank: sent-table indices, in order
  std::vector<std::size_t> recv_begin_;                // per rank: its first ghost's number
  std::size_t n_ghosts_ = 0, n_sent_ = 0;
  // Where the sent particles (own_at) and the ghosts (ghost_at) are now (s was permuted).
  void locate(const sph::GasState& s, std::vector<std::uint32_t>& own_at,
              std::vector<std::uint32_t>& ghost_at) const;
};

}  // namespace orbita::sim::dist
