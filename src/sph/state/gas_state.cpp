#include "orbita/sph/gas_state.hpp"

namespace orbita::sph {

std::vector<std::vector<double>*> GasState::double_arrays() {
  return {&x,  &y,     &z,    &vx,   &vy,   &vz,        &ax,   &ay,    &az,  &m,   &h,
          &u,  &rho,   &P,    &cs,   &omega, &dudt,     &dhdt, &divv,  &divv_prev,
          &vsig, &alpha, &vhx, &vhy, &vhz,  &uh};
}

void GasState::resize(std::size_t n) {
  id.resize(n);
  for (auto* a : double_arrays()) a->resize(n, 0.0);
}

void GasState::permute(const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  std::vector<double> tmp(n);
  for (auto* a : double_arrays()) {
    const auto& src = *a;
    for (std::size_t k = 0; k < n; ++k) tmp[k] = src[order[k]];
    a->swap(tmp);
  }
  std::vector<std::uint64_t> ids(n);
  for (std::size_t k = 0; k < n; ++k) ids[k] = id[order[k]];
  id.swap(ids);
}

}  // namespace orbita::sph
