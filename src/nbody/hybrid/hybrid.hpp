#pragma once
// Hybrid integrator for close encounters: TRACE (Lu, Hernandez & Rein 2024, MNRAS 533, 3708).
//
// Why TRACE rather than MERCURY's changeover (Chambers 1999, MNRAS 304, 793): MERCURY splits each
// pair potential with a smooth K(r) so the map stays symplectic, but its energy error then depends
// on how smooth K is and on how well the adaptive integrator resolves the (1 - K) part; TRACE
// switches each pair wholly from the kick to the drift, which is simpler, keeps every pair's
// interaction exact inside IAS15 while flagged, and is made time-reversible by flagging at both
// ends of a step. Both work in democratic heliocentric coordinates (democratic_split.hpp).
//
// One step of length h from a synchronised state:
//   1. flags F = find_encounters(start, forward window)   (encounters.hpp)
//   2. if a body is near the central body: the whole step by IAS15 (TRACE's "full IAS15" mode);
//      else the SABA2 kernel of Laskar & Robutel (2001, CMDA 80, 39) on the split of
//      democratic_split.hpp:  D(c1 h) P(h/2) D(c2 h) P(h/2) D(c1 h),  c1 = 1/2 - sqrt(3)/6,
//      c2 = sqrt(3)/3, with D = exact Kepler drift of the free bodies + IAS15 drift of H_Kepler +
//      H_close for the flagged ones, and P(tau) = Jump(tau/2) Kick_far(tau) Jump(tau/2);
//   3. flags at the end (backward window); if they add a flag, the step is redone from the start
//      with the union (so the flags of a step are the same whichever way it is taken), unless a
//      collision made the step irreversible.
// Why SABA2 and not the leapfrog WH kernel: the leapfrog's energy error is O(eps h^2) with eps the
// perturbation size; while a pair closes in from far away to the switch radius, its eps grows and
// the WH energy oscillation it causes is frozen in when the pair is handed to IAS15 (measured:
// |dE/E| 1e-6 on the scattering scene at dt = P/157). SABA2's error is O(eps h^4 + eps^2 h^2),
// which brings that to 1e-9 for one more Kepler drift per step.
// Bodies in no flagged pair stay on this Wisdom-Holman map (Kepler drift, kicks, jump) throughout.
// Collisions: flagged pairs merge inside the IAS15 drift, bodies hitting the central body inside
// a full-IAS15 step (both conserve mass and momentum); unbound bodies beyond ejection_distance are
// removed. Every step ends synchronised, so the state is (Q, V) plus the clock; no correctors
// (they need a splitting that does not change from step to step).
#include <vector>

#include "common/finite.hpp"
#include "democratic_split.hpp"
#include "encounter_drift.hpp"
#include "encounters.hpp"
#include "orbita/nbody/integrator.hpp"

namespace orbita::nbody::detail {

class Hybrid final : public Integrator {
 public:
  explicit Hybrid(const Options& o);
  std::string name() const override { return "hybrid (TRACE: democratic WH + IAS15 encounters)"; }
  void init(const PointMasses& bodies, double t0) override;
  void step() override;
  double time() const override { return t0_ + static_cast<double>(steps_) * opts_.dt; }
  PointMasses synchronised() const override;
  bool state_finite() const override {
    return all_finite(s_.sys.m) && all_finite(s_.Q) && all_finite(s_.V);
  }
  std::vector<Event> take_events() override;
  std::map<std::string, std::vector<double>> save() const override;
  void restore(const std::map<std::string, std::vector<double>>& state,
               const PointMasses& bodies) override;

  bool in_encounter() const { return in_encounter_; }
  // Flags the last step was taken with (internal indices of the state after it).
  const EncounterFlags& last_flags() const { return last_; }
  long long redone_steps() const { return redone_; }    // steps redone for reversibility
  long long ias15_steps() const { return ias_steps_; }  // steps that used IAS15 at all

 private:
  // One attempt at the step with flags f; returns true if a collision made it irreversible.
  bool advance(EncounterFlags& f, double t, std::vector<Event>& ev);
  bool full_ias15(double t, std::vector<Event>& ev);
  void apply_merges(const std::vector<DriftMerge>& merges, EncounterFlags& f,
                    std::vector<Event>& ev);
  void remove_ejected(double t);
  void report(const EncounterFlags& f, double t);

  Options opts_;
  double t0_ = 0.0;
  long long steps_ = 0, redone_ = 0, ias_steps_ = 0;
  double ias_dt_ = 0.0;  // IAS15's first trial step, carried between encounter steps
  bool in_encounter_ = false;
  DemocraticState s_;
  EncounterFlags last_;
  std::vector<Event> events_;
  // Work arrays (no allocation per step).
  std::vector<Vec3> q_start_, v_start_, xs_, vs_;
  std::vector<char> skip_;
  PointMasses ext_bodies_;
  std::vector<Vec3> ext_acc_;
};

}  // namespace orbita::nbody::detail
