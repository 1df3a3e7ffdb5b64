#include "orbita/sph/gas_state.hpp"

namespace orbita::sph {

// clang-format off
#define ORBITA_GAS_ARRAYS(F)                                                            \
  F(x) F(y) F(z) F(vx) F(vy) F(vz) F(ax) F(ay) F(az) F(m) F(h) F(u) F(rho) F(P) F(cs)  \
  F(omega) F(dudt) F(dhdt) F(divv) F(divv_prev) F(vsig) F(vhx) F(vhy) F(vhz) F(uh)     \
  F(dt_stable)
// clang-format on

namespace {
// The arrays in use of s (GasState or const GasState), V the array type with its constness.
template <class V, class S>
std::vector<std::pair<const char*, V*>> arrays_in_use(S& s) {
#define ORBITA_ENTRY(name) {#name, &s.name},
  std::vector<std::pair<const char*, V*>> a{ORBITA_GAS_ARRAYS(ORBITA_ENTRY)};
#undef ORBITA_ENTRY
  if (!s.alpha.empty()) a.emplace_back("alpha", &s.alpha);
  if (!s.zeta.empty()) a.emplace_back("zeta", &s.zeta);
  return a;
}
}  // namespace

std::vector<std::pair<const char*, std::vector<double>*>> GasState::named_arrays() {
  return arrays_in_use<std::vector<double>>(*this);
}

std::vector<std::pair<const char*, const std::vector<double>*>> GasState::named_arrays() const {
  return arrays_in_use<const std::vector<double>>(*this);
}

void GasState::resize(std::size_t n) {
  id.resize(n);
  for (auto& [name, a] : named_arrays()) a->resize(n, 0.0);
  active.resize(n, 1);
  if (!bin.empty()) bin.resize(n, 0);
  if (!tick_begin.empty()) tick_begin.resize(n, 0);
  if (!tick_end.empty()) tick_end.resize(n, 0);
  if (!halo.empty()) halo.resize(n, kHaloNone);
}

namespace {
template <class T>
void permute_array(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
  // Arrays not in use stay empty; arrays someone left at another length (e.g. code that resizes
  // only named_arrays()) are dropped: their owner (the integrator) re-creates them at the next
  // block start.
  if (a.size() != order.size()) {
    a.clear();
    return;
  }
  std::vector<T> tmp(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) tmp[k] = a[order[k]];
  a.swap(tmp);
}
}  // namespace

void GasState::permute(const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  {
    // One temporary for all the double arrays: each takes it over and hands its old buffer on.
    std::vector<double> tmp(n);
    for (auto& [name, a] : named_arrays()) {
      const auto& src = *a;
      for (std::size_t k = 0; k < n; ++k) tmp[k] = src[order[k]];
      a->swap(tmp);
    }
  }  // freed before the integer arrays take theirs
  permute_array(id, order);
  permute_array(active, order);
  permute_array(bin, order);
  permute_array(tick_begin, order);
  permute_array(tick_end, order);
  permute_array(halo, order);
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
