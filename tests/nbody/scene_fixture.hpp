#pragma once
// Shared helpers for the integrator tests: the outer solar system scene and energy bookkeeping.
#include <string>
#include <vector>

#include "orbita/core/config.hpp"
#include "orbita/nbody/gravity.hpp"
#include "orbita/nbody/integrator.hpp"
#include "orbita/nbody/options.hpp"

namespace orbita::nbody::test {

inline PointMasses scene_bodies(const std::string& scene, Options* opts = nullptr) {
  Config c = Config::load(std::string(ORBITA_SOURCE_DIR) + "/scenes/" + scene);
  const Options o = parse_options(c.root().section("nbody"));
  if (opts) *opts = o;
  return read_bodies(c.root(), o);
}

struct EnergyTrace {
  std::vector<double> t, rel;  // relative energy error samples
  double max_abs() const {
    double m = 0;
    for (double r : rel) m = std::max(m, std::fabs(r));
    return m;
  }
  // Least-squares slope of the relative error against time, times the span: the secular drift.
  double secular_change() const {
    const double n = static_cast<double>(t.size());
    double st = 0, se = 0, stt = 0, ste = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      st += t[i];
      se += rel[i];
      stt += t[i] * t[i];
      ste += t[i] * rel[i];
    }
    const double slope = (n * ste - st * se) / (n * stt - st * st);
    return slope * (t.back() - t.front());
  }
};

// Runs `steps` steps, sampling the synchronised energy every `every` steps.
inline EnergyTrace run_energy(Integrator& in, const PointMasses& b0, long steps, long every) {
  in.init(b0, 0.0);
  const double E0 = total_energy(b0);
  EnergyTrace tr;
  for (long s = 1; s <= steps; ++s) {
    in.step();
    if (s % every == 0) {
      tr.t.push_back(in.time());
      tr.rel.push_back((total_energy(in.synchronised()) - E0) / std::fabs(E0));
    }
  }
  return tr;
}

}  // namespace orbita::nbody::test
