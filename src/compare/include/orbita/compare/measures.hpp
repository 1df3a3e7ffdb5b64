#pragma once
// What a comparison reports of one run, computed from its run directory (timeseries.h5 and the
// snapshots), so that the numbers can be checked from the files.
//   energy error       |E(t) - E(0)| / |E(0)| over the /diagnostics rows: maximum and final
//   momentum error     max_t |P(t) - P(0)| / max_t sqrt(2 M E_kin(t)) (M times the mass-weighted
//                      rms speed, an upper bound of sum m |v|: a scale also when P(0) = 0)
//   angular momentum   max_t |L(t) - L(0)| / |L(0)|, or when |L(0)| is below 1e-8 of the scale
//                      max_t sqrt(2 M E_kin) R_rms(0): divided by that scale (stated per row)
//   L1 / Kepler        analytic.hpp, at the last snapshot
//   steps, time        of the last snapshot
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "orbita/compare/analytic.hpp"

namespace orbita::compare {

struct Measures {
  double energy_max = 0, energy_final = 0;
  double momentum = 0, angular_momentum = 0;
  std::string angular_scale;  // "|L(0)|" or "sqrt(2 M E_kin) R_rms"
  bool periodic = false;      // periodic box: angular momentum is not conserved
  Solution solution = Solution::none;
  double analytic_error = 0;  // L1 density (gas) or relative position error (Kepler)
  std::string analytic_over;  // what the L1 mean runs over
  double t_final = 0;         // time of the last snapshot
  std::uint64_t steps = 0;
  int dim = 3;
  std::filesystem::path last_snapshot;
  std::vector<double> time, energy_error;  // the series for the chart
};

// Throws FileError / InputError when the directory lacks its files.
Measures measure_run(const std::filesystem::path& run_dir);

}  // namespace orbita::compare
