#pragma once
// The analytic solutions a run can be measured against, chosen from its resolved scene:
//   Sod shock tube (setup.type = "sod"): exact Riemann solution (analysis/riemann.hpp), along x;
//   Sedov blast (setup.type = "sedov"): the Sedov-Taylor solution (analysis/sedov.hpp), along r;
//   toy star (setup.type = "toy_star"): the self-similar oscillation rho = H(t) - C(t) x^2
//     (Monaghan & Price 2004; analysis::toy_star_state);
//   two bodies, no gas: the Kepler orbit (analysis/kepler.hpp) of body 1 about body 0.
// Evrard's collapse and every other scene: none (said so in the report).
#include <optional>
#include <string>
#include <vector>

#include "orbita/analysis/riemann.hpp"
#include "orbita/analysis/sedov.hpp"
#include "orbita/analysis/toy_star.hpp"
#include "orbita/io/snapshot.hpp"

namespace orbita::compare {

enum class Solution { none, sod, sedov, toy_star, kepler };

// Which solution applies to a run, from one of its snapshots.
Solution solution_of(const io::Snapshot& s);
std::string solution_name(Solution k);

// The exact state at a point: density, velocity (x, or radial) and pressure.
struct ExactState {
  double rho = 0, v = 0, P = 0;
};

// Evaluates the solution of a gas run (sod: the periodic tube [-1, 1) with its second interface at
// x = +-1; sedov; toy_star) at coordinate q (x or r) and time t, from the run's parameters. Throws
// InputError when a parameter is missing.
class GasSolution {
 public:
  explicit GasSolution(const io::Snapshot& s);
  Solution kind() const { return kind_; }
  ExactState at(double q, double t) const;
  // The coordinate of particle i of `s`: x for the tube and the toy star, |r| for Sedov.
  static double coordinate(Solution k, const io::Snapshot& s, std::size_t i);

 private:
  Solution kind_;
  std::optional<analysis::ExactRiemann> riemann_, mirror_;  // Sod: x = 0 and x = +-1
  std::optional<analysis::SedovTaylor> sedov_;
  std::vector<double> p_;         // toy star: A0, K, nu, R
  mutable double toy_time_ = -1;  // the time of toy_ (t >= 0 once set)
  mutable analysis::ToyStarState toy_;
};

// The L1 density error of a gas snapshot, mean over particles of |rho_i - rho_exact(q_i, t)|:
// Sod over the particles with |x| < 0.5 (where the waves of the periodic tube's second interface,
// at x = +-1, do not reach by t = 0.2), Sedov and the toy star over all particles.
struct L1 {
  double value = 0;
  std::size_t particles = 0;
  std::string over;  // "particles with |x| < 0.5"
};
L1 density_l1(const io::Snapshot& s);

// Relative position error |r - r_Kepler| / |r(0)| of body 1 about body 0 at the time of `last`,
// from the state of `first` (two point masses, G = 1).
double kepler_position_error(const io::Snapshot& first, const io::Snapshot& last);

}  // namespace orbita::compare
