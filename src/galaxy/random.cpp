#include "orbita/galaxy/random.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace orbita::galaxy {

double Random::uniform() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double Random::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2.0 * std::log(uniform_open0()));
  const double t = 2.0 * std::numbers::pi * uniform();
  spare_ = r * std::sin(t);
  has_spare_ = true;
  return r * std::cos(t);
}

Vec3 Random::direction() {
  const double c = 2.0 * uniform() - 1.0, s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double p = 2.0 * std::numbers::pi * uniform();
  return Vec3(s * std::cos(p), s * std::sin(p), c);
}

}  // namespace orbita::galaxy
