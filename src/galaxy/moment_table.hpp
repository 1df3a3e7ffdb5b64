#pragma once
// The disc's velocity moments (and the gas v_phi) tabulated for the sampling loops: a direct
// evaluation (disc_model.hpp) costs ~100 Bessel functions, a particle needs one.
#include <utility>
#include <vector>

#include "orbita/galaxy/disc_model.hpp"

namespace orbita::galaxy {

// 1000 radii log-spaced from 1e-3 to 60 R (R the smaller disc scale length), linear in ln R
// (relative error ~1e-5 for these smooth profiles); outside the table: evaluated directly.
class MomentTable {
 public:
  MomentTable(const GalaxyModel& g, double scale_length, double gamma);
  DiscMoments moments(double R) const;
  double gas(double R) const;

 private:
  std::pair<int, double> locate(double R) const;  // node and fraction; node -1 outside
  const GalaxyModel& g_;
  double gamma_, l0_ = 0, dl_ = 1;
  std::vector<DiscMoments> m_;
  std::vector<double> gas_;
};

}  // namespace orbita::galaxy
