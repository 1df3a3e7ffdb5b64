#pragma once
// The drift of the bodies in flagged pairs: H_Kepler + H_close (democratic_split.hpp) integrated
// by IAS15 for the step h, as TRACE does inside its Kepler drift (Lu et al. 2024, sec. 2.2).
// Equations of motion of the sub-system (the central body is fixed at the origin of Q):
//   dQ_i/dt = V_i,
//   dV_i/dt = -G m_0 Q_i / |Q_i|^3 - sum_{j: (i,j) flagged} G m_j (Q_i - Q_j) / |Q_i - Q_j|^3.
// They are handed to the unmodified IAS15 as a system of a central body of mass m_0 and massless
// bodies (so the centre feels nothing and stays at rest, and every body feels G m_0 exactly), plus
// the flagged pair attractions with the true masses as IAS15's external force. Touching flagged
// pairs merge after the IAS15 step in which they touch (mass and momentum conserved).
#include <cstddef>
#include <vector>

#include "democratic_split.hpp"
#include "orbita/nbody/options.hpp"

namespace orbita::nbody::detail {

struct DriftMerge {
  std::size_t keep, gone;  // internal indices of the state the drift was given
  double mass, radius;     // of the merged body
  Event event;
};

// Drifts the bodies of `pairs` (internal indices of s) for h; returns the mergers in order.
// `dt_hint` is IAS15's first trial step, updated to its next step on return.
std::vector<DriftMerge> drift_encounters(DemocraticState& s, const std::vector<BodyPair>& pairs,
                                         double h, double t_start, const Options& o,
                                         double* dt_hint);

// Counts the IAS15 steps taken within one step h of the map (starting at t) and throws RunError
// past a bound: an encounter that needs that many is not integrable at any useful cost (absurd
// masses, near-collisions of bodies without radii), and would otherwise run for hours.
void count_ias15_step(long& steps, double t, double h);

}  // namespace orbita::nbody::detail
