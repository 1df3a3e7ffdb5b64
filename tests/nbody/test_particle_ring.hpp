#pragma once
// A deterministic spread of massless test particles about a central mass, for the tests of the
// threaded test-particle paths: particle k has a = a0 + da k, e = e_max (k mod ne) / ne,
// i = di (k mod ni) and true anomaly df k, named "tp<k>".
#include <string>

#include "orbita/core/particles.hpp"
#include "orbita/nbody/elements.hpp"

namespace orbita::nbody {

struct TestParticleRing {
  int count = 0;
  double a0 = 1.0, da = 0.001;
  double e_max = 0.0;
  int ne = 1;
  double di = 0.0;
  int ni = 1;
  double df = 0.0;
};

inline void add_test_particles(PointMasses& b, const TestParticleRing& r, double mu = 1.0) {
  for (int k = 0; k < r.count; ++k) {
    Elements el;
    el.a = r.a0 + r.da * k;
    el.e = r.e_max * (k % r.ne) / r.ne;
    el.inc = r.di * (k % r.ni);
    el.f = r.df * k;
    const StateVector s = elements_to_cartesian(mu, el);
    b.add("tp" + std::to_string(k), 0.0, 0.0, s.r, s.v);
  }
}

}  // namespace orbita::nbody
