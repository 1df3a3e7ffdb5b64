#pragma once
// The democratic heliocentric splitting used by the hybrid integrator (Duncan, Levison & Lee 1998,
// AJ 116, 2067; the coordinates of MERCURY, Chambers 1999, and of TRACE, Lu, Hernandez & Rein
// 2024, MNRAS 533, 3708). Q_i = x_i - x_0 (heliocentric), V_i = v_i - v_cm (barycentric), index 0
// holding the centre of mass. With a set F of flagged (close) pairs,
//   H = H_Kepler + H_jump + H_far + H_close,
//   H_Kepler = sum_i [m_i V_i^2 / 2 - G m_0 m_i / |Q_i|],   H_jump = |sum_i m_i V_i|^2 / (2 m_0),
//   H_far    = - sum_{(i,j) not in F} G m_i m_j / |Q_i - Q_j|,
//   H_close  = - sum_{(i,j) in F}     G m_i m_j / |Q_i - Q_j|.
// This file holds the state and the cheap operators: the kick of H_far, the jump, and the exact
// Kepler drift of the bodies in no flagged pair. H_Kepler + H_close of the flagged bodies is
// integrated by IAS15 (encounter_drift.hpp).
#include <cstddef>
#include <utility>
#include <vector>

#include "common/flat_system.hpp"
#include "orbita/nbody/integrator.hpp"

namespace orbita::nbody::detail {

// A flagged pair (internal indices, first < second).
using BodyPair = std::pair<std::size_t, std::size_t>;

struct DemocraticState {
  FlatSystem sys;          // layout: massive first, body 0 central
  std::vector<Vec3> Q, V;  // canonical coordinates, internal order

  void from_bodies(const PointMasses& b);  // barycentric inertial -> (Q, V)
  PointMasses to_bodies(double G) const;   // (Q, V) -> inertial, with accelerations
  void inertial(std::vector<Vec3>& x, std::vector<Vec3>& v) const;
  // Heliocentric velocity of body i >= 1: v_i - v_0 = V_i + sum_{j>0} m_j V_j / m_0.
  Vec3 star_velocity_offset() const;
};

// Kick: V_i += h a_i with a_i = -sum_j G m_j (Q_i - Q_j)/|Q_i - Q_j|^3 over the non-central massive
// j whose pair with i is not flagged (`close` sorted). The external force, if any, acts on the
// inertial velocities: V_0 += h a_cm, V_i += h (a_i - a_cm).
void kick_far(DemocraticState& s, double h, double G, const std::vector<BodyPair>& close,
              const ExternalForce& external, PointMasses& scratch, std::vector<Vec3>& acc);

// Jump: Q_i += h sum_{j>0} m_j V_j / m_0 for every i > 0 (the star's kinetic energy).
void jump(DemocraticState& s, double h);

// Drift of H_Kepler for the bodies with skip[i] == 0 (exact, universal variables) and of the
// centre of mass. Throws RunError if a Kepler orbit is invalid.
void kepler_drift_free(DemocraticState& s, double h, double G, const std::vector<char>& skip);

}  // namespace orbita::nbody::detail
