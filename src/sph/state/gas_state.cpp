#include "orbita/sph/gas_state.hpp"

namespace orbita::sph {

#define ORBITA_GAS_ARRAYS(F)                                                                  \
  F(x) F(y) F(z) F(vx) F(vy) F(vz) F(ax) F(ay) F(az) F(m) F(h) F(u) F(rho) F(P) F(cs) F(omega)  \
  F(dudt) F(dhdt) F(divv) F(divv_prev) F(vsig) F(alpha) F(vhx) F(vhy) F(vhz) F(uh)

std::vector<std::pair<const char*, std::vector<double>*>> GasState::named_arrays() {
#define ORBITA_ENTRY(name) {#name, &name},
  return {ORBITA_GAS_ARRAYS(ORBITA_ENTRY)};
#undef ORBITA_ENTRY
}

std::vector<std::pair<const char*, const std::vector<double>*>> GasState::named_arrays() const {
#define ORBITA_ENTRY(name) {#name, &name},
  return {ORBITA_GAS_ARRAYS(ORBITA_ENTRY)};
#undef ORBITA_ENTRY
}

void GasState::resize(std::size_t n) {
  id.resize(n);
  for (auto& [name, a] : named_arrays()) a->resize(n, 0.0);
}

void GasState::permute(const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  std::vector<double> tmp(n);
  for (auto& [name, a] : named_arrays()) {
    const auto& src = *a;
    for (std::size_t k = 0; k < n; ++k) tmp[k] = src[order[k]];
    a->swap(tmp);
  }
  std::vector<std::uint64_t> ids(n);
  for (std::size_t k = 0; k < n; ++k) ids[k] = id[order[k]];
  id.swap(ids);
}

GasParticles GasState::output_fields() const {
  GasParticles g;
  g.id = id;
  g.x = x, g.y = y, g.z = z;
  g.vx = vx, g.vy = vy, g.vz = vz;
  g.ax = ax, g.ay = ay, g.az = az;
  g.m = m, g.h = h, g.rho = rho, g.P = P, g.u = u;
  return g;
}

}  // namespace orbita::sph
