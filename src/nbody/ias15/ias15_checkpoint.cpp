// IAS15 checkpoint: positions, velocities, their compensations, the b/e predictions of the next
// step and of the last successful one, and the step sizes; enough to continue bit-identically.
#include <string>

#include "ias15.hpp"

namespace orbita::nbody::detail {

std::map<std::string, std::vector<double>> Ias15::save() const {
  std::map<std::string, std::vector<double>> s;
  sys_.save(s);
  s["clock"] = {t_, ct_, dt_, dt_done_};
  s["x"] = flatten(x0_);
  s["v"] = flatten(v0_);
  s["a"] = flatten(a0_);
  s["csx"] = flatten(csx_);
  s["csv"] = flatten(csv_);
  for (int k = 0; k < 7; ++k) {
    const std::string i = std::to_string(k);
    s["b" + i] = flatten(b_[k]);
    s["e" + i] = flatten(e_[k]);
    s["br" + i] = flatten(br_[k]);
    s["er" + i] = flatten(er_[k]);
  }
  return s;
}

void Ias15::restore(const std::map<std::string, std::vector<double>>& s,
                    const PointMasses& bodies) {
  sys_.restore(s, bodies);
  allocate();
  const auto& clock = field(s, "clock", 4);
  t_ = clock[0];
  ct_ = clock[1];
  dt_ = clock[2];
  dt_done_ = clock[3];
  const std::size_t n3 = 3 * sys_.n;
  unflatten(field(s, "x", n3), x0_);
  unflatten(field(s, "v", n3), v0_);
  unflatten(field(s, "a", n3), a0_);
  unflatten(field(s, "csx", n3), csx_);
  unflatten(field(s, "csv", n3), csv_);
  for (int k = 0; k < 7; ++k) {
    const std::string i = std::to_string(k);
    unflatten(field(s, "b" + i, n3), b_[k]);
    unflatten(field(s, "e" + i, n3), e_[k]);
    unflatten(field(s, "br" + i, n3), br_[k]);
    unflatten(field(s, "er" + i, n3), er_[k]);
  }
}

}  // namespace orbita::nbody::detail
