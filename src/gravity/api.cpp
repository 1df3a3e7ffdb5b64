// One-call tree gravity and potential energy.
#include <vector>

#include "orbita/gravity/gravity.hpp"

namespace orbita::gravity {

void tree_accelerations(const GasView& gas, const TreeOptions& opts, const GasOutput& out) {
  const Tree tree(gas, opts);
  tree.accelerations(gas, out);
}

void tree_accelerations(const GasView& gas, const TreeOptions& opts, std::vector<double>& ax,
                        std::vector<double>& ay, std::vector<double>& az,
                        std::vector<double>* phi) {
  tree_accelerations(gas, opts, GasOutput::of(gas.n, ax, ay, az, phi));
}

double potential_energy(const GasView& gas, const double* phi) {
  double e = 0;
  for (std::size_t i = 0; i < gas.n; ++i) e += gas.m[i] * phi[i];
  return 0.5 * e;
}

double potential_energy(const GasView& gas, const TreeOptions& opts) {
  std::vector<double> ax, ay, az, phi;
  if (opts.theta > 0)
    tree_accelerations(gas, opts, ax, ay, az, &phi);
  else
    direct_accelerations(gas, opts, ax, ay, az, &phi);
  return potential_energy(gas, phi.data());
}

}  // namespace orbita::gravity
