// CoupledSystem checkpoint/restart. The gas arrays include the integrator's per-particle state
// that outlives a step (dt_stable); the integer block clocks are rebuilt at each block start.
#include <string>

#include "gravity_coupling.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/sim/coupling/coupled_system.hpp"

namespace orbita::sim::coupling {

std::map<std::string, std::vector<double>> CoupledSystem::save() const {
  std::map<std::string, std::vector<double>> st;
  for (const auto& [name, a] : gas_.named_arrays()) st[std::string("sph_") + name] = *a;
  st["sph_id"] = std::vector<double>(gas_.id.begin(), gas_.id.end());
  st["coupled_clock"] = {time_, static_cast<double>(steps_), static_cast<double>(next_sink_id_)};
  // zeta/Omega of the last evaluation of each particle (inactive ones reuse it in a block).
  st["coupled_zeta"] = coupling_->save_zeta(gas_);
  std::vector<double>& pts = st["coupled_points"];
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const double row[] = {static_cast<double>(points_.id[k]),
                          points_.mass[k],
                          points_.radius[k],
                          points_.pos[k].x(),
                          points_.pos[k].y(),
                          points_.pos[k].z(),
                          points_.vel[k].x(),
                          points_.vel[k].y(),
                          points_.vel[k].z(),
                          points_.acc[k].x(),
                          points_.acc[k].y(),
                          points_.acc[k].z(),
                          spin_[k].x(),
                          spin_[k].y(),
                          spin_[k].z(),
                          racc_[k]};
    pts.insert(pts.end(), std::begin(row), std::end(row));
  }
  if (wh_)
    for (const auto& [name, a] : wh_->save()) st["wh_" + name] = a;
  return st;
}

void CoupledSystem::restore(const std::map<std::string, std::vector<double>>& st) {
  auto get = [&](const std::string& key) -> const std::vector<double>& {
    const auto it = st.find(key);
    if (it == st.end()) throw InputError("checkpoint lacks '" + key + "'");
    return it->second;
  };
  const std::vector<double>& ids = get("sph_id");
  gas_.resize(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) gas_.id[i] = static_cast<std::uint64_t>(ids[i]);
  for (auto& [name, a] : gas_.named_arrays()) {
    *a = get(std::string("sph_") + name);
    if (a->size() != ids.size())
      throw InputError(std::string("checkpoint array '") + name + "' has the wrong length");
  }
  const std::vector<double>& clock = get("coupled_clock");
  if (clock.size() != 3) throw InputError("checkpoint clock is malformed");
  time_ = clock[0];
  steps_ = static_cast<std::uint64_t>(clock[1]);
  next_sink_id_ = static_cast<std::uint64_t>(clock[2]);
  // Absent in checkpoints written before individual time steps: then every particle's zeta is
  // recomputed at the next evaluation (exact with global steps).
  const auto z = st.find("coupled_zeta");
  coupling_->restore_zeta(gas_, z == st.end() ? std::vector<double>{} : z->second);
  const std::vector<double>& pts = get("coupled_points");
  constexpr std::size_t kRow = 16;
  if (pts.size() % kRow) throw InputError("checkpoint points are malformed");
  const std::vector<std::string> names = points_.name;
  const std::vector<std::uint64_t> old_ids = points_.id;
  points_ = PointMasses{};
  spin_.clear(), racc_.clear();
  for (std::size_t r = 0; r < pts.size() / kRow; ++r) {
    const double* p = &pts[r * kRow];
    const auto id = static_cast<std::uint64_t>(p[0]);
    std::string name = "sink" + std::to_string(id);
    for (std::size_t k = 0; k < old_ids.size(); ++k)
      if (old_ids[k] == id) name = names[k];
    points_.add(name, p[1], p[2], {p[3], p[4], p[5]}, {p[6], p[7], p[8]});
    points_.id.back() = id;
    points_.acc.back() = {p[9], p[10], p[11]};
    spin_.push_back({p[12], p[13], p[14]});
    racc_.push_back(p[15]);
  }
  if (cfg_.mode == PointMode::wisdom_holman) {
    restart_wh();
    std::map<std::string, std::vector<double>> w;
    for (const auto& [key, a] : st)
      if (key.rfind("wh_", 0) == 0) w[key.substr(3)] = a;
    wh_->restore(w, points_);
  }
}

}  // namespace orbita::sim::coupling
