#pragma once
// All-finite tests over an integrator's arrays, for Integrator::state_finite (the run's per-step
// health check). Summing the values and testing the sum once keeps the pass branch-free: any NaN
// or infinity makes the sum non-finite (so may an overflow of the sum, which the caller then
// treats as a fault and checks value by value).
#include <cmath>
#include <vector>

#include "orbita/core/vec3.hpp"

namespace orbita::nbody::detail {

inline bool all_finite(const std::vector<double>& a) {
  double s = 0.0;
  for (const double x : a) s += x * 0.0;  // 0 for finite x, NaN for NaN or infinite x
  return s == 0.0;
}

inline bool all_finite(const std::vector<Vec3>& a) {
  double s = 0.0;
  for (const Vec3& x : a) s += (x.x() + x.y() + x.z()) * 0.0;
  return s == 0.0;
}

}  // namespace orbita::nbody::detail
