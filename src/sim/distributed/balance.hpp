#pragma once
// Each rank's share of the particles' weight (decomposition.hpp) under [parallel] balance
// (gas_physics.hpp). With "work" the shares stay equal. With "measured" every rank's speed is
// measured as the SPH pair interactions of its own particles per second of its density, force
// and tree phases (no exchange or waiting in them), summed since the last cut. At each
// evaluation the ranks share their figures; when the time the current shares predict for the
// slowest rank exceeds the mean by more than rebalance_threshold, the shares become the ranks'
// speeds over their sum, and the measurement starts again. Every rank computes the same shares
// from the same gathered figures.
#include <vector>

#include "orbita/core/comm.hpp"
#include "orbita/core/timer.hpp"
#include "orbita/sim/gas_physics.hpp"

namespace orbita::sim::dist {

// Seconds of the SPH phases that hold no exchange: "density", "forces" and "tree".
double sph_compute_seconds(const PhaseTimers& t);

class Balancer {
 public:
  explicit Balancer(const ParallelOptions& o) : opt_(o) {}
  // Collective. `pairs` and `seconds`: this rank's totals so far (the interactions counted and
  // sph_compute_seconds).
  void update(const par::Comm& comm, double pairs, double seconds);
  // Each rank's fraction of the weight; empty while the shares are equal.
  const std::vector<double>& shares() const { return shares_; }
  int rebalances() const { return rebalances_; }
  // max/mean - 1 of the ranks' predicted times under the shares in force (last measured).
  double predicted_imbalance() const { return imbalance_; }
  Balance mode() const { return opt_.balance; }

 private:
  ParallelOptions opt_;
  std::vector<double> shares_;
  double pairs0_ = 0, seconds0_ = 0;  // this rank's totals at the last cut
  double imbalance_ = 0;
  int rebalances_ = 0;
};

}  // namespace orbita::sim::dist
